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
#include <string.h>

#include "dd-bound.h"
#include "dd-helpers.h"
#include "dd.h"
#include "deg-bound.h"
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
START_TEST(within_proved) { proved_sample(_i); }
START_TEST(within_provedl) { proved_samplel(_i); }
START_TEST(round_div2) { round_div2_sample(_i); }
START_TEST(round_div2l) { round_div2_samplel(_i); }

/* A factor of n significant bits (1 to the type's), of either sign, at
   2^e. */
static long double tiny_factor(int n, int e)
{
	uint64_t m = rnd_u64() >> (64 - n) | (uint64_t)1 << (n - 1);
	return ldexpl((long double)m, e - n) * (rnd_unit() < 0.5 ? -1 : 1);
}

/* The exact product's error where the product is tiny, down to where it
   and its error round to zero: fma's, rounded once, in every build of
   double (Dekker's split scales the factors there); in long double, fma's
   down to 2^(2p) times the least normal, 0 below (both builds alike). */
START_TEST(tiny_products)
{
	int iter = _i, lp, ea;
	rng_start_at(iter);
	for (int j = 0; j < 1000; j++) {
		/* double: products from 2^-1140 to 2^-840, each factor a double */
		lp = rnd_int(-1140, -840);
		ea = rnd_int(-1074, lp + 1074 < 1023 ? lp + 1074 : 1023);
		{
			double a = (double)tiny_factor(rnd_int(1, DBL_MANT_DIG), ea);
			double b = (double)tiny_factor(rnd_int(1, DBL_MANT_DIG), lp - ea);
			double p, want;
			tdd__dd r;
			if (rnd_int(0, 99) == 0)
				a = 0;
			p = a * b;
			want = fma(a, b, -p);
			r = tdd__dd_mul_dd(a, b);
			ck_assert_msg(memcmp(&r.hi, &p, sizeof p) == 0 && memcmp(&r.lo, &want, sizeof want) == 0,
				      "double mul_dd(%a, %a) = %a + %a, fma's error %a (AXISROT_SEED=%llu AXISROT_ITERATION=%d)",
				      a, b, r.hi, r.lo, want, (unsigned long long)rng_seed, iter);
		}
		/* long double: about 2^(2p) times the least normal, 2^-16254 */
		lp = rnd_int(-16500, -16200);
		ea = rnd_int(-16445, lp + 16445);
		{
			long double a = tiny_factor(rnd_int(1, LDBL_MANT_DIG), ea);
			long double b = tiny_factor(rnd_int(1, LDBL_MANT_DIG), lp - ea), p = a * b;
			long double want = fabsl(p) >= LDBL_MIN * 0x1p128L ? fmal(a, b, -p) : 0;
			tdd__ddl r = tdd__ddl_mul_dd(a, b);
			ck_assert_msg(r.hi == p && r.lo == want && !signbit(r.lo) == !signbit(want),
				      "long double mul_dd(%La, %La) = %La + %La, want %La (AXISROT_SEED=%llu AXISROT_ITERATION=%d)",
				      a, b, r.hi, r.lo, want, (unsigned long long)rng_seed, iter);
		}
	}
}
END_TEST

int main(void)
{
	Suite *s = suite_create("double-word");
	TCase *tc = tcase_create("against MPFR");
	int first, end;
	rng_range(SAMPLES, &first, &end);
	tcase_add_loop_test(tc, double_word, first, end);
	tcase_add_loop_test(tc, double_wordl, first, end);
	tcase_add_loop_test(tc, within_proved, first, end);
	tcase_add_loop_test(tc, within_provedl, first, end);
	rng_range(SAMPLES / 50, &first, &end);    /* 1000 products each, 200 quotients */
	tcase_add_loop_test(tc, round_div2, first, end);
	tcase_add_loop_test(tc, round_div2l, first, end);
	tcase_add_loop_test(tc, tiny_products, first, end);
	tcase_set_timeout(tc, 600);
	suite_add_tcase(s, tc);
	return run_suite(s, CK_NOFORK);
}
