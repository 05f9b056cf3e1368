/* SPDX-License-Identifier: MIT */
/* affine -- affine arithmetic on a box: a quantity as c + sum_j l_j x_j + r z,
   each x_j the box's variable j scaled to [-1, 1], z in [-1, 1] what no
   variable accounts for; every operation's rounding (doubles, to nearest)
   and every approximation folded into r, so that the form encloses the
   exact value at every point of the box.  Tighter than intervals on small
   boxes: the dependence on a variable shared by two operands cancels. */
#ifndef AXISROT_GEN_AFFINE_H
#define AXISROT_GEN_AFFINE_H

#define AF_MAX 14    /* variables */

typedef struct {
	double c, r;
	double lo, hi;   /* an enclosure by interval arithmetic too: the range
			    is the intersection */
	double l[AF_MAX];
} af_t;

/* n is the number of variables, the same for every form of a box. */
void af_const(af_t *z, double v, int n);                 /* v exact */
void af_var(af_t *z, double lo, double hi, int j, int n); /* variable j over [lo, hi] */
void af_add(af_t *z, const af_t *a, const af_t *b, int n);
void af_sub(af_t *z, const af_t *a, const af_t *b, int n);
void af_neg(af_t *z, const af_t *a, int n);
void af_mul(af_t *z, const af_t *a, const af_t *b, int n);
/* 1/a, sqrt(a): 0 if the range of a does not allow it (holds zero, or
   for sqrt is not positive). */
int af_recip(af_t *z, const af_t *a, int n);
int af_sqrt(af_t *z, const af_t *a, int n);
/* sqrt(a^2 + b^2): defined everywhere (the interval [0, ...] where it
   can be 0) */
void af_hypot(af_t *z, const af_t *a, const af_t *b, int n);
void af_sin(af_t *z, const af_t *a, int n);
void af_cos(af_t *z, const af_t *a, int n);
/* x a + y b (y and b may be NULL), with no interval enclosure beside
   the affine form's: cheaper, for coefficients. */
void af_mul_add(af_t *z, const af_t *x, const af_t *a, const af_t *y, const af_t *b, int n);
/* The radius around c; the largest and least magnitudes in the range. */
double af_rad(const af_t *a, int n);
double af_mag(const af_t *a, int n);
double af_mig(const af_t *a, int n);
/* c + lo: the range's ends, outwards */
double af_lo(const af_t *a, int n);
double af_hi(const af_t *a, int n);

/* Upper bounds of x + y, x * y, for x, y >= 0. */
double up_add(double x, double y);
double up_mul(double x, double y);
/* The next double above x. */
double up_next(double x);
/* x, computed rounded to nearest from exact operations, moved past the
   exact value (by |x| 2^-51 and the least subnormal: two ulps at least). */
double up_rounded(double x);

#endif
