/* SPDX-License-Identifier: MIT */
/* t-dd -- the double-word arithmetic of the accurate style (the helpers
   gen/dd.c prints into every generated file), in double and long double,
   against MPFR: exact sums and products of two numbers, the rest to about
   twice the type's precision, sin and cos of theta/2 to 2^-(p+5); and the
   fast style's plain sine and cosine (gen/fast-trig.c), of radians and of
   degrees, within their proved error.  Built twice: with Dekker's exact
   product, and with -DAXISROT__FMA (fma). */
#include <check.h>
#include <float.h>
#include <math.h>
#include <mpfr.h>
#include <stdio.h>
#include <string.h>

#include "dd-bound.h"
#include "dd-helpers.h"
#include "dd-helpers-nofma.h"
#include "dd.h"
#include "deg-bound.h"
#include "fast-trig.h"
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

/* The fast style's sine and cosine (gen/fast-trig.c), its polynomials by
   fma (tdd__sincos) or not (tdn__sincos_nofma): for 2^-27 <= |x| <= 2^19
   within fast_trig_bound(fma) units 2^-53 of MPFR's; below, (x, 1)
   exactly (a zero's sign kept); beyond, and for infinities and NaN,
   libm's, bit for bit.  x uniform over [-pi, pi] (theta/2 for |theta| <=
   2 pi), log-uniform up to 2^19, near multiples of pi/2 (where the
   reduction cancels), and at the ends of the ranges. */
typedef struct {
	double s, c;
} sc_t;

static sc_t fast_sincos_of(double x, int fma)
{
	sc_t r;
	if (fma) {
		tdd__sc t = tdd__sincos(x);
		r.s = t.s, r.c = t.c;
	} else {
		tdn__sc t = tdn__sincos_nofma(x);
		r.s = t.s, r.c = t.c;
	}
	return r;
}

static void fast_sincos_sample(int iter, int fma)
{
	const double bound = ldexp(fast_trig_bound(fma), -53);
	mpfr_t X, S, C;
	mpfr_inits2(256, X, S, C, (mpfr_ptr)0);
	rng_start_at(iter);
	for (int j = 0; j < 20; j++) {
		int kind = rnd_int(0, 5);
		double x, es, ec;
		sc_t r;
		if (kind == 0)
			x = (2 * rnd_unit() - 1) * 3.141592653589793;
		else if (kind == 1)
			x = (double)rnd_logu(0x1p-27L, 0x1p19L);
		else if (kind == 2)
			x = (double)(rnd_int(1, 333000) * 1.5707963267948966192313216916397514L)
			    + ldexp(2 * rnd_unit() - 1, -rnd_int(10, 60));
		else if (kind == 3) {
			static const double ends[] = {0x1p-27, 0x1p19, 0.78539816339744828, 2.3561944901923448};
			x = ends[rnd_int(0, 3)];
			for (int steps = rnd_int(-3, 3); steps != 0; steps += steps < 0 ? 1 : -1)
				x = nextafter(x, steps < 0 ? 0 : INFINITY);
		} else if (kind == 4)
			x = (double)rnd_logu(0x1p19L, 1e300L) * (rnd_unit() < 0.5 ? 1 : 0x1p-46 * 0x1p-300);
		else {
			static const double odd[] = {0.0, 0x1p-1074, 1e-10, INFINITY, NAN};
			x = odd[rnd_int(0, 4)];
		}
		if (rnd_unit() < 0.5)
			x = -x;
		r = fast_sincos_of(x, fma);
		if (!(fabs(x) >= 0x1p-27 && fabs(x) <= 0x1p19)) {
			double ws = fabs(x) < 0x1p-27 ? x : sin(x), wc = fabs(x) < 0x1p-27 ? 1 : cos(x);
			ck_assert_msg(memcmp(&r.s, &ws, sizeof ws) == 0 && memcmp(&r.c, &wc, sizeof wc) == 0,
				      "fast sincos%s(%a) = %a, %a, want %a, %a (AXISROT_SEED=%llu AXISROT_ITERATION=%d)",
				      fma ? "" : "_nofma", x, r.s, r.c, ws, wc, (unsigned long long)rng_seed, iter);
			continue;
		}
		mpfr_set_d(X, x, MPFR_RNDN);
		mpfr_sin_cos(S, C, X, MPFR_RNDN);
		mpfr_sub_d(S, S, r.s, MPFR_RNDN);
		mpfr_sub_d(C, C, r.c, MPFR_RNDN);
		es = fabs(mpfr_get_d(S, MPFR_RNDA));
		ec = fabs(mpfr_get_d(C, MPFR_RNDA));
		ck_assert_msg(es <= bound && ec <= bound,
			      "fast sincos%s(%a) = %a, %a: errors %g and %g units 2^-53, proved %g (AXISROT_SEED=%llu "
			      "AXISROT_ITERATION=%d)", fma ? "" : "_nofma", x, r.s, r.c, ldexp(es, 53), ldexp(ec, 53),
			      fast_trig_bound(fma), (unsigned long long)rng_seed, iter);
	}
	mpfr_clears(X, S, C, (mpfr_ptr)0);
	mpfr_free_cache();
}

