/* SPDX-License-Identifier: MIT */
/* degrees-body.h -- the functions that take their angles in degrees, one
   precision: against the MPFR reference in degrees (MPFR's sinu and cosu,
   which reduce any number of degrees exactly), at random angles of every
   magnitude, exactly at quarter turns, correctly rounded at 30, 45 and 60
   degrees, NaN where the angle is NaN or infinite.  Included by
   t-degrees.c with T, SFX, EPS, TINY, BITS and TNAME defined. */

#include "api-table.h"
#include "rotation-common.h"

typedef struct {
	const char *style;
	int (*line_matrix_deg)(T[4][4], T, T, T, T, T, T, T);
	void (*line_matrix_unit_deg)(T[4][4], T, T, T, T, T, T, T);
	int (*line_point_deg)(T[3], T, T, T, T, T, T, T, T, T, T);
	void (*line_point_unit_deg)(T[3], T, T, T, T, T, T, T, T, T, T);
	int (*axis_matrix_deg)(T[3][3], T, T, T, T);
	void (*axis_matrix_unit_deg)(T[3][3], T, T, T, T);
	int (*axis_point_deg)(T[3], T, T, T, T, T, T, T);
	void (*axis_point_unit_deg)(T[3], T, T, T, T, T, T, T);
	void (*rx_deg)(T[4][4], T);
	void (*ry_deg)(T[4][4], T);
	void (*rz_deg)(T[4][4], T);
	void (*xyz_deg)(T[4][4], T, T, T);
	void (*zyx_deg)(T[4][4], T, T, T);
} SFX(deg_api_t);

/* the functions in degrees, from the catalog */
/* derivatives: tests/t-jacobian.c */
#define API_FIELD_J3_XLDA API_SKIP
#define API_FIELD_J3_XDA API_SKIP
#define API_FIELD_D4_LDA API_SKIP
#define API_FIELD_M4_LDG API_TAKE
#define API_FIELD_P3_XLDG API_TAKE
#define API_FIELD_M3_DG API_TAKE
#define API_FIELD_P3_XDG API_TAKE
#define API_FIELD_M4_G API_TAKE
#define API_FIELD_M4_GGG API_TAKE
#define API_FIELD_M4_LDA API_SKIP
#define API_FIELD_P3_XLDA API_SKIP
#define API_FIELD_M4_LQA API_SKIP
#define API_FIELD_AOS_LDA API_SKIP
#define API_FIELD_SOA_LDA API_SKIP
#define API_FIELD_M3_DA API_SKIP
#define API_FIELD_P3_XDA API_SKIP
#define API_FIELD_M4_A API_SKIP
#define API_FIELD_M4_AAA API_SKIP
#define API_FIELD_M4_L API_SKIP
#define API_FIELD_M4_D API_SKIP
static const SFX(deg_api_t) SFX(deg_apis)[API_NSTYLES] = {API_STYLES, AXISROT_CATALOG(API_ENTRY)};

/* An angle in degrees: within a few turns, large, huge (up to the type's
   largest exponent), or a multiple of 90 */
static T SFX(draw_degrees)(void)
{
	int max_exp = BITS == 24 ? 120 : BITS == 53 ? 1015 : 16375;
	switch (rnd_int(0, 3)) {
	case 0:
		return (T)((rnd_unit() * 2 - 1) * 720);
	case 1:
		return (T)rnd_logu(1, 1e7L);
	case 2:
		return (T)ldexpl((rnd_unit() + 1) * (rnd_int(0, 1) ? 1 : -1), rnd_int(BITS, max_exp));
	default:
		return (T)(90 * (long double)rnd_int(-100000, 100000));
	}
}

/* 90 n 2^e exactly: a quarter turn multiple of any magnitude */
static T SFX(draw_quarter_turn)(void)
{
	int max_exp = BITS == 24 ? 100 : BITS == 53 ? 1000 : 16000;
	long double n = rnd_int(-64, 64);
	return (T)ldexpl(90 * n, rnd_int(0, 1) ? 0 : rnd_int(0, max_exp));
}

