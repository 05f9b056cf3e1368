/* SPDX-License-Identifier: MIT */
/* t-symmetry -- the code has the symmetries its proved bounds take
   (gen/bound.c, symmetry_setup): reflected in a coordinate plane (a
   component of the direction and of every point negated, and the angle),
   or mirrored (the direction and the angle negated), every function's
   every output is the original's or its negation, bit for bit, as the
   exact function's is.  The bound spares its boxes their images; a code
   that loses a symmetry fails here. */
#include <check.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "axisrot.h"
#include "catalog.h"
#include "rng.h"
#include "suite.h"

#define ITERATIONS 300

#define T double
#define SFX(n) n
#define TNAME "double"
#include "symmetry-body.h"
#undef T
#undef SFX
#undef TNAME

#define T float
#define SFX(n) n##f
#define TNAME "float"
#include "symmetry-body.h"
#undef T
#undef SFX
#undef TNAME

#define T long double
#define SFX(n) n##l
#define TNAME "long double"
#include "symmetry-body.h"

START_TEST(symmetries)
{
	check_symmetries(_i);
	check_symmetriesf(_i);
	check_symmetriesl(_i);
}
END_TEST

int main(void)
{
	Suite *s = suite_create("symmetry");
	TCase *tc = tcase_create("symmetry");
	int first, end;
	rng_range(ITERATIONS, &first, &end);
	tcase_set_timeout(tc, 600);
	tcase_add_loop_test(tc, symmetries, first, end);
	suite_add_tcase(s, tc);
	return run_suite(s, CK_FORK_GETENV);
}
