/* SPDX-License-Identifier: MIT */
/* ulp.h -- distances in units in the last place, for the tests */
#ifndef AXISROT_TESTS_ULP_H
#define AXISROT_TESTS_ULP_H

#include <float.h>
#include <math.h>

/* Normwise: |got - (want + tail)| in ulps of scale, in a format whose
   epsilon (the ulp of 1) is eps; scale is the largest magnitude among the
   inputs and the result; tail lets the reference be finer than the format
   (got - want is exact where got is near want, by Sterbenz). */
static inline long double ulps_of_tail(long double got, long double want, long double tail,
				       long double scale, long double eps)
{
	/* the format's smallest subnormal: no ulp is smaller */
	long double tiny = eps == FLT_EPSILON ? FLT_TRUE_MIN : eps == DBL_EPSILON ? DBL_TRUE_MIN : LDBL_TRUE_MIN;
	long double ulp;
	int e;
	if (got == want && tail == 0)
		return 0;
	if (!(scale >= 1e-4000L))
		scale = 1e-4000L;
	(void)frexpl(scale, &e);
	ulp = ldexpl(eps, e - 1);
	return fabsl((got - want) - tail) / (ulp > tiny ? ulp : tiny);
}

/* The same against want alone */
static inline long double ulps_of(long double got, long double want, long double scale,
				  long double eps)
{
	return ulps_of_tail(got, want, 0, scale, eps);
}

/* Componentwise: |got - r| in ulps of r, the correctly rounded value, in a
   format with epsilon eps and smallest subnormal tiny. */
static inline long double ulps_comp(long double got, long double r, long double eps, long double tiny)
{
	long double ulp;
	if (got == r)
		return 0;
	ulp = r == 0 ? tiny : ldexpl(eps, ilogbl(r));
	if (ulp < tiny)
		ulp = tiny;
	return fabsl(got - r) / ulp;
}

#endif
