/* SPDX-License-Identifier: MIT */
/* fast-trig -- the fast style's sine and cosine in double.

   x - k pi/2 = rh + rl by Cody and Waite's reduction in two parts (k pi/2
   as k P1, exact, and k P2, rounded), then sin and cos of rh + rl by
   Taylor's series, economized on [-R, R] by Chebyshev's polynomials
   (exactly, in rationals), the low part rl to first order, and the
   quarter turns k mod 4 on the bits, exactly.  Its error is bounded
   below from the code as printed: each operation's rounding from the
   magnitudes of its operands (half an ulp of the largest result's
   binade), on pieces of [0, R]; the polynomials' from the series left
   off, the economization and the coefficients' rounding. */
#include "fast-trig.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include <gmp.h>
#include <mpfr.h>

#include "affine.h"
#include "util.h"

#define P 53
/* below it, sin x = x and cos x = 1 within 2^-55 */
#define TINY "7.450580596923828125e-9"
/* pi/2's first part, whose products by |k| < 2^20 are exact */
#define P1_BITS 33
/* the reduced argument's bound the polynomials are economized on */
#define R_NUM 3927
#define R_DEN 5000
/* sin: the Taylor polynomial to r^19, economized to r^15; cos: to r^20,
   economized to r^16 (one degree lower would move the coefficient of r,
   or of r^2, that the code takes as exact, by 0.2 or 0.04 ulp of 1) */
#define SIN_TAYLOR 19
#define SIN_DEGREE 15
#define COS_TAYLOR 20
#define COS_DEGREE 16
#define MAX_DEGREE 21
/* the pieces of [0, R] the evaluation's error is bounded on */
#define PIECES 64

typedef struct {
	double p1, p2, two_over_pi;
	double s[SIN_DEGREE + 1], c[COS_DEGREE + 1];    /* printed: s[3], s[5], ...; c[4], c[6], ... */
	double pi2_rest, p1_rest, c_rest;   /* |pi/2 - P1 - P2|, |pi/2 - P1|, |c - 2/pi| */
	double ninetieth, d_rest;           /* 1/90 rounded, |that - 1/90| */
	double d1, d2, pi180_rest;          /* pi/180 as d1 + d2, |pi/180 - d1 - d2| */
	double approx_s, approx_c;          /* |poly - sin|, |poly - cos| on [-R, R] */
} constants_t;

static double mpfr_up(mpfr_srcptr x)
{
	return mpfr_get_d(x, MPFR_RNDU);
}

/* |q| rounded up */
static double mpq_up(const mpq_t q)
{
	mpfr_t t;
	double d;
	mpfr_init2(t, 64);
	mpfr_set_q(t, q, MPFR_RNDA);
	mpfr_abs(t, t, MPFR_RNDU);
	d = mpfr_up(t);
	mpfr_clear(t);
	return d;
}

/* Chebyshev's T_n: its integer coefficients t[0..n] */
static void chebyshev(int n, mpz_t *t)
{
	mpz_t a[MAX_DEGREE + 1], b[MAX_DEGREE + 1];
	for (int k = 0; k <= MAX_DEGREE; k++) {
		mpz_init(a[k]);    /* T_{m-1} */
		mpz_init(b[k]);    /* T_m */
	}
	mpz_set_ui(a[0], 1);
	mpz_set_ui(b[1], 1);
	for (int m = 1; m < n; m++)
		/* T_{m+1} = 2x T_m - T_{m-1}, into a, then swapped */
		for (int k = MAX_DEGREE; k >= 0; k--) {
			mpz_neg(a[k], a[k]);
			if (k > 0)
				mpz_addmul_ui(a[k], b[k - 1], 2);
			mpz_swap(a[k], b[k]);
		}
	for (int k = 0; k <= MAX_DEGREE; k++) {
		mpz_set(t[k], n == 0 ? a[k] : b[k]);
		mpz_clear(a[k]);
		mpz_clear(b[k]);
	}
}

/* R^n as a rational */
static void power_of_r(mpq_t out, int n)
{
	mpq_t r;
	mpq_init(r);
	mpq_set_ui(r, R_NUM, R_DEN);
	mpq_set_ui(out, 1, 1);
	for (int k = 0; k < n; k++)
		mpq_mul(out, out, r);
	mpq_clear(r);
}

/* The series of sin (first 1) or cos (first 0) to x^taylor, economized
   to x^degree on [-R, R], each coefficient rounded to a double into
   out[] (the first ones, 1 and -1/2, as the code takes them: exact):
   the polynomial's error against the function on [-R, R] */