/* One function against the reference, normwise, in the metric of its name. */
static void SFX(deg_matrix)(const char *style, const char *fn, ldmat_t got, int n, long double p1,
			    ldmat_t re, ldmat_t rt)
{
	measure(metric(TNAME, style, fn, "norm"), SFX(mat_dist_tail)(got, re, rt, n, p1));
}

static void SFX(deg_point)(const char *style, const char *fn, const T p[3], const long double pe[3],
			   const long double pt[3], long double scale)
{
	long double worst = 0;
	for (int i = 0; i < 3; i++) {
		scale = fmaxl(scale, fabsl(pe[i]));
		worst = fmaxl(worst, ulps_of_tail(p[i], pe[i], pt[i], scale, EPS));
	}
	measure(metric(TNAME, style, fn, "norm"), worst);
}

/* Random angles of every magnitude: each function within its bound. */
static void SFX(deg_random)(const SFX(deg_api_t) *api, int iter)
{
	const char *st = api->style;
	long double d[3];
	T g[3], n[3], P[3], X[3], th = SFX(draw_degrees)(), al = SFX(draw_degrees)(), be = SFX(draw_degrees)();
	T m4[4][4], m3[3][3], p[3];
	ldmat_t got, re, rt, rr;
	long double pe[3], pt[3], pr[3], p1, sc;
	int k = rnd_int(-20, 20);
	rnd_direction(d);
	for (int i = 0; i < 3; i++) {
		g[i] = (T)ldexpl(d[i], k);
		P[i] = (T)(rnd_gauss() * 10);
		X[i] = (T)(P[i] + rnd_gauss() * 10);
	}
	{
		long double l = sqrtl((long double)g[0] * g[0] + (long double)g[1] * g[1] + (long double)g[2] * g[2]);
		for (int i = 0; i < 3; i++)
			n[i] = (T)(g[i] / l);
	}
	measure_context(iter, "%s: P1 = %La %La %La; u,v,w = %La %La %La; unit %La %La %La; x,y,z = %La %La %La; "
			"theta = %La; alpha, beta = %La %La", st, (long double)P[0], (long double)P[1],
			(long double)P[2], (long double)g[0], (long double)g[1], (long double)g[2], (long double)n[0],
			(long double)n[1], (long double)n[2], (long double)X[0], (long double)X[1], (long double)X[2],
			(long double)th, (long double)al, (long double)be);
	p1 = fmaxl(fmaxl(fabsl(P[0]), fabsl(P[1])), fabsl(P[2]));
	sc = fmaxl(p1, fmaxl(fmaxl(fabsl(X[0]), fabsl(X[1])), fabsl(X[2])));
	ck_assert_int_eq(api->line_matrix_deg(m4, P[0], P[1], P[2], g[0], g[1], g[2], th), AXISROT_OK);
	ref_line_tail(re, rt, rr, BITS, P[0], P[1], P[2], g[0], g[1], g[2], th);
	SFX(from4)(got, m4);
	SFX(deg_matrix)(st, "line_matrix_deg", got, 4, p1, re, rt);
	api->line_matrix_unit_deg(m4, P[0], P[1], P[2], n[0], n[1], n[2], th);
	ref_line_tail(re, rt, rr, BITS, P[0], P[1], P[2], n[0], n[1], n[2], th);
	SFX(from4)(got, m4);
	SFX(deg_matrix)(st, "line_matrix_unit_deg", got, 4, p1, re, rt);
	ck_assert_int_eq(api->line_point_deg(p, X[0], X[1], X[2], P[0], P[1], P[2], g[0], g[1], g[2], th),
			 AXISROT_OK);
	ref_point_tail(pe, pt, pr, BITS, X[0], X[1], X[2], P[0], P[1], P[2], g[0], g[1], g[2], th);
	SFX(deg_point)(st, "line_point_deg", p, pe, pt, sc);
	api->line_point_unit_deg(p, X[0], X[1], X[2], P[0], P[1], P[2], n[0], n[1], n[2], th);
	ref_point_tail(pe, pt, pr, BITS, X[0], X[1], X[2], P[0], P[1], P[2], n[0], n[1], n[2], th);
	SFX(deg_point)(st, "line_point_unit_deg", p, pe, pt, sc);
	ck_assert_int_eq(api->axis_matrix_deg(m3, g[0], g[1], g[2], th), AXISROT_OK);
	ref_line_tail(re, rt, rr, BITS, 0, 0, 0, g[0], g[1], g[2], th);
	SFX(from3)(got, m3);
	SFX(deg_matrix)(st, "axis_matrix_deg", got, 3, 0, re, rt);
	api->axis_matrix_unit_deg(m3, n[0], n[1], n[2], th);
	ref_line_tail(re, rt, rr, BITS, 0, 0, 0, n[0], n[1], n[2], th);
	SFX(from3)(got, m3);
	SFX(deg_matrix)(st, "axis_matrix_unit_deg", got, 3, 0, re, rt);
	sc = fmaxl(fmaxl(fabsl(X[0]), fabsl(X[1])), fabsl(X[2]));
	ck_assert_int_eq(api->axis_point_deg(p, X[0], X[1], X[2], g[0], g[1], g[2], th), AXISROT_OK);
	ref_point_tail(pe, pt, pr, BITS, X[0], X[1], X[2], 0, 0, 0, g[0], g[1], g[2], th);
	SFX(deg_point)(st, "axis_point_deg", p, pe, pt, sc);
	api->axis_point_unit_deg(p, X[0], X[1], X[2], n[0], n[1], n[2], th);
	ref_point_tail(pe, pt, pr, BITS, X[0], X[1], X[2], 0, 0, 0, n[0], n[1], n[2], th);
	SFX(deg_point)(st, "axis_point_unit_deg", p, pe, pt, sc);
	/* the elementary rotations and their products */
	{
		void (*const r[3])(T[4][4], T) = {api->rx_deg, api->ry_deg, api->rz_deg};
		static const char *const names[3] = {"rx_deg", "ry_deg", "rz_deg"};
		for (int axis = 0; axis < 3; axis++) {
			r[axis](m4, th);
			ref_elementary(re, rr, BITS, axis, th);
			SFX(from4)(got, m4);
			SFX(deg_matrix)(st, names[axis], got, 4, 0, re, NULL);
		}
		api->xyz_deg(m4, al, be, th);
		ref_composed(re, rr, BITS, 1, al, be, th);
		SFX(from4)(got, m4);
		SFX(deg_matrix)(st, "xyz_deg", got, 4, 0, re, NULL);
		api->zyx_deg(m4, al, be, th);
		ref_composed(re, rr, BITS, 0, al, be, th);
		SFX(from4)(got, m4);
		SFX(deg_matrix)(st, "zyx_deg", got, 4, 0, re, NULL);
	}
}

