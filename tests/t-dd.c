/* SPDX-License-Identifier: MIT */
/* t-dd -- the double-word arithmetic of the accurate style (the helpers
   gen/dd.c prints into every generated file), in double and long double,
   against MPFR: exact sums and products of two numbers, the rest to about
   twice the type's precision, sin and cos of theta/2 to 2^-(p+5).  Built
   twice: with Dekker's exact product, and with -DAXISROT__FMA (fma). */
#include <check.h>
#include <float.h>
#include <math.h>
#include <mpfr.h>
#include <stdio.h>

#include "dd-helpers.h"
#include "rng.h"
#include "suite.h"

#define SAMPLES 20000

#define T double
#define P tdd__dd
#define SFX(n) n
#define MANT DBL_MANT_DIG
#define TNAME "double"
#include "dd-body.h"
#undef T
#undef P
#undef SFX
#undef MANT
#undef TNAME

#define T long double
#define P tdd__ddl
#define SFX(n) n##l
#define MANT LDBL_MANT_DIG
#define TNAME "long double"
#include "dd-body.h"

START_TEST(double_word) { dd_sample(_i); }
START_TEST(double_wordl) { dd_samplel(_i); }

int main(void)
{
	Suite *s = suite_create("double-word");
	TCase *tc = tcase_create("against MPFR");
	int first, end;
	rng_range(SAMPLES, &first, &end);
	tcase_add_loop_test(tc, double_word, first, end);
	tcase_add_loop_test(tc, double_wordl, first, end);
	tcase_set_timeout(tc, 600);
	suite_add_tcase(s, tc);
	return run_suite(s, CK_NOFORK);
}
