/* SPDX-License-Identifier: MIT */
/* random-suite.h -- a suite of seeded random samples, instantiated for
   double, float and long double.  The including file defines BODY (the
   per-precision header, written with T, SFX, EPS, TINY, BITS, TNAME and
   K2), SAMPLE (the sample function the body defines, unsuffixed), SUITE
   (its name) and SAMPLES. */
#include <check.h>
#include <float.h>
#include <math.h>
#include <stdio.h>

#include "axisrot.h"
#include "measure.h"
#include "reference.h"
#include "rng.h"
#include "suite.h"
#include "ulp.h"

#define CAT_(a, b) a##b
#define CAT(a, b) CAT_(a, b)

#define T double
#define SFX(n) n
#define EPS DBL_EPSILON
#define TINY DBL_TRUE_MIN
#define BITS 53
#define TNAME "double"
#define K2 500
#include BODY
#undef T
#undef SFX
#undef EPS
#undef TINY
#undef BITS
#undef TNAME
#undef K2

#define T float
#define SFX(n) n##f
#define EPS FLT_EPSILON
#define TINY FLT_TRUE_MIN
#define BITS 24
#define TNAME "float"
#define K2 60      /* 2^k u stays within float's range */
#include BODY
#undef T
#undef SFX
#undef EPS
#undef TINY
#undef BITS
#undef TNAME
#undef K2

#define T long double
#define SFX(n) n##l
#define EPS LDBL_EPSILON
#define TINY LDBL_TRUE_MIN
#define BITS 64
#define TNAME "long double"
#define K2 500
#include BODY

START_TEST(random_samples)
{
	rng_start_at(_i);
	SAMPLE(_i);
	CAT(SAMPLE, f)(_i);
	CAT(SAMPLE, l)(_i);
}
END_TEST

START_TEST(report)
{
	measure_report(stdout);
}
END_TEST

int main(void)
{
	Suite *s = suite_create(SUITE);
	TCase *tc = tcase_create("random");
	int first, end;
	rng_range(SAMPLES, &first, &end);
	tcase_add_loop_test(tc, random_samples, first, end);
	tcase_add_test(tc, report);
	suite_add_tcase(s, tc);
	return run_suite(s, CK_NOFORK);
}