/* Entries the reference rounds to the value it has exactly (re + rt
   representable in T) must be that value; the others within half an ulp
   of the scale, or for a point (n = 1) of the value itself (a quarter
   turn about a coordinate axis leaves no rounding but that of the sums of
   coordinates). */
static void SFX(exact_where_representable)(const char *st, const char *fn, ldmat_t got, ldmat_t re,
					   ldmat_t rt, ldmat_t rr, int n, long double p1, T theta)
{
	for (int i = 0; i < n; i++)
		for (int j = 0; j < n; j++) {
			int representable = rt[i][j] == 0 && (long double)(T)re[i][j] == re[i][j];
			if (representable)
				ck_assert_msg(got[i][j] == rr[i][j], "%s %s %s(%La degrees): m[%d][%d] = %La, exactly %La",
					      TNAME, st, fn, (long double)theta, i, j, got[i][j], rr[i][j]);
			else
				ck_assert_msg(ulps_of_tail(got[i][j], re[i][j], rt[i][j],
							   n == 1 ? fabsl(re[i][j]) : SFX(entry_scale)(re, i, j, p1), EPS) <= 0.5,
					      "%s %s %s(%La degrees): m[%d][%d] = %La, not rounded once", TNAME, st, fn,
					      (long double)theta, i, j, got[i][j]);
		}
}

