/* t-line -- rotation about a line (article section 6): agreement with the
   MPFR reference, normwise and componentwise, and the article's geometric
   facts, on seeded random inputs, for every line function, both styles,
   all three precisions.  AXISROT_SEED=N replays a run. */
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

#define SAMPLES 1500

#define T double
#define SFX(n) n
#define EPS DBL_EPSILON
#define TINY DBL_TRUE_MIN
#define BITS 53
#define TNAME "double"
#define K2 500
#include "line-body.h"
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
#define K2 60
#include "line-body.h"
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
#include "line-body.h"

START_TEST(random_lines)
{
	rng_start_at(_i);
	line_sample(_i);
	line_samplef(_i);
	line_samplel(_i);
}
END_TEST

START_TEST(report)
{
	measure_report(stdout);
}
END_TEST

int main(void)
{
	Suite *s = suite_create("line");
	TCase *tc = tcase_create("random");
	int first, end;
	rng_range(SAMPLES, &first, &end);
	tcase_add_loop_test(tc, random_lines, first, end);
	tcase_add_test(tc, report);
	suite_add_tcase(s, tc);
	return run_suite(s, CK_NOFORK);
}
