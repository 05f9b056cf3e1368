/* SPDX-License-Identifier: MIT */
/* dd-body.h -- the double-word helpers of one type against MPFR.
   Included with T, P (the helpers' prefix, e.g. tdd__dd), SFX, MANT (the
   type's bits) and TNAME defined. */

#define PF_(p, n) p##_##n
#define PF(p, n) PF_(p, n)
#define H(n) PF(P, n)

/* hi + lo exactly, at 4 MANT bits */
static void SFX(dd_value)(mpfr_t r, T hi, T lo)
{
	mpfr_t l;
	mpfr_init2(l, 4 * MANT);
	mpfr_set_ld(r, hi, MPFR_RNDN);
	mpfr_set_ld(l, lo, MPFR_RNDN);
	mpfr_add(r, r, l, MPFR_RNDN);
	mpfr_clear(l);
}

/* |got - want| / scale, as a power of two */
static double SFX(err_log2)(T hi, T lo, mpfr_srcptr want, long double scale)
{
	mpfr_t g;
	double e;
	mpfr_init2(g, 4 * MANT);
	SFX(dd_value)(g, hi, lo);
	mpfr_sub(g, g, want, MPFR_RNDN);
	mpfr_abs(g, g, MPFR_RNDN);
	mpfr_div_d(g, g, (double)scale, MPFR_RNDN);
	e = mpfr_zero_p(g) ? -1000 : log2(mpfr_get_d(g, MPFR_RNDU));
	mpfr_clear(g);
	return e;
}

/* a double-word of magnitude 2^[-e, e], its lo random within half an ulp */
static P SFX(rnd_dd)(int e)
{
	T hi = (T)rnd_logu(ldexpl(1, -e), ldexpl(1, e));
	T lo = hi * (T)((rnd_unit() - 0.5L) * ldexpl(1, -MANT));
	return H(fast)(hi, lo);
}

#define CHECK_OP(name, bound, got, want, scale)                                                        \
	do {                                                                                           \
		double e_ = SFX(err_log2)((got).hi, (got).lo, want, scale);                             \
		if (e_ > (bound))                                                                      \
			ck_abort_msg("%s %s: error 2^%.1f of the scale, above 2^%d (AXISROT_SEED=%llu "  \
				     "AXISROT_ITERATION=%d; x = %La + %La, y = %La + %La)", TNAME, name, e_, \
				     (bound), (unsigned long long)rng_seed, iter, (long double)x.hi,  \
				     (long double)x.lo, (long double)y.hi, (long double)y.lo);            \
	} while (0)

