/* SPDX-License-Identifier: MIT */
/* deg-bound -- the error of the helpers of angles in degrees (deg-bound.h).

   Each helper reduces x exactly: d = fmod(x, 360) and the rest r = d - 90 k
   of the nearest quarter turn k are exact (dd.c, reduce_deg), |r| <= 45.
   What rounds is what follows, taken here operation by operation
   (dd-bound.h): the rest in radians, pi/n r with pi/n as the type holds it,
   sin and cos of that, the double angle's products and the quarter turns'
   sums; the bound is the largest over the four quarter turns.  The fast
   style's helpers in double (fast-trig.c) reduce x otherwise, and bound
   their sin and cos there; the double angle is bounded here. */
#include "deg-bound.h"

#include <math.h>

#include <gmp.h>
#include <mpfr.h>

#include "affine.h"
#include "dd.h"

/* pi/n as the helpers hold it (pi_over_split): a double-word (pair) or
   its hi part alone */
static ddq_t pi_over(long n, int p, int pair)
{
	mpfr_t x, hi, lo;
	ddq_t q;
	mpfr_inits2((mpfr_prec_t)p, hi, lo, (mpfr_ptr)0);
	pi_over_split(n, p, hi, lo);
	if (!pair)
		mpfr_set_zero(lo, 1);
	mpfr_init2(x, 1024);
	mpfr_const_pi(x, MPFR_RNDU);
	mpfr_div_ui(x, x, (unsigned long)n, MPFR_RNDU);
	q.m = mpfr_get_d(x, MPFR_RNDU);
	mpfr_const_pi(x, MPFR_RNDN);
	mpfr_div_ui(x, x, (unsigned long)n, MPFR_RNDN);
	mpfr_sub(x, x, hi, MPFR_RNDN);    /* exact at 1024 bits */
	mpfr_sub(x, x, lo, MPFR_RNDN);
	mpfr_abs(x, x, MPFR_RNDN);
	/* pi/n to 1024 bits is off by far below 2^-1000 */
	q.e = up_add(mpfr_get_d(x, MPFR_RNDU), 0x1p-1000);
	mpfr_abs(lo, lo, MPFR_RNDN);
	q.l = mpfr_get_d(lo, MPFR_RNDU);
	mpfr_clears(x, hi, lo, (mpfr_ptr)0);
	mpfr_free_cache();
	return q;
}

static ddq_t twice(ddq_t a)
{
	return ddq_exact(2 * a.m, 2 * a.e, 2 * a.l);    /* by 2: exact */
}

static double max4(double a, double b, double c, double d)
{
	return fmax(fmax(a, b), fmax(c, d));
}

int deg_bound_dd(int p, deg_bound_t *b, const char **why)
{
	const ddq_t rest = ddq_exact(45, 0, 0), one = ddq_exact(1, 0, 0), two = ddq_exact(2, 0, 0);
	ddq_t h, hs, hc, s, k, c, vs1, vs2;
	double ek, lk;
	if (!dd_kernel_bound(p, &ek, &lk, why))    /* the helpers as analysed */
		return 0;
	/* sinvers_deg: h = (pi/360) r, |h| <= pi/8; sin and cos of h within
	   the kernel's error of sin and cos of the computed h, within h.e of
	   the exact h's (sin and cos are 1-Lipschitz) */
	h = ddq_mul(pi_over(360, p, 1), rest, p);
	if (!dd_table_bound(up_add(h.m, h.e), h.l, p, &hs, &hc)) {
		*why = "the degrees' argument is outside the table kernel's conditions";
		return 0;
	}
	hs.e = up_add(hs.e, h.e);
	hc.e = up_add(hc.e, h.e);
	s = twice(ddq_mul(hs, hc, p));    /* sin 2h */
	k = twice(ddq_mul(hs, hs, p));    /* 1 - cos 2h */
	c = ddq_add(one, k, p);           /* sub_dq(1, k) */
	vs1 = ddq_add(s, one, p);         /* add_qd(s, 1), sub_dq(1, s) */
	vs2 = ddq_add(two, k, p);         /* sub_dq(2, k) */
	b->s = fmax(s.e, c.e);
	b->v = max4(k.e, vs1.e, vs2.e, 0);
	b->lo = max4(s.l, c.l, k.l, fmax(vs1.l, vs2.l));
	/* sincos_deg: h = (pi/180) r, |h| <= pi/4, the quarter turns in the
	   table's index (its entries' images, exactly) */
	h = ddq_mul(pi_over(180, p, 1), rest, p);
	if (!dd_table_bound(up_add(h.m, h.e), h.l, p, &hs, &hc)) {
		*why = "the degrees' argument is outside the table kernel's conditions";
		return 0;
	}
	b->sc = up_add(fmax(hs.e, hc.e), h.e);
	b->sc_lo = fmax(hs.l, hc.l);
	return 1;
}