/* At a multiple of 90 degrees, of any magnitude: the elementary rotations
   are exactly 0 and +-1, and so is the 3x3 block about a coordinate axis
   (any length, either sense); the translation and the points are exact
   wherever the exact value is representable. */
static void SFX(deg_quarter_turns)(const SFX(deg_api_t) *api)
{
	const char *st = api->style;
	T th = SFX(draw_quarter_turn)(), al = SFX(draw_quarter_turn)(), be = SFX(draw_quarter_turn)();
	T m4[4][4], m3[3][3], p[3], P[3], X[3], g[3] = {0, 0, 0}, n[3] = {0, 0, 0};
	ldmat_t got, re, rt, rr;
	int axis = rnd_int(0, 2), sign = rnd_int(0, 1) ? 1 : -1;
	long double p1, pe[3], pt[3], pr[3];
	g[axis] = (T)ldexpl(sign, rnd_int(-30, 30));
	n[axis] = (T)sign;
	for (int i = 0; i < 3; i++) {
		P[i] = (T)ldexpl(rnd_int(-1000, 1000), rnd_int(-8, 8));
		X[i] = (T)(P[i] + ldexpl(rnd_int(-1000, 1000), rnd_int(-8, 8)));
	}
	p1 = fmaxl(fmaxl(fabsl(P[0]), fabsl(P[1])), fabsl(P[2]));
	{
		void (*const r[3])(T[4][4], T) = {api->rx_deg, api->ry_deg, api->rz_deg};
		static const char *const names[3] = {"rx_deg", "ry_deg", "rz_deg"};
		for (int a = 0; a < 3; a++) {
			r[a](m4, th);
			ref_elementary(re, rr, BITS, a, th);
			for (int i = 0; i < 4; i++)
				for (int j = 0; j < 4; j++)
					ck_assert_msg(m4[i][j] == rr[i][j] && fabsl(rr[i][j]) == (rr[i][j] != 0),
						      "%s %s %s(%La): m[%d][%d] = %La, exactly %La", TNAME, st, names[a],
						      (long double)th, i, j, (long double)m4[i][j], rr[i][j]);
		}
		api->xyz_deg(m4, al, be, th);
		ref_composed(re, rr, BITS, 1, al, be, th);
		SFX(from4)(got, m4);
		memset(rt, 0, sizeof rt);
		SFX(exact_where_representable)(st, "xyz_deg", got, re, rt, rr, 4, 0, th);
		api->zyx_deg(m4, al, be, th);
		ref_composed(re, rr, BITS, 0, al, be, th);
		SFX(from4)(got, m4);
		SFX(exact_where_representable)(st, "zyx_deg", got, re, rt, rr, 4, 0, th);
	}
	ck_assert_int_eq(api->line_matrix_deg(m4, P[0], P[1], P[2], g[0], g[1], g[2], th), AXISROT_OK);
	ref_line_tail(re, rt, rr, BITS, P[0], P[1], P[2], g[0], g[1], g[2], th);
	SFX(from4)(got, m4);
	SFX(exact_where_representable)(st, "line_matrix_deg", got, re, rt, rr, 4, p1, th);
	api->line_matrix_unit_deg(m4, P[0], P[1], P[2], n[0], n[1], n[2], th);
	SFX(from4)(got, m4);
	SFX(exact_where_representable)(st, "line_matrix_unit_deg", got, re, rt, rr, 4, p1, th);
	ck_assert_int_eq(api->axis_matrix_deg(m3, g[0], g[1], g[2], th), AXISROT_OK);
	ref_line_tail(re, rt, rr, BITS, 0, 0, 0, g[0], g[1], g[2], th);
	SFX(from3)(got, m3);
	SFX(exact_where_representable)(st, "axis_matrix_deg", got, re, rt, rr, 3, 0, th);
	api->axis_matrix_unit_deg(m3, n[0], n[1], n[2], th);
	SFX(from3)(got, m3);
	SFX(exact_where_representable)(st, "axis_matrix_unit_deg", got, re, rt, rr, 3, 0, th);
	/* the points: each an exact sum of coordinates, rounded once */
	{
		ldmat_t pm, tm, rm;
		memset(pm, 0, sizeof pm), memset(tm, 0, sizeof tm), memset(rm, 0, sizeof rm);
		ck_assert_int_eq(api->line_point_deg(p, X[0], X[1], X[2], P[0], P[1], P[2], g[0], g[1], g[2], th),
				 AXISROT_OK);
		ref_point_tail(pe, pt, pr, BITS, X[0], X[1], X[2], P[0], P[1], P[2], g[0], g[1], g[2], th);
		for (int i = 0; i < 3; i++)
			pm[i][0] = pe[i], tm[i][0] = pt[i], rm[i][0] = pr[i], got[i][0] = p[i];
		SFX(exact_where_representable)(st, "line_point_deg", got, pm, tm, rm, 1, 0, th);
		api->line_point_unit_deg(p, X[0], X[1], X[2], P[0], P[1], P[2], n[0], n[1], n[2], th);
		for (int i = 0; i < 3; i++)
			got[i][0] = p[i];
		SFX(exact_where_representable)(st, "line_point_unit_deg", got, pm, tm, rm, 1, 0, th);
		ck_assert_int_eq(api->axis_point_deg(p, X[0], X[1], X[2], g[0], g[1], g[2], th), AXISROT_OK);
		ref_point_tail(pe, pt, pr, BITS, X[0], X[1], X[2], 0, 0, 0, g[0], g[1], g[2], th);
		for (int i = 0; i < 3; i++)
			pm[i][0] = pe[i], tm[i][0] = pt[i], rm[i][0] = pr[i], got[i][0] = p[i];
		SFX(exact_where_representable)(st, "axis_point_deg", got, pm, tm, rm, 1, 0, th);
		api->axis_point_unit_deg(p, X[0], X[1], X[2], n[0], n[1], n[2], th);
		for (int i = 0; i < 3; i++)
			got[i][0] = p[i];
		SFX(exact_where_representable)(st, "axis_point_unit_deg", got, pm, tm, rm, 1, 0, th);
	}
}

