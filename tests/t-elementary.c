/* t-elementary -- R_x, R_y, R_z, the composed rotations (article section 3) and the step matrices (sections 2, 4): agreement with the
   MPFR reference, normwise and componentwise, and the article's geometric
   facts, on seeded random inputs, for each of them, both styles,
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
#include "elementary-body.h"
#undef T
#undef SFX
#undef EPS
#undef TINY
#undef BITS
#undef TNAME

#define T float
#define SFX(n) n##f
#define EPS FLT_EPSILON
#define TINY FLT_TRUE_MIN
#define BITS 24
#define TNAME "float"
#include "elementary-body.h"
#undef T
#undef SFX
#undef EPS
#undef TINY
#undef BITS
#undef TNAME

#define T long double
#define SFX(n) n##l
#define EPS LDBL_EPSILON
#define TINY LDBL_TRUE_MIN
#define BITS 64
#define TNAME "long double"
#include "elementary-body.h"

START_TEST(random_angles)
{
	rng_start_at(_i);
	elementary_sample(_i);
	elementary_samplef(_i);
	elementary_samplel(_i);
}
END_TEST

START_TEST(report)
{
	measure_report(stdout);
}
END_TEST

int main(void)
{
	Suite *s = suite_create("elementary");
	TCase *tc = tcase_create("random");
	int first, end;
	rng_range(SAMPLES, &first, &end);
	tcase_add_loop_test(tc, random_angles, first, end);
	tcase_add_test(tc, report);
	suite_add_tcase(s, tc);
	return run_suite(s, CK_NOFORK);
}
