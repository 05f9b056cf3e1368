/* SPDX-License-Identifier: MIT */
/* t-cases -- the cases of the author's own unit tests (in the Java code
   that accompanies the article) for every function, every style, all
   three precisions */
#include <check.h>
#include <float.h>
#include <math.h>
#include <stdlib.h>

#include "axisrot.h"
#include "reference.h"
#include "ulp.h"

#define T double
#define SFX(n) n
#define EPS DBL_EPSILON
#define TNAME "double"
#include "cases-body.h"
#undef T
#undef SFX
#undef EPS
#undef TNAME
#undef PI

#define T float
#define SFX(n) n##f
#define EPS FLT_EPSILON
#define TNAME "float"
#include "cases-body.h"
#undef T
#undef SFX
#undef EPS
#undef TNAME
#undef PI

#define T long double
#define SFX(n) n##l
#define EPS LDBL_EPSILON
#define TNAME "long double"
#include "cases-body.h"
#include "suite.h"

START_TEST(author_cases) { run_case(&cases[_i]); }
END_TEST
START_TEST(author_casesf) { run_casef(&casesf[_i]); }
END_TEST
START_TEST(author_casesl) { run_casel(&casesl[_i]); }
END_TEST

#define NCASES(a) (int)(sizeof a / sizeof a[0])

int main(void)
{
	Suite *s = suite_create("cases");
	TCase *tc = tcase_create("author");
	tcase_add_loop_test(tc, author_cases, 0, NCASES(cases));
	tcase_add_loop_test(tc, author_casesf, 0, NCASES(casesf));
	tcase_add_loop_test(tc, author_casesl, 0, NCASES(casesl));
	suite_add_tcase(s, tc);
	return run_suite(s, CK_FORK_GETENV);
}
