/* SPDX-License-Identifier: MIT */
/* horner -- turn a polynomial into code: greedy multivariate Horner form,
   sharing every repeated subexpression through the tree */
#ifndef AXISROT_GEN_HORNER_H
#define AXISROT_GEN_HORNER_H

#include "tree.h"

/* bind[v] is the node that stands for variable v (-1: v may not occur).
   Returns the node computing p. */
int horner(tree_t *t, poly_srcptr p, const int *bind);
/* As horner, but returns a node n and a sign s with p = s * n, so that the
   caller can fold the sign into an addition. */
int horner_signed(tree_t *t, poly_srcptr p, const int *bind, int *sign);
/* sa * a + sb * b as a node and a sign. */
int signed_sum(tree_t *t, int a, int sa, int b, int sb, int *sign);
/* Fold a sign into a node: s * n. */
int apply_sign(tree_t *t, int n, int s);

#endif
