/* SPDX-License-Identifier: MIT */
/* derive -- multiply out the article's products and split each entry into
   the parts the emitters need */
#ifndef AXISROT_GEN_DERIVE_H
#define AXISROT_GEN_DERIVE_H

#include "article.h"

typedef struct derivation {
	article_t art;
	rel_t general, unit, two_point;
	rat_t line[4][4];     /* T_P1^-1 T_xz^-1 T_z^-1 R_z(theta) T_z T_xz T_P1 */
	rat_t axis[4][4];     /* T_xz^-1 T_z^-1 R_z(theta) T_z T_xz */
	rat_t xyz[4][4], zyx[4][4];
	rat_t rx[4][4], ry[4][4], rz[4][4];
	rat_t (*others)[4][4];   /* the data file's other products, by index */
} derivation_t;

/* Read the data file and multiply out; 0 on error (reported). */
int derive(derivation_t *d, const char *file);
void derivation_clear(derivation_t *d);
/* The product named name, multiplied out; NULL if the data file has none. */
rat_t (*derivation_product(derivation_t *d, const char *name))[4];

/* An entry num/den that is affine in cos theta and sin theta:
   num = n0 + n1 C + n2 S.  Returns 0 if it is not of that form. */
int split_cs(poly_ptr n0, poly_ptr n1, poly_ptr n2, rat_srcptr e);

/* The coefficient c (a ratio homogeneous in u, v, w of degree 0) written as
   a polynomial in the normalized direction: c(u,v,w) = p(u/l, v/l, w/l).
   Returns 0 if it is not homogeneous of degree 0. */
int in_unit_direction(poly_ptr p, rat_srcptr c);

/* The entries of M applied to the column (x, y, z, 1). */
void apply_to_point(rat_t out[3], rat_t m[4][4], const rel_t *rel);

/* e with C = 1 - 2 sh^2 and S = 2 sh ch: the half-angle form. */
void to_half_angle(rat_ptr out, rat_srcptr e, const rel_t *rel);

/* The derivative of e in the input x (a variable, or DIFF_ANGLE(C) for
   the angle whose cosine and sine are the symbols C and C + 1: DIFF_THETA
   for theta), exactly: the chain rule through l, r and the angles' cosines
   and sines; normalized modulo rel. */
#define DIFF_ANGLE(cos_var) (-2 - (cos_var))   /* the angle of that cosine */
#define DIFF_THETA DIFF_ANGLE(V_C)
void rat_diff(rat_ptr out, rat_srcptr e, int x, const rel_t *rel);

#endif