static double economized(int first, int taylor, int degree, double *out)
{
	mpq_t a[MAX_DEGREE + 1], q, term, an;
	mpz_t t[MAX_DEGREE + 1], f;
	mpfr_t x;
	double err;
	mpq_inits(q, term, an, (mpq_ptr)0);
	mpz_init(f);
	for (int k = 0; k <= MAX_DEGREE; k++) {
		mpq_init(a[k]);
		mpz_init(t[k]);
		if (k % 2 != first || k > taylor)
			continue;
		mpz_fac_ui(f, (unsigned long)k);
		mpq_set_z(a[k], f);
		mpq_inv(a[k], a[k]);
		if ((k / 2) % 2)
			mpq_neg(a[k], a[k]);
	}
	/* the series left off: alternating, its terms decreasing on [-R, R],
	   so within the first one, R^(taylor+2)/(taylor+2)! */
	mpz_fac_ui(f, (unsigned long)(taylor + 2));
	power_of_r(q, taylor + 2);
	mpq_set_z(term, f);
	mpq_div(q, q, term);
	err = mpq_up(q);
	/* a_n x^n = a_n R^n T_n(x/R) / 2^(n-1) + terms of lower degree: the
	   first part, at most |a_n| R^n / 2^(n-1) on [-R, R], left off */
	for (int n = taylor; n > degree; n -= 2) {
		mpq_set(an, a[n]);
		chebyshev(n, t);
		for (int k = 0; k <= n; k++) {
			power_of_r(term, n - k);
			mpq_set_z(q, t[k]);
			mpq_mul(term, term, q);
			mpq_mul(term, term, an);
			mpq_div_2exp(term, term, (mp_bitcnt_t)(n - 1));
			mpq_sub(a[k], a[k], term);
		}
		if (mpq_sgn(a[n]) != 0)
			fatal("internal: the economization left x^%d", n);
		power_of_r(q, n);
		mpq_mul(q, q, an);
		mpq_div_2exp(q, q, (mp_bitcnt_t)(n - 1));
		err = up_add(err, mpq_up(q));
	}
	/* the coefficients as printed: |a_k - out_k| R^k each */
	mpfr_init2(x, 64);
	for (int k = 0; k <= degree; k++) {
		out[k] = 0;
		if (k % 2 != first)
			continue;
		mpfr_set_q(x, a[k], MPFR_RNDN);
		out[k] = k == 0 ? 1 : k == 1 ? 1 : k == 2 ? -0.5 : mpfr_get_d(x, MPFR_RNDN);
		mpq_set_d(q, out[k]);
		mpq_sub(q, a[k], q);
		power_of_r(term, k);
		mpq_mul(q, q, term);
		err = up_add(err, mpq_up(q));
	}
	mpfr_clear(x);
	for (int k = 0; k <= MAX_DEGREE; k++) {
		mpq_clear(a[k]);
		mpz_clear(t[k]);
	}
	mpq_clears(q, term, an, (mpq_ptr)0);
	mpz_clear(f);
	return err;
}

/* x rounded to p bits from the 512-bit value v, and |v - x| rounded up */
static double rounded(mpfr_srcptr v, mpfr_prec_t bits, double *rest)
{
	mpfr_t h, d;
	double r;
	mpfr_init2(h, bits);
	mpfr_init2(d, 512);
	mpfr_set(h, v, MPFR_RNDN);
	mpfr_sub(d, v, h, MPFR_RNDN);    /* exact */
	mpfr_abs(d, d, MPFR_RNDN);
	*rest = up_next(mpfr_up(d));
	r = mpfr_get_d(h, MPFR_RNDN);
	mpfr_clears(h, d, (mpfr_ptr)0);
	return r;
}

static const constants_t *constants(void)
{
	static constants_t k;
	static int done;
	mpfr_t v, rest;
	if (done)
		return &k;
	mpfr_inits2(512, v, rest, (mpfr_ptr)0);
	mpfr_const_pi(v, MPFR_RNDN);
	mpfr_div_2ui(v, v, 1, MPFR_RNDN);
	k.p1 = rounded(v, P1_BITS, &k.p1_rest);
	mpfr_sub_d(rest, v, k.p1, MPFR_RNDN);    /* exact */
	k.p2 = rounded(rest, P, &k.pi2_rest);
	k.pi2_rest = up_next(k.pi2_rest + 0x1p-500);    /* pi to 512 bits */
	k.p1_rest = up_next(k.p1_rest + 0x1p-500);
	mpfr_const_pi(v, MPFR_RNDN);
	mpfr_ui_div(v, 2, v, MPFR_RNDN);
	k.two_over_pi = rounded(v, P, &k.c_rest);
	k.c_rest = up_next(k.c_rest + 0x1p-500);
	mpfr_set_ui(v, 1, MPFR_RNDN);
	mpfr_div_ui(v, v, 90, MPFR_RNDN);
	k.ninetieth = rounded(v, P, &k.d_rest);
	k.d_rest = up_next(k.d_rest + 0x1p-500);
	mpfr_const_pi(v, MPFR_RNDN);
	mpfr_div_ui(v, v, 180, MPFR_RNDN);
	k.d1 = rounded(v, P, &k.pi180_rest);
	mpfr_sub_d(rest, v, k.d1, MPFR_RNDN);    /* exact */
	k.d2 = rounded(rest, P, &k.pi180_rest);
	k.pi180_rest = up_next(k.pi180_rest + 0x1p-500);
	mpfr_clears(v, rest, (mpfr_ptr)0);
	mpfr_free_cache();
	k.approx_s = economized(1, SIN_TAYLOR, SIN_DEGREE, k.s);
	k.approx_c = economized(0, COS_TAYLOR, COS_DEGREE, k.c);
	done = 1;
	return &k;
}

