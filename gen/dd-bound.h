/* SPDX-License-Identifier: MIT */
/* dd-bound -- the rounding errors of the double-word helpers (dd.c), bounded
   from their operands' magnitudes: for each helper, how far its result,
   hi + lo, can be from the exact operation on its operands' values, and how
   large its lo part can be.  The helpers do not renormalize, so a lo part is
   bounded on its own, not relative to its hi part.  Every bound is rounded
   up; p is the significand's bits (53, 64), u = 2^-p; no underflow. */
#ifndef AXISROT_GEN_DD_BOUND_H
#define AXISROT_GEN_DD_BOUND_H

/* A computed double-word: |hi| <= h, |lo| <= l (0: a plain value). */
typedef struct {
	double h, l;
} ddmag_t;

/* x + y (add_dd, add_qd, add_qq, and the subtractions) */
double ddb_add(ddmag_t x, ddmag_t y, int p, double *lo);
/* x y (mul_dd, mul_qd, mul_qq) */
double ddb_mul(ddmag_t x, ddmag_t y, int p, double *lo);
/* x / y (div_dd, div_qd, div_dq, div_qq); ymin > 0 at most |y.hi| and
   |y.hi + y.lo|: 0 if there is none */
double ddb_div(ddmag_t x, ddmag_t y, double ymin, int p, double *lo);
/* sqrt(x) (sqrt_d, sqrt_q); xmin > 0 at most x.hi and x.hi + x.lo */
double ddb_sqrt(ddmag_t x, double xmin, int p, double *lo);
/* sqrt(a^2 + b^2) from a and b exact (mul_dd, add_qq, sqrt_q), its
   argument's range reaching 0: the error relative to the exact value,
   and *lo_rel its lo part's, at every point (T_z's r) */
double ddb_sqrt_squares(int p, double *lo_rel);

/* A value as the kernel's analysis follows it (dd.c): |exact| <= m, the
   computed value within e of it, its lo part at most l. */
typedef struct {
	double m, e, l;
} ddq_t;

ddq_t ddq_exact(double m, double e, double l);
ddq_t ddq_add(ddq_t a, ddq_t b, int p);     /* a double-word sum */
ddq_t ddq_mul(ddq_t a, ddq_t b, int p);     /* a double-word product */
ddq_t ddq_hi(ddq_t a);                      /* its hi part, a plain value */
ddq_t ddq_round(ddq_t a, int p);            /* hi + lo rounded, a plain value */
ddq_t ddq_fadd(ddq_t a, ddq_t b, int p);    /* a plain sum, rounded */
ddq_t ddq_fmul(ddq_t a, ddq_t b, int p);    /* a plain product, rounded */

#endif
