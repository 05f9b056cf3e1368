/* SPDX-License-Identifier: MIT */
/* t-status -- bad input gets a status and leaves the output untouched */
#include <check.h>
#include <float.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "axisrot.h"
#include "catalog.h"

#define T double
#define SFX(n) n
#define TNAME "double"
#define BIG 1e308
#define SQRTL_OF(x) sqrt(x)
#define TINY 1e-300
#include "status-body.h"
#undef T
#undef SFX
#undef TNAME
#undef BIG
#undef SQRTL_OF
#undef TINY
#undef SENTINEL

#define T float
#define SFX(n) n##f
#define TNAME "float"
#define BIG 3e38f
#define SQRTL_OF(x) sqrtf(x)
#define TINY 1e-40f
#include "status-body.h"
#undef T
#undef SFX
#undef TNAME
#undef BIG
#undef SQRTL_OF
#undef TINY
#undef SENTINEL

#define T long double
#define SFX(n) n##l
#define TNAME "long double"
#define BIG 1e4932L
#define SQRTL_OF(x) sqrtl(x)
#define TINY 1e-4900L
#include "status-body.h"
#include "suite.h"

START_TEST(bad_input) { check_bad_input(_i); }
END_TEST
START_TEST(bad_inputf) { check_bad_inputf(_i); }
END_TEST
START_TEST(bad_inputl) { check_bad_inputl(_i); }
END_TEST
START_TEST(range) { check_range(); check_rangef(); check_rangel(); }
END_TEST
START_TEST(batch) { check_batch(); check_batchf(); check_batchl(); }
END_TEST

START_TEST(strerror_texts)
{
	const int codes[] = {AXISROT_OK, AXISROT_EZERO, AXISROT_EINVAL, AXISROT_ERANGE,
			     AXISROT_EPARALLEL, -1, 99};
	for (size_t i = 0; i < sizeof codes / sizeof codes[0]; i++) {
		const char *s = axisrot_strerror(codes[i]);
		ck_assert_ptr_nonnull(s);
		ck_assert(strlen(s) > 0);
		for (size_t j = 0; j < i && j < 5; j++)
			ck_assert_str_ne(s, axisrot_strerror(codes[j]));
	}
}
END_TEST

#define N(a) (int)(sizeof a / sizeof a[0])

int main(void)
{
	Suite *s = suite_create("status");
	TCase *tc = tcase_create("status");
	tcase_add_loop_test(tc, bad_input, 0, N(fns));
	tcase_add_loop_test(tc, bad_inputf, 0, N(fnsf));
	tcase_add_loop_test(tc, bad_inputl, 0, N(fnsl));
	tcase_add_test(tc, range);
	tcase_add_test(tc, batch);
	tcase_add_test(tc, strerror_texts);
	suite_add_tcase(s, tc);
	return run_suite(s, CK_FORK_GETENV);
}