/* ---- the error analysis */

/* The rounding error of a result of magnitude at most X: half an ulp of
   its binade [b, 2b); where X is barely above b, those above b round to
   b, within X - b, and those below within half an ulp of [b/2, b). */
static double rnd(double X)
{
	int e;
	double b, h;
	if (X == 0)
		return 0;
	(void)frexp(X, &e);
	b = ldexp(1.0, e - 1);
	h = ldexp(1.0, e - 1 - P);
	if (X - b < h)    /* exact: X in [b, 2b) */
		h = fmax(h / 2, X - b);
	return fmax(h, 0x1p-1074);
}

/* A value as the analysis follows it: |ideal| <= m (the expression
   evaluated exactly on rh and rl), the computed one within e of it */
typedef struct {
	double m, e;
} pv_t;

static pv_t exact(double m)
{
	return (pv_t){fabs(m), 0};
}

static pv_t add(pv_t a, pv_t b)    /* a + b or a - b, rounded */
{
	double E = up_add(a.e, b.e), m = up_add(a.m, b.m);
	return (pv_t){m, up_add(E, rnd(up_add(m, E)))};
}

static pv_t mul(pv_t a, pv_t b)
{
	/* a~ b~ - a b = a (b~ - b) + b (a~ - a) + (a~ - a)(b~ - b) */
	double E = up_add(up_add(up_mul(a.m, b.e), up_mul(b.m, a.e)), up_mul(a.e, b.e)), m = up_mul(a.m, b.m);
	return (pv_t){m, up_add(E, rnd(up_add(m, E)))};
}

static pv_t fma_op(pv_t a, pv_t b, pv_t c)    /* a b + c or c - a b, rounded once */
{
	double E = up_add(up_add(up_add(up_mul(a.m, b.e), up_mul(b.m, a.e)), up_mul(a.e, b.e)), c.e);
	double m = up_add(up_mul(a.m, b.m), c.m);
	return (pv_t){m, up_add(E, rnd(up_add(m, E)))};
}

static pv_t half(pv_t a)    /* 0.5 a, exact */
{
	return (pv_t){a.m / 2, a.e / 2};
}

/* The reduction, as printed: for 2^-27 <= |x| <= XMAX, k is within 1/2 +
   eta of x 2/pi (c = 2/pi rounded, x c rounded, then to the nearest
   integer by the sum x c + 1.5 2^52, whose ulp is 1, and its low bits k
   mod 4, two's complement -- by fma, the product not rounded, within 1/2
   + eta still; or, where the compiler may reassociate, (int)(x
   c + copysign(0.5, x)), truncation towards 0 of a value moved half away
   from it, one rounding more, eb); y = x - k P1 (by fma or not) is exact (k P1 has at most 53 bits; for k
   != 0, |x| >= 1/2, so that x and k P1 are multiples of 2^-53, and |y| <
   1); w = k P2 rounded; rh = y - w, rl = (y - rh) - w, rounded.  rh + rl
   is within delta of x - k pi/2, |rh| <= R; rl is rh's rounding error
   within L, its own two roundings'. */
static void reduction(const constants_t *k, double *R, double *L, double *delta)
{
	const double xmax = FAST_TRIG_XMAX, pio2 = 1.5707963267948968;    /* above pi/2 */
	double ea = rnd(up_mul(xmax, k->two_over_pi));
	double eb = rnd(up_add(up_add(up_mul(xmax, k->two_over_pi), ea), 0.5));
	double eta = up_add(up_add(ea, eb), up_mul(xmax, k->c_rest));
	double kmax = up_add(up_add(up_mul(xmax, 0.63661977236758139), 0.5), eta);
	double ew = rnd(up_mul(kmax, fabs(k->p2)));
	double W = up_add(up_mul(kmax, fabs(k->p2)), ew);
	double Y = up_add(up_mul(pio2, up_add(0.5, eta)), up_mul(kmax, k->p1_rest));
	/* y - w, exactly, within the rest of pi/2 and w's rounding of x - k pi/2 */
	double R0 = up_add(up_add(up_mul(pio2, up_add(0.5, eta)), up_mul(kmax, k->pi2_rest)), ew);
	double ed = rnd(up_add(W, rnd(R0)));
	double erl = rnd(up_add(rnd(R0), ed));
	if (!(kmax < 0x1p20 && Y < 1))
		fatal("internal: the fast sine's reduction is not exact");
	*R = up_add(R0, rnd(R0));
	*L = up_add(ed, erl);    /* rl's own roundings; rh's is the caller's */
	*delta = up_add(up_add(ed, erl), up_add(ew, up_mul(kmax, k->pi2_rest)));
}