/* At 30, 45 and 60 degrees (either sign, plus whole turns): the sines and
   cosines of the elementary rotations correctly rounded, in both styles
   (the accurate style's double-word ones rounded, the fast style's from
   its own helper of degrees, which is correctly rounded there by fma). */
static void SFX(deg_special)(const SFX(deg_api_t) *api)
{
	static const int special[3] = {30, 45, 60};
	void (*const r[3])(T[4][4], T) = {api->rx_deg, api->ry_deg, api->rz_deg};
	T th = (T)((special[rnd_int(0, 2)] + 360 * (long double)rnd_int(-1000, 1000)) * (rnd_int(0, 1) ? 1 : -1));
	T m4[4][4];
	ldmat_t re, rr;
	for (int a = 0; a < 3; a++) {
		r[a](m4, th);
		ref_elementary(re, rr, BITS, a, th);
		for (int i = 0; i < 4; i++)
			for (int j = 0; j < 4; j++)
				ck_assert_msg(m4[i][j] == rr[i][j], "%s %s axis %d at %La degrees: m[%d][%d] = %La, "
					      "correctly rounded %La", TNAME, api->style, a, (long double)th, i, j,
					      (long double)m4[i][j], rr[i][j]);
	}
}

/* The same angles about a coordinate axis (either sense, unit or of any
   length) in the accurate style: every entry of the 3x3 block is a sine,
   a cosine, 0 or 1, correctly rounded. */
