/* t-random -- every matrix and point function, both styles, all three
   precisions, against the MPFR reference of the article's seven steps, on
   seeded random inputs over the sphere, near each axis, over many orders
   of magnitude.  AXISROT_SEED=N replays a run. */
#include <check.h>
#include <float.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>

#include "axisrot.h"
#include "reference.h"
#include "ulp.h"

#define ITERATIONS 2000

static uint64_t seed = 20261212, state;

static uint64_t rnd_u64(void)
{
	/* splitmix64 */
	uint64_t z = (state += 0x9e3779b97f4a7c15u);
	z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9u;
	z = (z ^ (z >> 27)) * 0x94d049bb133111ebu;
	return z ^ (z >> 31);
}

static long double rnd_unit(void)
{
	return (long double)(rnd_u64() >> 11) * 0x1p-53L;
}

static long double rnd_gauss(void)
{
	long double u1 = rnd_unit(), u2 = rnd_unit();
	if (u1 < 1e-300L)
		u1 = 1e-300L;
	return sqrtl(-2 * logl(u1)) * cosl(6.283185307179586476925L * u2);
}

#define T double
#define SFX(n) n
#define EPS DBL_EPSILON
#define TNAME "double"
#define B_ACCURATE 5     /* measured max 4.22 (line_matrix) */
#define B_PAPER 6        /* measured max 5.05 (paper_line_point_unit) */
#include "random-body.h"
#undef T
#undef SFX
#undef EPS
#undef TNAME
#undef B_ACCURATE
#undef B_PAPER

#define T float
#define SFX(n) n##f
#define EPS FLT_EPSILON
#define TNAME "float"
#define B_ACCURATE 3     /* measured max 2.62 (line_matrix_unit) */
#define B_PAPER 5        /* measured max 4.48 (paper_line_point) */
#include "random-body.h"
#undef T
#undef SFX
#undef EPS
#undef TNAME
#undef B_ACCURATE
#undef B_PAPER

#define T long double
#define SFX(n) n##l
#define EPS LDBL_EPSILON
#define TNAME "long double"
#define B_ACCURATE 8     /* measured max 7.00 (line_point) */
#define B_PAPER 7        /* measured max 6.00 (paper_line_point_unit) */
#include "random-body.h"
#include "suite.h"

START_TEST(agreement)
{
	state = seed;
	for (int i = 0; i < ITERATIONS; i++) {
		random_agreement(i);
		random_agreementf(i);
		random_agreementl(i);
	}
	print_worst();
	print_worstf();
	print_worstl();
}
END_TEST

int main(void)
{
	Suite *s = suite_create("random");
	TCase *tc = tcase_create("reference");
	const char *env = getenv("AXISROT_SEED");
	if (env)
		seed = strtoull(env, NULL, 0);
	tcase_add_test(tc, agreement);
	tcase_set_timeout(tc, 120);
	suite_add_tcase(s, tc);
	return run_suite(s, CK_NOFORK);
}