/* |rh| in [lo, hi]: the errors of the sine and cosine as printed (with
   fma or without: polynomials[]), of rh + rl, against their values at
   rh + rl (the polynomials' own error and the reduction's are added by
   the caller) */
static void evaluation(const constants_t *k, double lo, double hi, double L, int fma, double *es, double *ec)
{
	pv_t rh = exact(hi), rl = exact(L), z, z2, hz, ps, pc, s, t, cq;
	double pre, gap, excess, last;
	z = mul(rh, rh);
	z2 = mul(z, z);
	hz = half(z);
	if (fma) {
		/* ps = fma(z2, fma(z2, fma(z, S15, S13), fma(z, S11, S9)), fma(z, S7, S5)) */
		ps = fma_op(z2, fma_op(z2, fma_op(z, exact(k->s[15]), exact(k->s[13])),
				       fma_op(z, exact(k->s[11]), exact(k->s[9]))),
			    fma_op(z, exact(k->s[7]), exact(k->s[5])));
		/* pc = fma(z2, fma(z2, fma(z2, C16, fma(z, C14, C12)), fma(z, C10, C8)), fma(z, C6, C4)) */
		pc = fma_op(z2, fma_op(z2, fma_op(z2, exact(k->c[16]), fma_op(z, exact(k->c[14]), exact(k->c[12]))),
				       fma_op(z, exact(k->c[10]), exact(k->c[8]))),
			    fma_op(z, exact(k->c[6]), exact(k->c[4])));
		/* s = rh + fma(z * rh, fma(z, ps, S3), fma(-hz, rl, rl)) */
		t = fma_op(mul(z, rh), fma_op(z, ps, exact(k->s[3])), fma_op(hz, rl, rl));
	} else {
		/* ps = (S5 + z * S7) + z2 * ((S9 + z * S11) + z2 * (S13 + z * S15)) */
		ps = add(add(exact(k->s[5]), mul(z, exact(k->s[7]))),
			 mul(z2, add(add(exact(k->s[9]), mul(z, exact(k->s[11]))),
				     mul(z2, add(exact(k->s[13]), mul(z, exact(k->s[15])))))));
		/* pc = (C4 + z * C6) + z2 * ((C8 + z * C10) + z2 * ((C12 + z * C14) + z2 * C16)) */
		pc = add(add(exact(k->c[4]), mul(z, exact(k->c[6]))),
			 mul(z2, add(add(exact(k->c[8]), mul(z, exact(k->c[10]))),
				     mul(z2, add(add(exact(k->c[12]), mul(z, exact(k->c[14]))), mul(z2, exact(k->c[16])))))));
		/* s = rh + ((rl - hz * rl) + z * rh * (S3 + z * ps)) */
		t = add(add(rl, mul(hz, rl)), mul(mul(z, rh), add(exact(k->s[3]), mul(z, ps))));
	}
	s = add(rh, t);
	*es = s.e;
	/* c = cw + (((1 - cw) - hz) + (z2 * pc - rh * rl)), with fma
	   fma(z2, pc, -(rh * rl)), cw = 1 - hz: (1 - cw) - hz is cw's
	   rounding error, exactly (Fast2Sum: hz <= 1), so that cw plus it is
	   1 - hz~; their sum q, rounded, then 1 - hz~ + q~ rounded once */
	t = fma ? fma_op(z2, pc, mul(rh, rl)) : add(mul(z2, pc), mul(rh, rl));
	cq = add(exact(rnd(1)), t);
	pre = up_add(hz.e, cq.e);
	/* the value rounded last is at most cos(lo) + the polynomial's error
	   + |rh rl| + pre, in [1/2, 1) (half an ulp of it, 2^-54) but where
	   that reaches 1: there, within its excess over 1 of 1 */
	gap = lo * lo / 2 * (1 - lo * lo / 12) * (1 - 0x1p-50);    /* at most 1 - cos(lo) */
	excess = up_add(up_add(k->approx_c, up_mul(hi, L)), pre) - gap;
	last = excess <= 0 ? 0x1p-54 : fmax(0x1p-54, fmin(up_next(excess), 0x1p-53));
	*ec = up_add(pre, last);
}

