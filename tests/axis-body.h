/* SPDX-License-Identifier: MIT */
/* axis-body.h -- rotation about an axis through the origin: axis_matrix,
   axis_point and their unit forms, both styles, one precision.  Included by
   t-axis.c with T, SFX, EPS, TINY, BITS, TNAME and K2 defined. */

#include "api-table.h"
#include "rotation-common.h"

typedef struct {
	const char *style;
	int (*axis_matrix)(T[3][3], T, T, T, T);
	void (*axis_matrix_unit)(T[3][3], T, T, T, T);
	int (*axis_point)(T[3], T, T, T, T, T, T, T);
	void (*axis_point_unit)(T[3], T, T, T, T, T, T, T);
} SFX(axis_api_t);

/* the functions about an axis, from the catalog */
/* angles in degrees: tests/t-degrees.c */
/* derivatives: tests/t-jacobian.c */
#define API_FIELD_J3_XLDA API_SKIP
#define API_FIELD_J3_XDA API_SKIP
#define API_FIELD_D4_LDA API_SKIP
#define API_FIELD_M4_LDG API_SKIP
#define API_FIELD_P3_XLDG API_SKIP
#define API_FIELD_M3_DG API_SKIP
#define API_FIELD_P3_XDG API_SKIP
#define API_FIELD_M4_G API_SKIP
#define API_FIELD_M4_GGG API_SKIP
#define API_FIELD_M3_DA API_TAKE
#define API_FIELD_P3_XDA API_TAKE
#define API_FIELD_M4_LDA API_SKIP
#define API_FIELD_P3_XLDA API_SKIP
#define API_FIELD_M4_LQA API_SKIP
#define API_FIELD_AOS_LDA API_SKIP
#define API_FIELD_SOA_LDA API_SKIP
#define API_FIELD_M4_A API_SKIP
#define API_FIELD_M4_AAA API_SKIP
#define API_FIELD_M4_L API_SKIP
#define API_FIELD_M4_D API_SKIP
static const SFX(axis_api_t) SFX(axis_apis)[API_NSTYLES] = {API_STYLES, AXISROT_CATALOG(API_ENTRY)};
#undef API_FIELD_M3_DA
#undef API_FIELD_P3_XDA
#undef API_FIELD_M4_LDA
#undef API_FIELD_P3_XLDA
#undef API_FIELD_M4_LQA
#undef API_FIELD_AOS_LDA
#undef API_FIELD_SOA_LDA
#undef API_FIELD_M4_A
#undef API_FIELD_M4_AAA
#undef API_FIELD_M4_L
#undef API_FIELD_M4_D

typedef struct {
	T u, v, w, x, y, z, theta;
} SFX(axis_in_t);

static void SFX(draw_axis)(SFX(axis_in_t) *in, int unit)
{
	if (unit) {
		T d[3];
		SFX(unit_direction)(d);
		in->u = d[0], in->v = d[1], in->w = d[2];
	} else {
		long double d[3];
		int k = rnd_int(-40, 40);
		rnd_direction(d);
		in->u = (T)ldexpl(d[0], k);
		in->v = (T)ldexpl(d[1], k);
		in->w = (T)ldexpl(d[2], k);
	}
	in->x = (T)(rnd_gauss() * powl(10, -3 + 7 * rnd_unit()));
	in->y = (T)(rnd_gauss() * powl(10, -3 + 7 * rnd_unit()));
	in->z = (T)(rnd_gauss() * powl(10, -3 + 7 * rnd_unit()));
	in->theta = (T)rnd_logu(1e-12L, 1e6L);
}

static int SFX(axis_matrix_of)(const SFX(axis_api_t) *api, int unit, ldmat_t out,
			       const SFX(axis_in_t) *in, T u, T v, T w, T theta)
{
	T m[3][3];
	int s = AXISROT_OK;
	(void)in;
	if (unit)
		api->axis_matrix_unit(m, u, v, w, theta);
	else
		s = api->axis_matrix(m, u, v, w, theta);
	if (s == AXISROT_OK)
		SFX(from3)(out, m);
	return s;
}