START_TEST(fast_sincos) { fast_sincos_sample(_i, 1); }
START_TEST(fast_sincos_nofma) { fast_sincos_sample(_i, 0); }

/* The fast style's helpers of degrees (gen/fast-trig.c), by fma (tdd_) or
   not (tdn_): sin x and cos x (fast_sincosd) within fast_trig_deg_bound
   units 2^-53 of MPFR's sinu and cosu, and sin x and 1 - cos x
   (fast_sinvers_deg) within deg_bound_fast_sinvers's bounds of them, for
   every finite x; exactly at multiples of 90, a zero +0 (sin and cos);
   NaN where x is not finite.  x uniform over [-720, 720], log-uniform up
   to 2^25 and beyond it (where fmod reduces x first), a multiple of 30 or
   45 (either side of 2^25 too), and near a multiple of 90. */
typedef struct {
	double s, c;    /* fast_sincosd's */
	double sv, v;   /* fast_sinvers_deg's sin x and 1 - cos x */
} deg_t;

static deg_t fast_degrees_of(double x, int fma)
{
	deg_t r;
	if (fma) {
		tdd__sc t = tdd__fast_sincosd(x);
		tdd__sv q = tdd__fast_sinvers_deg(x);
		r.s = t.s, r.c = t.c, r.sv = q.s, r.v = q.v;
	} else {
		tdn__sc t = tdn__fast_sincosd_nofma(x);
		tdn__sv q = tdn__fast_sinvers_deg_nofma(x);
		r.s = t.s, r.c = t.c, r.sv = q.s, r.v = q.v;
	}
	return r;
}

static double draw_degrees(void)
{
	switch (rnd_int(0, 5)) {
	case 0:
		return (2 * rnd_unit() - 1) * 720;
	case 1:
		return (double)rnd_logu(0x1p-30L, 0x1p25L);
	case 2:
		return (double)rnd_logu(0x1p25L, 1e300L);
	case 3:
		return (rnd_int(0, 1) ? 30.0 : 45.0) * (double)rnd_int(-1000000, 1000000)
		       * (rnd_int(0, 3) == 0 ? 0x1p20 : 1);
	case 4:
		return nextafter(90.0 * (double)rnd_int(-400000, 400000), rnd_int(0, 1) ? INFINITY : -INFINITY);
	default: {
		static const double odd[] = {0.0, 0x1p-1074, 45.0, 90.0, 33554432.0, 1e300, INFINITY, NAN};
		return odd[rnd_int(0, 7)];
	}
	}
}

/* |got - want|, want exact to 256 bits */
static double err_of(mpfr_srcptr want, double got)
{
	mpfr_t d;
	double e;
	mpfr_init2(d, 256);
	mpfr_sub_d(d, want, got, MPFR_RNDN);
	e = fabs(mpfr_get_d(d, MPFR_RNDA));
	mpfr_clear(d);
	return e;
}