/* libm's sin or cos of the computed a, |result| at most m <= 1: within
   ulps ulps of the function of the computed a (an ulp of y at most 2u|y|,
   and u below 1, which only cos 0 reaches, exactly), within a.e of that
   of the exact a */
static ddq_t libm_call(ddq_t a, double m, double ulps, int p)
{
	double u = ldexp(1.0, -p), ulp = m >= 0.5 ? u : up_mul(2 * u, m);
	return ddq_exact(m, up_add(a.e, up_mul(ulps, ulp)), 0);
}

/* sinvers_deg's double angle and quarter turns in plain arithmetic, from
   sin h and cos h within their errors: into b->s and b->v */
static void plain_sinvers(ddq_t sh, ddq_t ch, int p, deg_bound_t *b)
{
	const ddq_t one = ddq_exact(1, 0, 0), two = ddq_exact(2, 0, 0);
	ddq_t sn, vs, cs, vs1, vs2;
	sn = ddq_fmul(twice(sh), ch, p);    /* 2 * sh * ch: 2 sh exact */
	vs = ddq_fmul(twice(sh), sh, p);
	cs = ddq_fadd(one, vs, p);
	vs1 = ddq_fadd(one, sn, p);         /* 1 + sn, 1 - sn */
	vs2 = ddq_fadd(two, vs, p);         /* 2 - vs */
	b->s = fmax(sn.e, cs.e);
	b->v = max4(vs.e, vs1.e, vs2.e, 0);
}

void deg_bound_plain(int p, double libm_ulps, deg_bound_t *b)
{
	const ddq_t rest = ddq_exact(45, 0, 0);
	ddq_t h, sh, ch;
	/* sinvers_deg: h = r (pi/360) rounded, |h| <= pi/8; |sin h| <= |h| */
	h = ddq_fmul(rest, pi_over(360, p, 0), p);
	sh = libm_call(h, up_add(h.m, h.e), libm_ulps, p);
	ch = libm_call(h, 1, libm_ulps, p);
	plain_sinvers(sh, ch, p, b);
	b->lo = b->sc_lo = 0;
	/* sind, cosd: r (pi/180) rounded, then libm's sin or cos of it */
	h = ddq_fmul(rest, pi_over(180, p, 0), p);
	b->sc = h.e;
}

void deg_bound_fast_sinvers(double half_err, deg_bound_t *b)
{
	/* |h| <= pi/8 (and its error): |sin h| below 0.4 */
	plain_sinvers(ddq_exact(0.4, half_err, 0), ddq_exact(1, half_err, 0), 53, b);
}

int deg_bound_printed(int p, double libm_ulps, int dd_sinvers, int dd_sc, deg_bound_t *b, const char **why)
{
	deg_bound_t plain;
	deg_bound_plain(p, libm_ulps, &plain);
	if (!dd_sinvers && !dd_sc) {
		*b = plain;
		return 1;
	}
	if (!deg_bound_dd(p, b, why))
		return 0;
	if (!dd_sinvers) {
		double sc = b->sc;
		*b = plain;
		b->sc = sc;
	}
	return 1;
}