static void SFX(deg_special_axes)(const SFX(deg_api_t) *api)
{
	static const int special[3] = {30, 45, 60};
	T th = (T)((special[rnd_int(0, 2)] + 360 * (long double)rnd_int(-1000, 1000)) * (rnd_int(0, 1) ? 1 : -1));
	T g[3] = {0, 0, 0}, n[3] = {0, 0, 0}, m4[4][4], m3[3][3];
	int axis = rnd_int(0, 2), sign = rnd_int(0, 1) ? 1 : -1;
	ldmat_t re, rt, rr;
	g[axis] = (T)ldexpl(sign, rnd_int(-30, 30));
	n[axis] = (T)sign;
	ref_line_tail(re, rt, rr, BITS, 0, 0, 0, g[0], g[1], g[2], th);
	ck_assert_int_eq(api->axis_matrix_deg(m3, g[0], g[1], g[2], th), AXISROT_OK);
	api->line_matrix_unit_deg(m4, 0, 0, 0, n[0], n[1], n[2], th);
	for (int i = 0; i < 3; i++)
		for (int j = 0; j < 3; j++) {
			ck_assert_msg(m3[i][j] == rr[i][j], "%s %s axis_matrix_deg about axis %d at %La degrees: m[%d][%d] = %La, "
				      "correctly rounded %La", TNAME, api->style, axis, (long double)th, i, j,
				      (long double)m3[i][j], rr[i][j]);
			ck_assert_msg(m4[i][j] == rr[i][j], "%s %s line_matrix_unit_deg about axis %d at %La degrees: m[%d][%d] = "
				      "%La, correctly rounded %La", TNAME, api->style, axis, (long double)th, i, j,
				      (long double)m4[i][j], rr[i][j]);
		}
}

/* A NaN or infinite angle, as libm's sin and cos of one: the rotation's
   2x2 block is NaN, the rest of the matrix the identity's, exactly. */
static void SFX(deg_not_finite)(const SFX(deg_api_t) *api)
{
	void (*const r[3])(T[4][4], T) = {api->rx_deg, api->ry_deg, api->rz_deg};
	const T bad[3] = {(T)INFINITY, -(T)INFINITY, (T)NAN};
	T m4[4][4];
	for (int a = 0; a < 3; a++)
		for (int k = 0; k < 3; k++) {
			r[a](m4, bad[k]);
			for (int i = 0; i < 4; i++)
				for (int j = 0; j < 4; j++) {
					int in_block = i != a && j != a && i < 3 && j < 3;
					ck_assert_msg(in_block ? isnan(m4[i][j]) : m4[i][j] == (i == j),
						      "%s %s axis %d at %La degrees: m[%d][%d] = %La, want %s", TNAME,
						      api->style, a, (long double)bad[k], i, j, (long double)m4[i][j],
						      in_block ? "NaN" : i == j ? "1" : "0");
				}
		}
}

static void SFX(degrees_sample)(int iter)
{
	ref_angles_in_degrees(1);
	for (int s = 0; s < API_NSTYLES; s++) {
		const SFX(deg_api_t) *api = &SFX(deg_apis)[s];
		if (!api->rx_deg)
			continue;    /* the paper style has no degrees */
		SFX(deg_random)(api, iter);
		SFX(deg_quarter_turns)(api);
		SFX(deg_special)(api);
		if (iter == 0)
			SFX(deg_not_finite)(api);
		if (!strcmp(api->style, "accurate"))
			SFX(deg_special_axes)(api);
	}
	ref_angles_in_degrees(0);
}
