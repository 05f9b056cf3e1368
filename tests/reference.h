/* SPDX-License-Identifier: MIT */
/* reference.h -- the article's algorithm done step by step in MPFR, to
   check the library against; it shares nothing with gen/ or src/.  Every
   result comes twice: "exact" (rounded once to long double) and "rounded"
   (correctly rounded to `bits`, the precision of the type under test, for
   componentwise errors).  Inputs are exact binary values. */
#ifndef AXISROT_TESTS_REFERENCE_H
#define AXISROT_TESTS_REFERENCE_H

#define REF_PREC 256

typedef long double ldmat_t[4][4];

/* From now on, in this thread, every angle is in degrees (on = 1) or in
   radians (0, the default). */
void ref_angles_in_degrees(int on);

/* T_P1^-1 T_xz^-1 T_z^-1 R_z(theta) T_z T_xz T_P1: the line through (a,b,c)
   with direction <u,v,w> of any non-zero length. */
void ref_line(ldmat_t exact, ldmat_t rounded, int bits, long double a, long double b,
	      long double c, long double u, long double v, long double w, long double theta);
/* The point (x,y,z) rotated by that product. */
void ref_point(long double exact[3], long double rounded[3], int bits,
	       long double x, long double y, long double z, long double a, long double b,
	       long double c, long double u, long double v, long double w, long double theta);
/* The same, with the tails: exact + tail is the result to about 128 bits,
   for errors in long double finer than an ulp. */
void ref_line_tail(ldmat_t exact, ldmat_t tail, ldmat_t rounded, int bits, long double a, long double b,
		   long double c, long double u, long double v, long double w, long double theta);
void ref_point_tail(long double exact[3], long double tail[3], long double rounded[3], int bits,
		    long double x, long double y, long double z, long double a, long double b,
		    long double c, long double u, long double v, long double w, long double theta);
/* The unit formula cos I + (1 - cos) d d^T + sin [d]x evaluated exactly at
   d = <u,v,w> as given, not normalized: what a unit-form function would
   return with no rounding at all, for a direction that is not exactly unit. */
void ref_unit_formula(ldmat_t out, long double u, long double v, long double w, long double theta);
/* R_x, R_y, R_z (axis 0, 1, 2) at angle t. */
void ref_elementary(ldmat_t exact, ldmat_t rounded, int bits, int axis, long double t);
/* R_z(gamma) R_y(beta) R_x(alpha) (xyz = 1) or R_x(alpha) R_y(beta) R_z(gamma). */
void ref_composed(ldmat_t exact, ldmat_t rounded, int bits, int xyz, long double alpha,
		  long double beta, long double gamma);
/* The step matrices T_xz and T_z of <u,v,w> (u, v not both zero). */
void ref_t_xz(ldmat_t exact, ldmat_t rounded, int bits, long double u, long double v, long double w);
void ref_t_z(ldmat_t exact, ldmat_t rounded, int bits, long double u, long double v, long double w);

/* The point rotated about the line (u = v = w = 0 is not allowed) and its
   derivatives J[i][k] = dp_i/dq_k, q = (x, y, z, a, b, c, u, v, w, theta),
   by dual numbers over the seven steps (reference-dual.c); each as long
   double plus its tail.  Radians. */
void ref_point_jacobian(long double p[3], long double p_tail[3], long double J[3][10], long double J_tail[3][10],
			long double x, long double y, long double z, long double a, long double b, long double c,
			long double u, long double v, long double w, long double theta);
/* The same Jacobian by central differences in MPFR (h = 2^-80 max(|q_k|, 1)), for
   hand cases: independent of the dual numbers too. */
void ref_point_central(long double J[3][10], long double x, long double y, long double z, long double a,
		       long double b, long double c, long double u, long double v, long double w, long double theta);
/* dM/dtheta of the line's 4x4 matrix, the same way. */
void ref_line_dtheta(ldmat_t exact, ldmat_t tail, long double a, long double b, long double c, long double u,
		     long double v, long double w, long double theta);

/* Exact arithmetic on matrices the library returned (n = 3 or 4), rounded
   once to long double. */
void mp_matmul(ldmat_t out, ldmat_t a, ldmat_t b, int n);
/* M (x,y,z,1) with n = 4, M (x,y,z) with n = 3. */
void mp_apply(long double out[3], ldmat_t m, int n, long double x, long double y, long double z);
/* max |R R^T - I| and |det R - 1| of the 3x3 block. */
long double mp_orth_defect(ldmat_t r);
long double mp_det_defect(ldmat_t r);

/* Is r exactly d - a? */
int mp_is_difference(long double r, long double d, long double a);

#endif