static void SFX(dd_sample)(int iter)
{
	P x, y, r;
	T b;
	mpfr_t X, Y, W, B;
	long double sx, sy;
	rng_start_at(iter);
	x = SFX(rnd_dd)(30);
	y = SFX(rnd_dd)(30);
	b = (T)rnd_logu(1e-9L, 1e9L) * (rnd_unit() < 0.5 ? -1 : 1);
	sx = fabsl((long double)x.hi);
	sy = fabsl((long double)y.hi);
	mpfr_inits2(4 * MANT, X, Y, W, B, (mpfr_ptr)0);
	SFX(dd_value)(X, x.hi, x.lo);
	SFX(dd_value)(Y, y.hi, y.lo);
	mpfr_set_ld(B, b, MPFR_RNDN);
	/* sums: to 2^-(2 MANT - 4) of the operands' magnitude (no renormalization) */
	mpfr_add(W, X, Y, MPFR_RNDN);
	r = H(add_qq)(x, y);
	CHECK_OP("add_qq", -(2 * MANT - 4), r, W, fmaxl(sx, sy));
	mpfr_sub(W, X, Y, MPFR_RNDN);
	r = H(sub_qq)(x, y);
	CHECK_OP("sub_qq", -(2 * MANT - 4), r, W, fmaxl(sx, sy));
	mpfr_add(W, X, B, MPFR_RNDN);
	r = H(add_qd)(x, b);
	CHECK_OP("add_qd", -(2 * MANT - 4), r, W, fmaxl(sx, fabsl((long double)b)));
	mpfr_set_ld(W, x.hi, MPFR_RNDN);
	mpfr_add(W, W, B, MPFR_RNDN);
	r = H(add_dd)(x.hi, b);
	CHECK_OP("add_dd (exact)", -1000, r, W, 1);
	/* products: exact for two plain numbers, else to 2^-(2 MANT - 4) */
	mpfr_set_ld(W, x.hi, MPFR_RNDN);
	mpfr_mul(W, W, B, MPFR_RNDN);
	r = H(mul_dd)(x.hi, b);
	CHECK_OP("mul_dd (exact)", -1000, r, W, 1);
	mpfr_mul(W, X, Y, MPFR_RNDN);
	r = H(mul_qq)(x, y);
	CHECK_OP("mul_qq", -(2 * MANT - 4), r, W, sx * sy);
	mpfr_mul(W, X, B, MPFR_RNDN);
	r = H(mul_qd)(x, b);
	CHECK_OP("mul_qd", -(2 * MANT - 4), r, W, sx * fabsl((long double)b));
	/* quotients and square root: to 2^-(2 MANT - 6) */
	mpfr_div(W, X, Y, MPFR_RNDN);
	r = H(div_qq)(x, y);
	CHECK_OP("div_qq", -(2 * MANT - 6), r, W, sx / sy);
	mpfr_div(W, X, B, MPFR_RNDN);
	r = H(div_qd)(x, b);
	CHECK_OP("div_qd", -(2 * MANT - 6), r, W, sx / fabsl((long double)b));
	mpfr_set_ld(W, x.hi, MPFR_RNDN);
	mpfr_div(W, W, Y, MPFR_RNDN);
	r = H(div_dq)(x.hi, y);
	CHECK_OP("div_dq", -(2 * MANT - 6), r, W, sx / sy);
	mpfr_abs(W, X, MPFR_RNDN);
	mpfr_sqrt(W, W, MPFR_RNDN);
	r = H(sqrt_q)(x.hi < 0 ? H(neg)(x) : x);
	CHECK_OP("sqrt_q", -(2 * MANT - 6), r, W, sqrtl(sx));
	/* sin and cos: the Taylor tails are plain, so to 2^-(MANT + 5) absolute,
	   for every finite x: Cody and Waite's reduction where |x| <= 1e6 (double)
	   or 1e9 (long double), Payne and Hanek's beyond */
	{
		/* Cody and Waite's range, and half the time Payne and Hanek's, up
		   to the type's largest finite */
		T t = rnd_unit() < 0.5 ? (T)rnd_logu(1e-12L, MANT > 53 ? 1e9L : 1e6L)
				       : (T)ldexpl(0.5L + 0.5L * rnd_unit(), rnd_int(20, MANT > 53 ? 16383 : 1023));
		t *= rnd_unit() < 0.5 ? -1 : 1;
		H(sc) sc = H(sincos)(t);
		mpfr_t S, C, A;
		mpfr_inits2(4 * MANT, S, C, A, (mpfr_ptr)0);
		mpfr_set_ld(A, t, MPFR_RNDN);
		mpfr_sin_cos(S, C, A, MPFR_RNDN);
		x.hi = t, x.lo = 0, y = x;
		CHECK_OP("sincos (sin)", -(MANT + 5), sc.s, S, 1);
		CHECK_OP("sincos (cos)", -(MANT + 5), sc.c, C, 1);
		/* and relative to sin itself, for small angles (no reduction) */
		if (fabsl((long double)t) < 0.7L)
			CHECK_OP("sincos (sin, relative)", -(MANT + 5), sc.s, S, fabsl((long double)t));
		mpfr_clears(S, C, A, (mpfr_ptr)0);
	}
	mpfr_clears(X, Y, W, B, (mpfr_ptr)0);
}

/* round_div2: (hi + lo) / p rounded once to the type, p = 2^k, where the
   quotient is below the least normal too (rounded to the subnormal grid
   g = 2^(emin - MANT + 1)): at random around the least normal, and at
   the grid's midpoints (hi / p half way between two multiples of g, lo of
   either sign or 0, which decides the tie) */
