/* SPDX-License-Identifier: MIT */
/* t-extremes -- the accurate style at the ends of the exponent range: every
   binary exponent of the direction, subnormal included, and the step
   matrices at the extremes, against the MPFR reference */
#include <check.h>
#include <float.h>
#include <math.h>
#include <stdio.h>

#include "axisrot.h"
#include "reference.h"
#include "suite.h"

#define T double
#define SFX(n) n
#define EPS DBL_EPSILON
#define TINY DBL_TRUE_MIN
#define EMIN (-1074)
#define EMAX 1016
#define BITS 53
#define TNAME "double"
/* the proved bounds (docs/bounds.tsv): T_xz and T_z in double-word,
   rounded once */
#define T_XZ_BOUND 0.2501L
#define T_Z_BOUND 0.2501L
#include "extremes-body.h"
#undef T
#undef SFX
#undef EPS
#undef TINY
#undef EMIN
#undef EMAX
#undef BITS
#undef TNAME
#undef T_XZ_BOUND
#undef T_Z_BOUND

#define T float
#define SFX(n) n##f
#define EPS FLT_EPSILON
#define TINY FLT_TRUE_MIN
#define EMIN (-149)
#define EMAX 120
#define BITS 24
#define TNAME "float"
#define T_XZ_BOUND 0.2501L    /* computed in double, rounded once */
#define T_Z_BOUND 0.2501L
#include "extremes-body.h"
#undef T
#undef SFX
#undef EPS
#undef TINY
#undef EMIN
#undef EMAX
#undef BITS
#undef TNAME
#undef T_XZ_BOUND
#undef T_Z_BOUND

#define T long double
#define SFX(n) n##l
#define EPS LDBL_EPSILON
#define TINY LDBL_TRUE_MIN
#define EMIN (-16445)
#define EMAX 16376
#define BITS 64
#define TNAME "long double"
/* and the reference's own rounding to long double, a quarter of an ulp
   of 1 at most */
#define T_XZ_BOUND (0.2501L + 0.25L)
#define T_Z_BOUND (0.2501L + 0.25L)
#include "extremes-body.h"

START_TEST(every_exponent)
{
	extremes(_i);
	extremesf(_i);
	extremesl(_i);
}
END_TEST

int main(void)
{
	Suite *s = suite_create("extremes");
	TCase *tc = tcase_create("extremes");
	tcase_set_timeout(tc, 120);
	tcase_add_loop_test(tc, every_exponent, 0, 8);
	suite_add_tcase(s, tc);
	return run_suite(s, CK_FORK_GETENV);
}