/* The largest error of sin and cos of rh + rl as printed, |rh| <= R on
   pieces of [0, R], against sin and cos of rh + rl, with the polynomials'
   own error: |rl| within rl_own, and with rh_in_rl rh's own rounding too
   (half an ulp of |rh|), the low part the code keeps */
static double kernel_worst(const constants_t *k, double R, double rl_own, int rh_in_rl, int fma)
{
	double worst = 0;
	if (!(R <= (double)R_NUM / R_DEN * (1 - 0x1p-50)))
		fatal("internal: the fast sine's polynomials do not cover the reduced argument");
	for (int i = 0; i < PIECES; i++) {
		double lo = R * i / PIECES, hi = up_next(R * (i + 1) / PIECES), es, ec, l2, L;
		L = rh_in_rl ? up_add(rnd(up_next(hi * (1 + 0x1p-52))), rl_own) : rl_own;
		l2 = up_mul(L, L) / 2 + up_mul(L, L * L) / 6;
		evaluation(k, lo, hi, L, fma, &es, &ec);
		/* sin(rh + rl) - sin rh - rl (1 - rh^2/2): at most L rh^4/24 +
		   L^2/2 + L^3/6; cos(rh + rl) - cos rh + rh rl: L rh^3/6 + the same */
		es = up_add(up_add(es, k->approx_s), up_add(up_mul(L, up_mul(up_mul(hi, hi), up_mul(hi, hi))) / 24 * (1 + 0x1p-50), up_next(l2)));
		ec = up_add(up_add(ec, k->approx_c), up_add(up_mul(L, up_mul(up_mul(hi, hi), hi)) / 6 * (1 + 0x1p-50), up_next(l2)));
		worst = fmax(worst, fmax(es, ec));
	}
	return worst;
}

double fast_trig_bound(int fma)
{
	static double bounds[2];
	double *bound = &bounds[fma != 0];
	const constants_t *k;
	double R, lo_own, delta, worst;
	if (*bound > 0)
		return *bound;
	k = constants();
	reduction(k, &R, &lo_own, &delta);
	/* rl: rh's rounding (at most half an ulp of |y - w| <= hi (1 +
	   2^-52)) and the two of its own */
	worst = up_add(kernel_worst(k, R, lo_own, 1, fma), delta);
	*bound = up_next(fmax(worst, 0x1p-55) * 0x1p53);
	return *bound;
}

/* The reduction of degrees, as printed: for |x| <= DMAX (beyond, x is
   first fmod(x, 360), exact, |x| < 360), k is within 1/2 + eta of x/90
   (c = 1/90 rounded; x c + 1.5 2^52 rounded, or where the compiler may
   reassociate (int)(x c + copysign(0.5, x)): as reduction() takes them);
   r = x - 90 k is exact: 90 k is an integer below 2^53; for |x| >= 32,
   x's ulp is a power of two at most 1 and at least 2^-47, so that r is a
   multiple of it below 64 in magnitude (53 bits); below 32, |x c| < 1/2
   and k = 0.  Then r pi/180 as rh = r D1 rounded, and with fma rl = (r D1
   - rh) + r D2 (the first exact), without it rl = r D2, rh's rounding
   left in the argument's error: rh + rl is within delta of r pi/180,
   |rh| <= R, rl within rl_own (with fma, beside rh's rounding).  With
   half, the same of r pi/360, by d1/2 and d2/2. */
static void reduction_deg(const constants_t *k, int fma, int half, double *R, double *rl_own, double *delta)
{
	const double xmax = FAST_TRIG_DMAX;
	double ea = rnd(up_mul(xmax, k->ninetieth));
	double eb = rnd(up_add(up_add(up_mul(xmax, k->ninetieth), ea), 0.5));
	double eta = up_add(up_add(ea, eb), up_mul(xmax, k->d_rest));
	double kmax = up_add(up_add(up_mul(xmax, k->ninetieth), 0.5), eta);
	double rmax = up_mul(90, up_add(0.5, eta));
	double scale = half ? 0.5 : 1;    /* pi/360 as d1/2 + d2/2, exactly */
	double yh = up_mul(rmax, fabs(k->d1) * scale), eh = rnd(yh);
	double y2 = up_mul(rmax, fabs(k->d2) * scale), e2 = rnd(y2);
	double arg = up_mul(rmax, k->pi180_rest * scale);
	if (!(up_mul(kmax, 90) < 0x1p52 && rmax < 64 && up_add(up_mul(32, k->ninetieth), rnd(1)) < 0.5))
		fatal("internal: the fast sine's reduction of degrees is not exact");
	*R = up_add(yh, eh);
	if (fma) {
		/* rl = e + r D2, |e| <= eh: that sum's rounding */
		double es = rnd(up_add(up_add(eh, y2), e2));
		*rl_own = up_add(up_add(y2, e2), es);
		*delta = up_add(arg, up_add(e2, es));
	} else {
		*rl_own = up_add(y2, e2);
		*delta = up_add(arg, up_add(e2, eh));
	}
}

