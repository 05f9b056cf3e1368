/* SPDX-License-Identifier: MIT */
/* extremes-body.h -- the accurate style at the ends of the exponent range,
   one precision: directions of every binary exponent, subnormal ones
   included, against the MPFR reference; the step matrices T_xz and T_z at
   the extremes.  Included by t-extremes.c with T, SFX, EPS, TINY, EMIN
   (the least exponent of a subnormal), EMAX, TNAME, T_XZ_BOUND and
   T_Z_BOUND defined. */

/* err <= 0.51 ulp of the problem's scale, in the subnormal range too: a
   result below the least normal is rounded once, to its grid (the ulp of
   the smallest subnormal), not twice */
static void SFX(check_near)(const char *fn, int entry, long double got, long double want,
			    long double tail, long double scale, long double k, const long double *in, int nin)
{
	long double bound = 0.51L, err, ulp;
	int e;
	scale = fabsl(want) > scale ? fabsl(want) : scale;    /* the result is part of the scale */
	(void)frexpl(scale > 0 ? scale : TINY, &e);
	ulp = ldexpl(EPS, e - 1);
	if (ulp < TINY)
		ulp = TINY;
	err = fabsl((got - want) - tail) / ulp;    /* want + tail: the reference to 128 bits */
	if (!(err <= bound)) {
		char buf[512];
		int n = snprintf(buf, sizeof buf, "%s %s (2^%Lg): entry %d is %La, MPFR %La (%.3Lg ulps); inputs",
				 TNAME, fn, k, entry, got, want, err);
		for (int i = 0; i < nin && n < (int)sizeof buf - 32; i++)
			n += snprintf(buf + n, sizeof buf - (size_t)n, " %La", in[i]);
		ck_abort_msg("%s", buf);
	}
}

static long double SFX(max_abs)(const long double *x, int n)
{
	long double m = 0;
	for (int i = 0; i < n; i++)
		m = fabsl(x[i]) > m ? fabsl(x[i]) : m;
	return m;
}

/* The direction d * 2^k, P1 and the point near 2^j: line_matrix,
   line_point, axis_point and two_point_matrix, within their bounds. */
static void SFX(check_scaled)(const T d[3], int k, int j, T theta)
{
	T u = (T)ldexpl(d[0], k), v = (T)ldexpl(d[1], k), w = (T)ldexpl(d[2], k);
	T a = (T)ldexpl(0.75L, j), b = (T)ldexpl(-0.625L, j), c = (T)ldexpl(0.5L, j);
	T x = (T)ldexpl(0.875L, j), y = (T)ldexpl(0.25L, j), z = (T)ldexpl(-0.375L, j);
	T m[4][4], p[3];
	ldmat_t re, rt, rr;
	long double pe[3], pt[3], pr[3], in[10] = {x, y, z, a, b, c, u, v, w, theta}, scale;
	if (u == 0 && v == 0 && w == 0)
		return;
	ck_assert_int_eq(SFX(axisrot_line_matrix)(m, a, b, c, u, v, w, theta), AXISROT_OK);
	ref_line_tail(re, rt, rr, BITS, a, b, c, u, v, w, theta);
	scale = SFX(max_abs)(in + 3, 3);
	for (int r = 0; r < 3; r++)
		for (int q = 0; q < 4; q++)
			SFX(check_near)("line_matrix", 4 * r + q, m[r][q], re[r][q], rt[r][q],
					q == 3 ? scale : 1, k, in + 3, 7);
	ck_assert_int_eq(SFX(axisrot_line_point)(p, x, y, z, a, b, c, u, v, w, theta), AXISROT_OK);
	ref_point_tail(pe, pt, pr, BITS, x, y, z, a, b, c, u, v, w, theta);
	scale = SFX(max_abs)(in, 6);
	for (int r = 0; r < 3; r++)
		SFX(check_near)("line_point", r, p[r], pe[r], pt[r], scale > fabsl(pe[r]) ? scale : fabsl(pe[r]),
				k, in, 10);
	ck_assert_int_eq(SFX(axisrot_axis_point)(p, x, y, z, u, v, w, theta), AXISROT_OK);
	ref_point_tail(pe, pt, pr, BITS, x, y, z, 0, 0, 0, u, v, w, theta);
	scale = SFX(max_abs)(in, 3);
	for (int r = 0; r < 3; r++)
		SFX(check_near)("axis_point", r, p[r], pe[r], pt[r], scale, k, in, 10);
}

/* P2 one ulp (or a few) from P1: the direction is their exact difference,
   subnormal near the bottom of the range. */
static void SFX(check_two_point)(int j, int ulps, T theta)
{
	T a = (T)ldexpl(0.75L, j), b = (T)ldexpl(-0.625L, j), c = (T)ldexpl(0.5L, j);
	T d = a, e = b, f = c, m[4][4];
	ldmat_t re, rt, rr;
	long double in[7], scale;
	for (int i = 0; i < ulps; i++)
		d = SFX(nextafter)(d, 1), f = SFX(nextafter)(f, -1);
	in[0] = a, in[1] = b, in[2] = c, in[3] = d, in[4] = e, in[5] = f, in[6] = theta;
	ck_assert_int_eq(SFX(axisrot_two_point_matrix)(m, a, b, c, d, e, f, theta), AXISROT_OK);
	ref_line_tail(re, rt, rr, BITS, a, b, c, (long double)d - a, (long double)e - b, (long double)f - c, theta);
	scale = SFX(max_abs)(in, 6);
	for (int r = 0; r < 3; r++)
		for (int q = 0; q < 4; q++)
			SFX(check_near)("two_point_matrix", 4 * r + q, m[r][q], re[r][q], rt[r][q],
					q == 3 ? scale : 1, j, in, 7);
}