static void SFX(axis_matrix_checks)(const SFX(axis_api_t) *api, const SFX(axis_in_t) *in, int unit,
				    ldmat_t re, ldmat_t rt, ldmat_t rr)
{
	const char *st = api->style, *fn = unit ? "axis_matrix_unit" : "axis_matrix";
	ldmat_t M, X;
	ck_assert_int_eq(SFX(axis_matrix_of)(api, unit, M, in, in->u, in->v, in->w, in->theta), AXISROT_OK);
	SFX(matrix_agreement)(st, fn, M, re, rt, rr, 3, 0);
	SFX(rotation_defects)(st, fn, M);
	ck_assert_int_eq(SFX(axis_matrix_of)(api, unit, X, in, in->u, in->v, in->w, -in->theta), AXISROT_OK);
	SFX(inverse_defect)(st, fn, M, X, 3, 0);
	/* the axis itself does not move: t <u,v,w> */
	{
		T t = (T)(2000 * rnd_unit() - 1000);
		long double q[3] = {t * in->u, t * in->v, t * in->w}, got[3];
		mp_apply(got, M, 3, q[0], q[1], q[2]);
		measure(metric(TNAME, st, fn, "fixed"), SFX(point_dist)(got, q, SFX(max3)(q)));
	}
	/* matrix and point function agree */
	{
		T p[3];
		long double got[3], want[3];
		if (unit)
			api->axis_point_unit(p, in->x, in->y, in->z, in->u, in->v, in->w, in->theta);
		else
			ck_assert_int_eq(api->axis_point(p, in->x, in->y, in->z, in->u, in->v, in->w, in->theta),
					 AXISROT_OK);
		got[0] = p[0], got[1] = p[1], got[2] = p[2];
		mp_apply(want, M, 3, in->x, in->y, in->z);
		measure(metric(TNAME, st, fn, "vs-point"),
			SFX(point_dist)(got, want, fmaxl(SFX(max3)(want),
							fmaxl(fmaxl(fabsl(in->x), fabsl(in->y)), fabsl(in->z)))));
	}
	/* reversing the direction negates theta */
	ck_assert_int_eq(SFX(axis_matrix_of)(api, unit, X, in, -in->u, -in->v, -in->w, -in->theta),
			 AXISROT_OK);
	measure(metric(TNAME, st, fn, "reverse"), SFX(mat_dist)(X, M, 3, 0));
	/* theta1 then theta2 */
	{
		T t1 = (T)ldexpl(rnd_int(-(1 << 20), 1 << 20), -18);
		T t2 = (T)ldexpl(rnd_int(-(1 << 20), 1 << 20), -18);
		ldmat_t A, B, P;
		ck_assert_int_eq(SFX(axis_matrix_of)(api, unit, A, in, in->u, in->v, in->w, t1), AXISROT_OK);
		ck_assert_int_eq(SFX(axis_matrix_of)(api, unit, B, in, in->u, in->v, in->w, t2), AXISROT_OK);
		ck_assert_int_eq(SFX(axis_matrix_of)(api, unit, X, in, in->u, in->v, in->w, t1 + t2), AXISROT_OK);
		mp_matmul(P, A, B, 3);
		measure(metric(TNAME, st, fn, "compose"), SFX(mat_dist)(P, X, 3, 0));
	}
	/* theta + 2 pi */
	{
		T th = (T)rnd_logu(1e-3L, 4);
		ldmat_t A;
		ck_assert_int_eq(SFX(axis_matrix_of)(api, unit, A, in, in->u, in->v, in->w, th), AXISROT_OK);
		ck_assert_int_eq(SFX(axis_matrix_of)(api, unit, X, in, in->u, in->v, in->w, th + (T)TWO_PI_L),
				 AXISROT_OK);
		measure(metric(TNAME, st, fn, "period"), SFX(mat_dist)(X, A, 3, 0));
	}
	if (unit) {
		/* the general form at a unit direction is the unit form */
		ck_assert_int_eq(SFX(axis_matrix_of)(api, 0, X, in, in->u, in->v, in->w, in->theta), AXISROT_OK);
		measure(metric(TNAME, st, "axis_matrix", "vs-unit"), SFX(mat_dist)(X, M, 3, 0));
		return;
	}
	/* 2^k and any positive factor */
	{
		int k = rnd_int(-K2, K2);
		int s = SFX(axis_matrix_of)(api, 0, X, in, (T)ldexpl(in->u, k), (T)ldexpl(in->v, k),
					    (T)ldexpl(in->w, k), in->theta);
		if (!API_HAS_RANGE(api))
			ck_assert_int_eq(s, AXISROT_OK);
		else
			ck_assert(s == AXISROT_OK || s == AXISROT_ERANGE);
		if (s == AXISROT_OK)
			measure(metric(TNAME, st, fn, "scale2k"), SFX(mat_dist)(X, M, 3, 0));
	}
	{
		T f = (T)fabsl(rnd_logu(1e-3L, 1e3L));
		ck_assert_int_eq(SFX(axis_matrix_of)(api, 0, X, in, f * in->u, f * in->v, f * in->w, in->theta),
				 AXISROT_OK);
		measure(metric(TNAME, st, fn, "scale"), SFX(mat_dist)(X, M, 3, 0));
	}
}

