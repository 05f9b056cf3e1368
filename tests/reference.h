/* reference.h -- the article's algorithm done step by step in MPFR, to
   check the library against; it shares nothing with gen/ or src/ */
#ifndef AXISROT_TESTS_REFERENCE_H
#define AXISROT_TESTS_REFERENCE_H

#include <mpfr.h>

#define REF_PREC 256

/* m = T_P1^-1 T_xz^-1 T_z^-1 R_z(theta) T_z T_xz T_P1 for the line through
   (a,b,c) with direction <u,v,w> (any length), entries rounded to long
   double.  The inputs are exact binary values. */
void ref_line_matrix(long double m[4][4], long double a, long double b, long double c,
		     long double u, long double v, long double w, long double theta);

/* p = the point (x,y,z) rotated, computed in MPFR and rounded once. */
void ref_line_point(long double p[3], long double x, long double y, long double z,
		    long double a, long double b, long double c,
		    long double u, long double v, long double w, long double theta);

#endif