/* The helpers' of degrees, of the angle or (half) of half of it */
static double deg_helper_bound(int fma, int half)
{
	static double bounds[2][2];
	double *bound = &bounds[fma != 0][half != 0];
	const constants_t *k;
	double R, rl_own, delta, worst;
	if (*bound > 0)
		return *bound;
	k = constants();
	reduction_deg(k, fma, half, &R, &rl_own, &delta);
	/* where |r| is 45 (fast_sincosd), the cosine is the sine's magnitude,
	   within the sine's error of |sin(r pi/180)| = cos(r pi/180): the
	   same bound */
	worst = up_add(kernel_worst(k, R, rl_own, fma, fma), delta);
	*bound = up_next(fmax(worst, 0x1p-55) * 0x1p53);
	return *bound;
}

double fast_trig_deg_bound(int fma)
{
	return deg_helper_bound(fma, 0);
}

double fast_trig_half_deg_bound(int fma)
{
	return deg_helper_bound(fma, 1);
}

/* ---- the printed helper: each expression as evaluation() follows it */

static void print_constant(FILE *out, double x)
{
	char buf[40];
	snprintf(buf, sizeof buf, "%.17g", x);
	if (strtod(buf, NULL) != x)
		fatal("internal: %s does not read back as the constant", buf);
	fprintf(out, "%s%s", buf, strchr(buf, '.') || strchr(buf, 'e') ? "" : ".0");
}

/* Print template, each {sN} or {cN} the coefficient of x^N of the sine's
   or the cosine's polynomial */
static void print_template(FILE *out, const constants_t *k, const char *t)
{
	while (*t) {
		if (*t == '{') {
			char *end;
			long n = strtol(t + 2, &end, 10);
			if (*end != '}' || n < 0 || n > (t[1] == 's' ? SIN_DEGREE : COS_DEGREE))
				fatal("internal: the fast sine's template reads %.8s", t);
			print_constant(out, t[1] == 's' ? k->s[n] : k->c[n]);
			t = end + 1;
		} else {
			fputc(*t++, out);
		}
	}
}

/* k mod 4 quarter turns, into rs and rc from s and c */
static void print_quarter_turns(FILE *out)
{
	fputs("\t/* k mod 4 quarter turns (kq's low bits): sin and cos exchanged where k\n"
	      "\t   is odd, and negated, on their bits */\n"
	      "\tmemcpy(&bs, &s, sizeof bs);\n\tmemcpy(&bc, &c, sizeof bc);\n"
	      "\todd = (uint64_t)0 - (kq & 1);\n"
	      "\tns = (kq & 2) << 62;\n\tnc = ((kq + 1) & 2) << 62;\n"
	      "\trs = ((bs & ~odd) | (bc & odd)) ^ ns;\n"
	      "\trc = ((bc & ~odd) | (bs & odd)) ^ nc;\n", out);
}

/* The polynomials, as evaluation() follows them */
static const char *const polynomials[2] = {
	"\tps = ({s5} + z * {s7}) + z2 * (({s9} + z * {s11}) + z2 * ({s13} + z * {s15}));\n"
	"\tpc = ({c4} + z * {c6}) + z2 * (({c8} + z * {c10}) + z2 * (({c12} + z * {c14}) + z2 * {c16}));\n"
	"\ts = rh + ((rl - hz * rl) + z * rh * ({s3} + z * ps));\n"
	"\tcw = 1 - hz;\n"
	"\tc = cw + (((1 - cw) - hz) + (z2 * pc - rh * rl));\n",
	"\tps = fma(z2, fma(z2, fma(z, {s15}, {s13}), fma(z, {s11}, {s9})), fma(z, {s7}, {s5}));\n"
	"\tpc = fma(z2, fma(z2, fma(z2, {c16}, fma(z, {c14}, {c12})), fma(z, {c10}, {c8})), fma(z, {c6}, {c4}));\n"
	"\ts = rh + fma(z * rh, fma(z, ps, {s3}), fma(-hz, rl, rl));\n"
	"\tcw = 1 - hz;\n"
	"\tc = cw + (((1 - cw) - hz) + fma(z2, pc, -(rh * rl)));\n",
};

/* The helpers' type and the rare arguments' libm calls, guarded: both
   helpers' (in radians and in degrees) */