/* T_xz and T_z of <u,v,w>: within their proved bounds, T_XZ_BOUND and
   T_Z_BOUND ulps of 1 (docs/bounds.md: in double-word, rounded once;
   float's in double, T_z's with libm's hypot) */
static void SFX(check_steps_at)(T u, T v, T w, int k)
{
	T m[4][4];
	ldmat_t re, rr;
	long double in[3] = {u, v, w};
	if (u == 0 && v == 0)
		return;
	ck_assert_int_eq(SFX(axisrot_t_xz)(m, u, v, w), AXISROT_OK);
	ref_t_xz(re, rr, BITS, u, v, w);
	for (int r = 0; r < 4; r++)
		for (int q = 0; q < 4; q++)
			if (!(fabsl(m[r][q] - re[r][q]) <= T_XZ_BOUND * EPS))
				ck_abort_msg("%s t_xz(%La, %La, %La) (2^%d): m[%d][%d] = %La, MPFR %La", TNAME, in[0],
					     in[1], in[2], k, r, q, (long double)m[r][q], re[r][q]);
	ck_assert_int_eq(SFX(axisrot_t_z)(m, u, v, w), AXISROT_OK);
	ref_t_z(re, rr, BITS, u, v, w);
	for (int r = 0; r < 4; r++)
		for (int q = 0; q < 4; q++)
			if (!(fabsl(m[r][q] - re[r][q]) <= T_Z_BOUND * EPS))
				ck_abort_msg("%s t_z(%La, %La, %La) (2^%d): m[%d][%d] = %La, MPFR %La", TNAME, in[0],
					     in[1], in[2], k, r, q, (long double)m[r][q], re[r][q]);
}

/* directions of every exponent */
static void SFX(check_steps)(const T d[3], int k)
{
	SFX(check_steps_at)((T)ldexpl(d[0], k), (T)ldexpl(d[1], k), (T)ldexpl(d[2], k), k);
}

/* u and v of one exponent, w of another, and u and v of two: T_xz reads
   <u,v> alone, whatever w's magnitude (u = v = 2^-1000 beside w = 2^1000
   once made it 0/0) */
static void SFX(steps_mixed)(int which)
{
	const int step = (EMAX - EMIN) / 23 + 1;
	for (int i = EMIN + which; i <= EMAX; i += step)
		for (int j = EMIN; j <= EMAX; j += step) {
			SFX(check_steps_at)((T)ldexpl(0.6L, i), (T)ldexpl(-0.8L, i), (T)ldexpl(0.75L, j), i - j);
			SFX(check_steps_at)((T)ldexpl(-0.75L, i), (T)ldexpl(0.625L, j), (T)ldexpl(0.5L, i), i - j);
		}
}

/* every exponent of the direction, from the subnormals to the largest
   finite, for a few directions and line positions */
static void SFX(extremes)(int which)
{
	static const long double dirs[4][3] = {
		{1, 0, 0}, {0.6L, -0.8L, 0}, {0.48L, 0.6L, -0.64L}, {0x1p-30L, 1, 0x1p-20L},
	};
	const long double *d0 = dirs[which % 4];
	T d[3] = {(T)d0[0], (T)d0[1], (T)d0[2]};
	T theta = (T)(0.3L + which);
	for (int k = EMIN; k <= EMAX; k += (EMAX - EMIN) / 97 + 1) {
		int j = which < 4 ? k : -40 + which;   /* positions near the direction, or near 1 */
		if (j > EMAX - 8)
			j = EMAX - 8;
		SFX(check_scaled)(d, k, j < EMIN + 60 ? EMIN + 60 : j, theta);
		SFX(check_steps)(d, k);
	}
	SFX(check_scaled)(d, EMIN, EMIN + 77, theta);
	/* positions in the subnormal range: scaled up, computed, scaled back */
	for (int j = EMIN + 3; j < EMIN + 80; j += 7) {
		SFX(check_scaled)(d, 0, j, theta);
		SFX(check_scaled)(d, j + 20, j, theta);
	}
	/* theta of every exponent, to the largest finite: Payne and Hanek's
	   reduction beyond Cody and Waite's range */
	for (int k = 0; k <= EMAX + 7; k += (EMAX + 7) / 61 + 1)
		SFX(check_scaled)(d, 0, 0, (T)ldexpl(0.5L + 0.0625L * which, k));
	SFX(check_scaled)(d, 0, 0, (T)(which & 1 ? -1 : 1) * SFX(nextafter)((T)INFINITY, 0));
	SFX(check_two_point)(EMIN + 78, 1 + which, theta);
	SFX(check_two_point)(EMIN + 60, 1 + which, theta);
	SFX(steps_mixed)(which);
}