static void SFX(round_div2_sample)(int iter)
{
	const int emin = (MANT > 53 ? LDBL_MIN_EXP : DBL_MIN_EXP) - 1;    /* the least normal, 2^emin */
	rng_start_at(iter);
	for (int j = 0; j < 200; j++) {
		int k = rnd_int(0, 120), tie = k > 0 && rnd_int(0, 1);
		T p = (T)ldexpl(1, k), hi, lo, got;
		long double want;
		mpfr_t v, n;
		if (tie) {    /* (2m + 1) g/2 p, m below 2^(MANT-1) */
			uint64_t m = rnd_u64() >> rnd_int(64 - MANT + 1, 63);
			int side = rnd_int(-1, 1);
			hi = (T)ldexpl((long double)(2 * m + 1), emin - MANT + k);
			lo = side ? (T)(side * hi * ldexpl(1, -MANT - rnd_int(1, 12))) : 0;
		} else {
			hi = (T)ldexpl(0.5L + 0.5L * rnd_unit(), rnd_int(emin - MANT - 2, emin + 2) + k);
			lo = hi * (T)((rnd_unit() - 0.5L) * ldexpl(1, -MANT + rnd_int(0, 3)));
		}
		if (rnd_unit() < 0.5)
			hi = -hi, lo = -lo;
		got = H(round_div2)(H(make)(hi, lo), p);
		mpfr_inits2(4 * MANT, v, n, (mpfr_ptr)0);
		SFX(dd_value)(v, hi, lo);
		mpfr_div_2si(v, v, k, MPFR_RNDN);    /* exact */
		if (mpfr_zero_p(v) || mpfr_get_exp(v) <= emin + 1) {    /* below 2^(emin+1), on the grid g: */
			mpfr_mul_2si(n, v, MANT - 1 - emin, MPFR_RNDN);    /* to the nearest, ties to even */
			mpfr_rint(n, n, MPFR_RNDN);
			mpfr_mul_2si(n, n, emin - MANT + 1, MPFR_RNDN);
			want = mpfr_get_ld(n, MPFR_RNDN);    /* on the grid: exact */
		} else {
			mpfr_prec_round(v, MANT, MPFR_RNDN);
			want = mpfr_get_ld(v, MPFR_RNDN);
		}
		mpfr_clears(v, n, (mpfr_ptr)0);
		if (!((long double)got == want && !signbit(got) == !signbit(want)))
			ck_abort_msg("%s round_div2(%La + %La, 2^%d) = %La, want %La (AXISROT_SEED=%llu AXISROT_ITERATION=%d)",
				     TNAME, (long double)hi, (long double)lo, k, (long double)got, want,
				     (unsigned long long)rng_seed, iter);
	}
}

/* ---- the helpers held to their proved bounds (gen/dd-bound.c, gen/dd.c) */

/* |v| as a double, rounded up (down: mag_down) */
static double SFX(mag_up)(T v)
{
	double d = (double)fabsl((long double)v);
	return (long double)d < fabsl((long double)v) ? nextafter(d, INFINITY) : d;
}

static double SFX(mag_down)(T v)
{
	double d = (double)fabsl((long double)v);
	return (long double)d > fabsl((long double)v) ? nextafter(d, 0) : d;
}

static ddmag_t SFX(mag_of)(P x)
{
	return (ddmag_t){SFX(mag_up)(x.hi), SFX(mag_up)(x.lo)};
}

/* |got - want| against bound, and |got.lo| against lo */
#define CHECK_PROVED(name, got, want, bnd_, lobnd_)                                                       \
	do {                                                                                           \
		mpfr_t g_;                                                                             \
		double e_;                                                                             \
		mpfr_init2(g_, 4 * MANT);                                                              \
		SFX(dd_value)(g_, (got).hi, (got).lo);                                                  \
		mpfr_sub(g_, g_, want, MPFR_RNDA);                                                      \
		e_ = fabs(mpfr_get_d(g_, MPFR_RNDA));                                                  \
		mpfr_clear(g_);                                                                        \
		if (!(e_ <= (bnd_)) || !(SFX(mag_up)((got).lo) <= (lobnd_)))                               \
			ck_abort_msg("%s %s: error %a (bound %a), lo %La (bound %a) (AXISROT_SEED=%llu " \
				     "AXISROT_ITERATION=%d; x = %La + %La, y = %La + %La)", TNAME, name, e_, \
				     (double)(bnd_), (long double)(got).lo, (double)(lobnd_),              \
				     (unsigned long long)rng_seed, iter, (long double)x.hi,             \
				     (long double)x.lo, (long double)y.hi, (long double)y.lo);          \
	} while (0)

/* a double-word whose lo part is up to 2^k of half an ulp of its hi: the
   helpers do not renormalize, and their bounds hold for any lo */
static P SFX(rnd_loose)(int e)
{
	T hi = (T)rnd_logu(ldexpl(1, -e), ldexpl(1, e)) * (rnd_unit() < 0.5 ? -1 : 1);
	T lo = hi * (T)((rnd_unit() - 0.5L) * ldexpl(1, -MANT + rnd_int(0, 4)));
	return H(make)(hi, lo);
}

