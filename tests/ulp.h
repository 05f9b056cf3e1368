/* ulp.h -- distances in units in the last place, for the tests */
#ifndef AXISROT_TESTS_ULP_H
#define AXISROT_TESTS_ULP_H

#include <math.h>

/* |got - want| in ulps of scale, in a format whose epsilon (the ulp of 1)
   is eps: the normwise error when scale is the largest magnitude among the
   inputs and the result. */
static inline long double ulps_of(long double got, long double want, long double scale,
				  long double eps)
{
	int e;
	if (got == want)
		return 0;
	if (scale < 1e-300L)
		scale = 1e-300L;
	(void)frexpl(scale, &e);
	return fabsl(got - want) / ldexpl(eps, e - 1);
}

#endif