static void print_sc_type(FILE *out, const char *h, const char *q)
{
	fprintf(out, "\n#ifndef %ssc_DEFINED\n#define %ssc_DEFINED\n#include <stdint.h>\n#include <string.h>\n", h, h);
	fprintf(out, "typedef struct {\n\tdouble s, c;\n} %ssc;\n\n", h);
	fprintf(out, "%sstatic %sUNUSED %ssc %ssincos_rare(double x)\n{\n\t%ssc out;\n", q, h, h, h, h);
	fprintf(out, "\tif (fabs(x) < " TINY ") {\n\t\tout.s = x;\n\t\tout.c = 1;\n\t} else {\n"
		"\t\tout.s = sin(x);\n\t\tout.c = cos(x);\n\t}\n\treturn out;\n}\n#endif\n");
}

const char *fast_trig_deg_name(int fma)
{
	return fma ? "fast_sincosd" : "fast_sincosd_nofma";
}

const char *fast_trig_sinvers_name(int fma)
{
	return fma ? "fast_sinvers_deg" : "fast_sinvers_deg_nofma";
}

const char *fast_trig_name(int fma)
{
	return fma ? "sincos" : "sincos_nofma";
}

/* The shift to the nearest integer of x c, into kd, its low bits in kq
   (as reduction() and reduction_deg() take it) */
static void print_nearest(FILE *out, double c, int fma)
{
	fputs("#if defined(__FAST_MATH__)\n\t{\n\t\tconst int k = (int)(x * ", out);
	print_constant(out, c);
	fputs(" + copysign(0.5, x));\n\t\tkd = (double)k;\n\t\tkq = (uint64_t)(int64_t)k;\n\t}\n#else\n", out);
	fputs(fma ? "\tkd = fma(x, " : "\tkd = x * ", out);
	print_constant(out, c);
	fputs(fma ? ", 6755399441055744.0);\n" : " + 6755399441055744.0;\n", out);
	fputs("\tmemcpy(&kq, &kd, sizeof kq);\n\tkd -= 6755399441055744.0;\n#endif\n", out);
}

void fast_trig_print(FILE *out, const char *helper, const char *qualifier, const char *inline_word, int fma)
{
	const constants_t *k = constants();
	const char *h = helper, *q = qualifier, *name = fast_trig_name(fma);
	print_sc_type(out, h, q);
	fprintf(out, "\n#ifndef %s%s_DEFINED\n#define %s%s_DEFINED\n", h, name, h, name);
	fprintf(out, "/* sin x and cos x in plain double arithmetic, for the fast style, one\n"
		"   reduction for both (gen/fast-trig.c proves them within %.3g ulp of 1,\n"
		"   2^-53 each, for 2^-27 <= |x| <= 2^19): x - k pi/2 as hi + lo by Cody\n"
		"   and Waite's reduction, Taylor's series economized on [-pi/4, pi/4]%s,\n"
		"   the quarter turns exactly; below, (x, 1); beyond, and infinities and\n"
		"   NaN, libm's */\n", fast_trig_bound(fma), fma ? " (by fma)" : "");
	fprintf(out, "%s%s%sUNUSED %ssc %s%s(double x)\n{\n\t%ssc out;\n", q, inline_word, h, h, h, name, h);
	fputs("\tuint64_t bs, bc, odd, ns, nc, rs, rc, kq;\n\tdouble kd, y, w, rh, rl, z, z2, hz, ps, pc, s, cw, c;\n", out);
	fprintf(out, "\tif (!(fabs(x) >= " TINY " && fabs(x) <= %.1f))\n\t\treturn %ssincos_rare(x);\n", FAST_TRIG_XMAX, h);
	/* k, x 2/pi to an integer: by the shift 1.5 2^52, whose sum holds k
	   in its low bits (no conversion on the path); where the compiler
	   may reassociate, which would undo the shift, converted */
	print_nearest(out, k->two_over_pi, fma);
	fputs(fma ? "\ty = fma(-kd, " : "\ty = x - kd * ", out);
	print_constant(out, k->p1);
	fputs(fma ? ", x);    /* exact */\n\tw = kd * " : ";    /* exact */\n\tw = kd * ", out);
	print_constant(out, k->p2);
	fputs(";\n\trh = y - w;\n\trl = (y - rh) - w;\n\tz = rh * rh;\n\tz2 = z * z;\n\thz = 0.5 * z;\n", out);
	print_template(out, k, polynomials[fma != 0]);
	print_quarter_turns(out);
	fputs("\tmemcpy(&out.s, &rs, sizeof rs);\n\tmemcpy(&out.c, &rc, sizeof rc);\n\treturn out;\n}\n#endif\n", out);
}

/* The helpers of degrees' reduction and polynomials, as reduction_deg
   takes them (of r pi/180, or with half of r pi/360): s and c from x */