static void SFX(proved_sample)(int iter)
{
	const int p = MANT;
	P x, y, r;
	mpfr_t X, Y, W;
	double bound, lo;
	rng_start_at(iter);
	x = SFX(rnd_loose)(20);
	y = SFX(rnd_loose)(20);
	if (rnd_unit() < 0.25)    /* cancellation: y near -x */
		y = H(make)(-x.hi * (T)(1 + rnd_int(-8, 8) * ldexpl(1, -MANT)), y.lo * (T)ldexpl(1, -rnd_int(0, 30)));
	mpfr_inits2(4 * MANT, X, Y, W, (mpfr_ptr)0);
	SFX(dd_value)(X, x.hi, x.lo);
	SFX(dd_value)(Y, y.hi, y.lo);
	mpfr_add(W, X, Y, MPFR_RNDN);
	r = H(add_qq)(x, y);
	bound = ddb_add(SFX(mag_of)(x), SFX(mag_of)(y), p, &lo);
	CHECK_PROVED("add_qq", r, W, bound, lo);
	mpfr_mul(W, X, Y, MPFR_RNDN);
	r = H(mul_qq)(x, y);
	bound = ddb_mul(SFX(mag_of)(x), SFX(mag_of)(y), p, &lo);
	CHECK_PROVED("mul_qq", r, W, bound, lo);
	mpfr_set_ld(W, x.hi, MPFR_RNDN);
	mpfr_add(W, W, Y, MPFR_RNDN);
	r = H(add_qd)(y, x.hi);
	bound = ddb_add(SFX(mag_of)(y), (ddmag_t){SFX(mag_up)(x.hi), 0}, p, &lo);
	CHECK_PROVED("add_qd", r, W, bound, lo);
	mpfr_set_ld(W, y.hi, MPFR_RNDN);
	mpfr_mul(W, X, W, MPFR_RNDN);
	r = H(mul_qd)(x, y.hi);
	bound = ddb_mul(SFX(mag_of)(x), (ddmag_t){SFX(mag_up)(y.hi), 0}, p, &lo);
	CHECK_PROVED("mul_qd", r, W, bound, lo);
	/* quotients: the divisor's hi and value away from zero (no cancellation) */
	y = SFX(rnd_loose)(20);
	SFX(dd_value)(Y, y.hi, y.lo);
	{
		double ymin = fmin(SFX(mag_down)(y.hi), SFX(mag_down)(y.hi + y.lo)) * (1 - 0x1p-50);
		mpfr_div(W, X, Y, MPFR_RNDN);
		r = H(div_qq)(x, y);
		bound = ddb_div(SFX(mag_of)(x), SFX(mag_of)(y), ymin, p, &lo);
		CHECK_PROVED("div_qq", r, W, bound, lo);
		mpfr_set_ld(W, x.hi, MPFR_RNDN);
		mpfr_div(W, W, Y, MPFR_RNDN);
		r = H(div_dq)(x.hi, y);
		bound = ddb_div((ddmag_t){SFX(mag_up)(x.hi), 0}, SFX(mag_of)(y), ymin, p, &lo);
		CHECK_PROVED("div_dq", r, W, bound, lo);
	}
	{
		P a = x.hi < 0 ? H(neg)(x) : x;
		double amin = fmin(SFX(mag_down)(a.hi), SFX(mag_down)(a.hi + a.lo)) * (1 - 0x1p-50);
		mpfr_abs(W, X, MPFR_RNDN);
		mpfr_sqrt(W, W, MPFR_RNDN);
		r = H(sqrt_q)(a);
		bound = ddb_sqrt(SFX(mag_of)(a), amin, p, &lo);
		CHECK_PROVED("sqrt_q", r, W, bound, lo);
	}
	/* sqrt(a^2 + b^2) of a and b exact (T_z's r), b down to 2^-200 of a
	   or 0 (where the argument's bound above has none): within
	   ddb_sqrt_squares's error relative to the exact value */
	{
		T a = x.hi, b = (T)(a * rnd_logu(ldexpl(1, -200), 2)) * (rnd_unit() < 0.5 ? -1 : 1);
		double rel, lo_rel, top;
		if (rnd_unit() < 0.1)
			b = 0;
		mpfr_set_ld(Y, b, MPFR_RNDN);
		mpfr_set_ld(W, a, MPFR_RNDN);
		mpfr_hypot(W, W, Y, MPFR_RNDN);
		r = H(sqrt_q)(H(add_qq)(H(mul_dd)(a, a), H(mul_dd)(b, b)));
		rel = ddb_sqrt_squares(p, &lo_rel);
		top = mpfr_get_d(W, MPFR_RNDU) * (1 + 0x1p-50);
		y = H(make)(b, 0);    /* x and y: a and b, in a failure's message */
		CHECK_PROVED("sqrt_q(add_qq(mul_dd(a, a), mul_dd(b, b)))", r, W, rel * top, lo_rel * top);
	}
	/* sin and cos within the kernel's proved bound, for every finite
	   argument: small, Cody and Waite's, near multiples of pi/2, Payne
	   and Hanek's, near the table's points n pi/128 and half way between
	   them (where n changes); odd and even bit for bit */
	{
		double kerr, klo;
		const char *why;
		T t;
		int kind = rnd_int(0, 5);
		H(sc) neg;
		mpfr_t S, C, A;
		ck_assert_msg(dd_kernel_bound(p, &kerr, &klo, &why), "%s", why);
		if (kind == 0)
			t = (T)rnd_logu(1e-12L, 1);
		else if (kind == 1)
			t = (T)rnd_logu(1, MANT > 53 ? 1e9L : 1e6L);
		else if (kind == 2)
			t = (T)(rnd_int(1, 1000000) * 1.5707963267948966192313216916397514L
				+ (rnd_unit() - 0.5L) * ldexpl(1, -rnd_int(10, 40)));
		else if (kind == 3)
			t = (T)ldexpl(0.5L + 0.5L * rnd_unit(), rnd_int(20, MANT > 53 ? 16383 : 1023));
		else
			t = (T)((rnd_int(0, 40000) + (kind == 5 ? 0.5L : 0)) * 0.0245436926061702596754894014L
				+ (rnd_unit() - 0.5L) * ldexpl(1, -rnd_int(10, 60)));
		t *= rnd_unit() < 0.5 ? -1 : 1;
		H(sc) sc = H(sincos)(t);
		neg = H(sincos)(-t);
		ck_assert_msg(neg.s.hi == -sc.s.hi && neg.s.lo == -sc.s.lo && neg.c.hi == sc.c.hi && neg.c.lo == sc.c.lo
				      && !signbit(neg.s.hi) == !!signbit(sc.s.hi),
			      "%s sincos(-%La) is not (-s, c) of sincos(%La) (AXISROT_SEED=%llu AXISROT_ITERATION=%d)", TNAME,
			      (long double)t, (long double)t, (unsigned long long)rng_seed, iter);
		mpfr_inits2(4 * MANT, S, C, A, (mpfr_ptr)0);
		mpfr_set_ld(A, t, MPFR_RNDN);
		mpfr_sin_cos(S, C, A, MPFR_RNDN);
		x.hi = t, x.lo = 0, y = x;
		CHECK_PROVED("sincos (sin)", sc.s, S, kerr, klo);
		CHECK_PROVED("sincos (cos)", sc.c, C, kerr, klo);
		mpfr_clears(S, C, A, (mpfr_ptr)0);
	}
	/* in degrees: sin and 1 - cos (sinvers_deg), sin and cos (sincos_deg,
	   before sind's and cosd's rounding) within deg_bound_dd's bounds, for
	   every finite angle: small, up to a million, near quarter turns, huge */
	{
		deg_bound_t db;
		const char *why;
		T t;
		int kind = rnd_int(0, 3);
		mpfr_t S, C, A;
		ck_assert_msg(deg_bound_dd(p, &db, &why), "%s", why);
		if (kind == 0)
			t = (T)rnd_logu(1e-12L, 1);
		else if (kind == 1)
			t = (T)rnd_logu(1, 1e6L);
		else if (kind == 2)
			t = (T)(rnd_int(1, 100000) * 90 + (rnd_unit() - 0.5L) * ldexpl(1, -rnd_int(0, 40)));
		else
			t = (T)ldexpl(0.5L + 0.5L * rnd_unit(), rnd_int(20, MANT > 53 ? 16383 : 1023));
		t *= rnd_unit() < 0.5 ? -1 : 1;
		H(sv) sv = H(sinvers_deg)(t);
		H(sc) sc = H(sincos_deg)(t);
		mpfr_inits2(4 * MANT, S, C, A, (mpfr_ptr)0);
		mpfr_set_ld(A, t, MPFR_RNDN);
		mpfr_sinu(S, A, 360, MPFR_RNDN);
		mpfr_cosu(C, A, 360, MPFR_RNDN);
		x.hi = t, x.lo = 0, y = x;
		CHECK_PROVED("sincos_deg (sin)", sc.s, S, db.sc, db.sc_lo);
		CHECK_PROVED("sincos_deg (cos)", sc.c, C, db.sc, db.sc_lo);
		CHECK_PROVED("sinvers_deg (sin)", sv.s, S, db.s, db.lo);
		mpfr_ui_sub(C, 1, C, MPFR_RNDN);
		CHECK_PROVED("sinvers_deg (1 - cos)", sv.v, C, db.v, db.lo);
		mpfr_clears(S, C, A, (mpfr_ptr)0);
	}
	mpfr_clears(X, Y, W, (mpfr_ptr)0);
}

#undef CHECK_PROVED
#undef PF_
#undef PF
#undef H
#undef CHECK_OP
