/* SPDX-License-Identifier: MIT */
/* suite.h -- run one Check suite and turn its result into an exit status */
#ifndef AXISROT_TESTS_SUITE_H
#define AXISROT_TESTS_SUITE_H

#include <check.h>
#include <stdlib.h>

/* fork: CK_FORK_GETENV (the CK_FORK variable decides), or CK_NOFORK for a
   test that keeps state across its iterations. */
static inline int run_suite(Suite *s, enum fork_status fork)
{
	SRunner *sr = srunner_create(s);
	int failed;
	srunner_set_fork_status(sr, fork);
	srunner_run_all(sr, CK_NORMAL);
	failed = srunner_ntests_failed(sr);
	srunner_free(sr);
	return failed ? EXIT_FAILURE : EXIT_SUCCESS;
}

#endif