static void print_deg_kernel(FILE *out, const constants_t *k, int fma, int half)
{
	double scale = half ? 0.5 : 1;
	fprintf(out, "\tif (!(fabs(x) <= %.1f))\n\t\tx = fmod(x, 360.0);    /* NaN where x is not finite */\n",
		FAST_TRIG_DMAX);
	print_nearest(out, k->ninetieth, fma);
	fputs(fma ? "\tr = fma(-kd, 90.0, x);    /* exact */\n\trh = r * " : "\tr = x - kd * 90.0;    /* exact */\n\trh = r * ", out);
	print_constant(out, k->d1 * scale);
	if (fma) {
		fputs(";\n\trl = fma(r, ", out);
		print_constant(out, k->d1 * scale);
		fputs(", -rh) + r * ", out);
	} else {
		fputs(";\n\trl = r * ", out);
	}
	print_constant(out, k->d2 * scale);
	fputs(";\n\tz = rh * rh;\n\tz2 = z * z;\n\thz = 0.5 * z;\n", out);
	print_template(out, k, polynomials[fma != 0]);
}

void fast_trig_deg_print(FILE *out, const char *helper, const char *qualifier, const char *inline_word, int fma)
{
	const constants_t *k = constants();
	const char *h = helper, *q = qualifier, *name = fast_trig_deg_name(fma);
	print_sc_type(out, h, q);
	fprintf(out, "\n#ifndef %s%s_DEFINED\n#define %s%s_DEFINED\n", h, name, h, name);
	fprintf(out, "/* sin x and cos x, x in degrees, in plain double arithmetic, for the\n"
		"   fast style, one reduction for both (gen/fast-trig.c proves them within\n"
		"   %.3g ulp of 1, 2^-53 each): beyond 2^25, x first reduced by fmod, which\n"
		"   is exact; x - 90 k exactly, for the nearest quarter turn k, so that\n"
		"   at multiples of 90 both are exact; that times pi/180 as hi + lo%s;\n"
		"   the radians' helper's polynomials on it, and the quarter turns\n"
		"   exactly.  At 45 degrees the cosine is the sine's magnitude, which is\n"
		"   correctly rounded there; a zero is +0, as the double-word helpers' */\n",
		fast_trig_deg_bound(fma), fma ? " (by fma)" : " (hi rounded)");
	fprintf(out, "%s%s%sUNUSED %ssc %s%s(double x)\n{\n\t%ssc out;\n", q, inline_word, h, h, h, name, h);
	fputs("\tuint64_t bs, bc, odd, ns, nc, rs, rc, kq;\n\tdouble kd, r, rh, rl, z, z2, hz, ps, pc, s, cw, c;\n", out);
	print_deg_kernel(out, k, fma, 0);
	fputs("\tif (fabs(r) == 45)\n\t\tc = fabs(s);\n", out);
	print_quarter_turns(out);
	fputs("\tmemcpy(&out.s, &rs, sizeof rs);\n\tmemcpy(&out.c, &rc, sizeof rc);\n"
	      "\tout.s += 0.0;\n\tout.c += 0.0;\n\treturn out;\n}\n#endif\n", out);
}

void fast_trig_sinvers_print(FILE *out, const char *helper, const char *qualifier, const char *inline_word, int fma)
{
	const constants_t *k = constants();
	const char *h = helper, *q = qualifier, *name = fast_trig_sinvers_name(fma);
	fprintf(out, "\n#ifndef %s%s_DEFINED\n#define %s%s_DEFINED\n#include <stdint.h>\n#include <string.h>\n",
		h, name, h, name);
	fprintf(out, "/* sin x and 1 - cos x, x in degrees, in plain double arithmetic, for the\n"
		"   fast style: x reduced as the fast sin and cos of degrees reduce it, to\n"
		"   r = x - 90 k exactly, sin and cos of r/2 (r pi/360 as hi + lo%s) by\n"
		"   the same polynomials (proved within %.3g ulp of 1, 2^-53 each), then\n"
		"   the double angle and the quarter turns as sinvers_deg's: at a\n"
		"   multiple of 90 both are exact */\n",
		fma ? ", by fma" : "", fast_trig_half_deg_bound(fma));
	fprintf(out, "%s%s%sUNUSED %ssv %s%s(double x)\n{\n\t%ssv out;\n", q, inline_word, h, h, h, name, h);
	fputs("\tuint64_t kq;\n\tdouble kd, r, rh, rl, z, z2, hz, ps, pc, s, cw, c, sn, vs, cs;\n", out);
	print_deg_kernel(out, k, fma, 1);
	fputs("\tsn = 2 * s * c;\n\tvs = 2 * s * s;\n\tcs = 1 - vs;\n", out);
	fputs("\tswitch (kq & 3) {\n\tcase 0: out.s = sn; out.v = vs; break;\n"
	      "\tcase 1: out.s = cs; out.v = 1 + sn; break;\n"
	      "\tcase 2: out.s = -sn; out.v = 2 - vs; break;\n"
	      "\tdefault: out.s = -cs; out.v = 1 - sn; break;\n\t}\n\treturn out;\n}\n#endif\n", out);
}