static void fast_degrees_sample(int iter, int fma)
{
	const double bound = ldexp(fast_trig_deg_bound(fma), -53);
	deg_bound_t b;
	mpfr_t X, S, C, V;
	mpfr_inits2(256, X, S, C, V, (mpfr_ptr)0);
	deg_bound_fast_sinvers(ldexp(fast_trig_half_deg_bound(fma), -53), &b);
	rng_start_at(iter);
	for (int j = 0; j < 20; j++) {
		double x = draw_degrees(), es, ec, esv, ev;
		deg_t r;
		if (rnd_unit() < 0.5)
			x = -x;
		r = fast_degrees_of(x, fma);
		if (!isfinite(x)) {
			ck_assert_msg(isnan(r.s) && isnan(r.c) && isnan(r.sv) && isnan(r.v),
				      "fast sincosd%s(%a) = %a, %a, sinvers %a, %a, want NaN (AXISROT_SEED=%llu "
				      "AXISROT_ITERATION=%d)", fma ? "" : "_nofma", x, r.s, r.c, r.sv, r.v,
				      (unsigned long long)rng_seed, iter);
			continue;
		}
		mpfr_set_d(X, x, MPFR_RNDN);
		mpfr_sinu(S, X, 360, MPFR_RNDN);
		mpfr_cosu(C, X, 360, MPFR_RNDN);
		mpfr_ui_sub(V, 1, C, MPFR_RNDN);
		if (fmod(x, 90) == 0) {
			/* exact, and a zero +0 */
			double ws = mpfr_get_d(S, MPFR_RNDN) + 0, wc = mpfr_get_d(C, MPFR_RNDN) + 0;
			double wv = mpfr_get_d(V, MPFR_RNDN);
			ck_assert_msg(memcmp(&r.s, &ws, sizeof ws) == 0 && memcmp(&r.c, &wc, sizeof wc) == 0 && r.sv == ws
				      && r.v == wv, "fast sincosd%s(%a) = %a, %a, sinvers %a, %a, want %a, %a, %a exactly "
				      "(AXISROT_SEED=%llu AXISROT_ITERATION=%d)", fma ? "" : "_nofma", x, r.s, r.c, r.sv,
				      r.v, ws, wc, wv, (unsigned long long)rng_seed, iter);
			continue;
		}
		es = err_of(S, r.s);
		ec = err_of(C, r.c);
		esv = err_of(S, r.sv);
		ev = err_of(V, r.v);
		ck_assert_msg(es <= bound && ec <= bound && esv <= b.s && ev <= b.v,
			      "fast sincosd%s(%a) = %a, %a, sinvers %a, %a: errors %g, %g, %g and %g units 2^-53, proved "
			      "%g, %g, %g, %g (AXISROT_SEED=%llu AXISROT_ITERATION=%d)", fma ? "" : "_nofma", x, r.s, r.c,
			      r.sv, r.v, ldexp(es, 53), ldexp(ec, 53), ldexp(esv, 53), ldexp(ev, 53), ldexp(bound, 53),
			      ldexp(bound, 53), ldexp(b.s, 53), ldexp(b.v, 53), (unsigned long long)rng_seed, iter);
	}
	mpfr_clears(X, S, C, V, (mpfr_ptr)0);
	mpfr_free_cache();
}

START_TEST(fast_degrees) { fast_degrees_sample(_i, 1); }
START_TEST(fast_degrees_nofma) { fast_degrees_sample(_i, 0); }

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
	tcase_add_loop_test(tc, fast_sincos, first, end);
	tcase_add_loop_test(tc, fast_sincos_nofma, first, end);
	tcase_add_loop_test(tc, fast_degrees, first, end);
	tcase_add_loop_test(tc, fast_degrees_nofma, first, end);
	rng_range(SAMPLES / 50, &first, &end);    /* 1000 products each, 200 quotients */
	tcase_add_loop_test(tc, round_div2, first, end);
	tcase_add_loop_test(tc, round_div2l, first, end);
	tcase_add_loop_test(tc, tiny_products, first, end);
	tcase_set_timeout(tc, 600);
	suite_add_tcase(s, tc);
	return run_suite(s, CK_NOFORK);
}
