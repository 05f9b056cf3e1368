/* SPDX-License-Identifier: MIT */
/* reparse -- the proof of the C printer: the statements printed for a
   tree are read back as C, into a tree of their own, and each assignment
   is proved equal to the node it was printed from, exactly, modulo the
   relations */
#ifndef AXISROT_GEN_REPARSE_H
#define AXISROT_GEN_REPARSE_H

#include "tree.h"

/* text: the statements tree_print printed with p, one a line ("const T
   name = expr;" and "lhs = expr;"); lhs[k] must be assigned, once, an
   expression whose value is that of node roots[k] of p->t.  Returns 1 if
   so; otherwise 0, with the reason in *why, to free. */
int reparse_prove(const char *text, const print_ctx_t *p, const int *roots, char *const *lhs,
		  int nroots, char **why);

#endif