static void SFX(axis_point_checks)(const SFX(axis_api_t) *api, const SFX(axis_in_t) *in, int unit)
{
	const char *st = api->style, *fn = unit ? "axis_point_unit" : "axis_point";
	T p[3], back[3];
	long double pe[3], pt[3], pr[3], g[3], want[3] = {in->x, in->y, in->z}, scale;
	ref_point_tail(pe, pt, pr, BITS, in->x, in->y, in->z, 0, 0, 0, in->u, in->v, in->w, in->theta);
	scale = fmaxl(SFX(max3)(want), SFX(max3)(pe));
	if (unit) {
		api->axis_point_unit(p, in->x, in->y, in->z, in->u, in->v, in->w, in->theta);
		api->axis_point_unit(back, p[0], p[1], p[2], in->u, in->v, in->w, -in->theta);
	} else {
		ck_assert_int_eq(api->axis_point(p, in->x, in->y, in->z, in->u, in->v, in->w, in->theta), AXISROT_OK);
		ck_assert_int_eq(api->axis_point(back, p[0], p[1], p[2], in->u, in->v, in->w, -in->theta), AXISROT_OK);
	}
	SFX(point_agreement)(st, fn, p, pe, pt, pr, scale);
	g[0] = back[0], g[1] = back[1], g[2] = back[2];
	measure(metric(TNAME, st, fn, "roundtrip"), SFX(point_dist)(g, want, scale));
}

static void SFX(axis_sample)(int iter)
{
	SFX(axis_in_t) in, un;
	ldmat_t re, rt, rr, ue, ut, ur;
	SFX(draw_axis)(&in, 0);
	SFX(draw_axis)(&un, 1);
	measure_context(iter, "%s: u,v,w = %La %La %La; x,y,z = %La %La %La; theta = %La;"
			" unit: u,v,w = %La %La %La; x,y,z = %La %La %La; theta = %La", TNAME,
			(long double)in.u, (long double)in.v, (long double)in.w, (long double)in.x,
			(long double)in.y, (long double)in.z, (long double)in.theta,
			(long double)un.u, (long double)un.v, (long double)un.w, (long double)un.x,
			(long double)un.y, (long double)un.z, (long double)un.theta);
	ref_line_tail(re, rt, rr, BITS, 0, 0, 0, in.u, in.v, in.w, in.theta);
	ref_line_tail(ue, ut, ur, BITS, 0, 0, 0, un.u, un.v, un.w, un.theta);
	{
		T d[3] = {un.u, un.v, un.w};
		SFX(direction_share)("axis_matrix_unit", d, un.theta, ue);
	}
	for (int s = 0; s < API_NSTYLES; s++) {
		SFX(axis_matrix_checks)(&SFX(axis_apis)[s], &in, 0, re, rt, rr);
		SFX(axis_matrix_checks)(&SFX(axis_apis)[s], &un, 1, ue, ut, ur);
		SFX(axis_point_checks)(&SFX(axis_apis)[s], &in, 0);
		SFX(axis_point_checks)(&SFX(axis_apis)[s], &un, 1);
	}
}
