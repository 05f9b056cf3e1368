/* SPDX-License-Identifier: MIT */
/* line-body.h -- rotation about a line: line_matrix, line_point, their
   unit forms and two_point_matrix, both styles, one precision.  Included by
   t-line.c with T, SFX, EPS, TINY, BITS, TNAME and K2 (the largest |k| for
   the 2^k scaling, within T's range) defined. */

#include "api-table.h"
#include "rotation-common.h"

typedef struct {
	const char *style;
	int (*line_points)(T (*)[3], const T (*)[3], size_t, T, T, T, T, T, T, T);
	void (*line_points_unit)(T (*)[3], const T (*)[3], size_t, T, T, T, T, T, T, T);
	int (*line_points_soa)(T *, T *, T *, size_t, T, T, T, T, T, T, T);
	void (*line_points_soa_unit)(T *, T *, T *, size_t, T, T, T, T, T, T, T);
	int (*line_matrix)(T[4][4], T, T, T, T, T, T, T);
	void (*line_matrix_unit)(T[4][4], T, T, T, T, T, T, T);
	int (*line_point)(T[3], T, T, T, T, T, T, T, T, T, T);
	void (*line_point_unit)(T[3], T, T, T, T, T, T, T, T, T, T);
	int (*two_point_matrix)(T[4][4], T, T, T, T, T, T, T);
} SFX(line_api_t);

/* the functions about a line, from the catalog */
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
#define API_FIELD_M4_LDA API_TAKE
#define API_FIELD_P3_XLDA API_TAKE
#define API_FIELD_M4_LQA API_TAKE
#define API_FIELD_AOS_LDA API_TAKE
#define API_FIELD_SOA_LDA API_TAKE
#define API_FIELD_M3_DA API_SKIP
#define API_FIELD_P3_XDA API_SKIP
#define API_FIELD_M4_A API_SKIP
#define API_FIELD_M4_AAA API_SKIP
#define API_FIELD_M4_L API_SKIP
#define API_FIELD_M4_D API_SKIP
static const SFX(line_api_t) SFX(line_apis)[API_NSTYLES] = {API_STYLES, AXISROT_CATALOG(API_ENTRY)};
#undef API_FIELD_M4_LDA
#undef API_FIELD_P3_XLDA
#undef API_FIELD_M4_LQA
#undef API_FIELD_AOS_LDA
#undef API_FIELD_SOA_LDA
#undef API_FIELD_M3_DA
#undef API_FIELD_P3_XDA
#undef API_FIELD_M4_A
#undef API_FIELD_M4_AAA
#undef API_FIELD_M4_L
#undef API_FIELD_M4_D

typedef struct {
	T a, b, c, u, v, w, x, y, z, theta;
} SFX(line_in_t);

static void SFX(draw_line)(SFX(line_in_t) *in, int unit)
{
	long double d[3];
	int k = rnd_int(-40, 40);
	if (unit) {
		T du[3];
		SFX(unit_direction)(du);
		in->u = du[0], in->v = du[1], in->w = du[2];
	} else {
		rnd_direction(d);
		in->u = (T)ldexpl(d[0], k);
		in->v = (T)ldexpl(d[1], k);
		in->w = (T)ldexpl(d[2], k);
	}
	/* the line point within 1e-2 to 1e4 of the origin, the point near it */
	in->a = (T)(rnd_gauss() * powl(10, -2 + 6 * rnd_unit()));
	in->b = (T)(rnd_gauss() * powl(10, -2 + 6 * rnd_unit()));
	in->c = (T)(rnd_gauss() * powl(10, -2 + 6 * rnd_unit()));
	in->x = in->a + (T)(rnd_gauss() * powl(10, -3 + 6 * rnd_unit()));
	in->y = in->b + (T)(rnd_gauss() * powl(10, -3 + 6 * rnd_unit()));
	in->z = in->c + (T)(rnd_gauss() * powl(10, -3 + 6 * rnd_unit()));
	in->theta = (T)rnd_logu(1e-12L, 1e6L);
}

static long double SFX(p1_of)(const SFX(line_in_t) *in)
{
	return fmaxl(fmaxl(fabsl(in->a), fabsl(in->b)), fabsl(in->c));
}

/* A point on the line, P1 + t <u,v,w>, t in [-1e3, 1e3], computed in T. */
static void SFX(on_line)(T q[3], const SFX(line_in_t) *in)
{
	T t = (T)(2000 * rnd_unit() - 1000);
	q[0] = in->a + t * in->u;
	q[1] = in->b + t * in->v;
	q[2] = in->c + t * in->w;
}

/* The matrix leaves points of the line where they are. */
static void SFX(fixed_by_matrix)(const char *style, const char *fn, ldmat_t m,
				 const SFX(line_in_t) *in)
{
	T q[3];
	long double got[3], want[3];
	SFX(on_line)(q, in);
	want[0] = q[0], want[1] = q[1], want[2] = q[2];
	mp_apply(got, m, 4, q[0], q[1], q[2]);
	measure(metric(TNAME, style, fn, "fixed"),
		SFX(point_dist)(got, want, fmaxl(SFX(max3)(want), SFX(p1_of)(in))));
}

static void SFX(line_matrix_checks)(const SFX(line_api_t) *api, const SFX(line_in_t) *in,
				    ldmat_t re, ldmat_t rt, ldmat_t rr)
{
	const char *st = api->style, *fn = "line_matrix";
	T m[4][4], t[4][4];
	ldmat_t M, X, P;
	long double p1 = SFX(p1_of)(in);
	ck_assert_int_eq(api->line_matrix(m, in->a, in->b, in->c, in->u, in->v, in->w, in->theta), AXISROT_OK);
	SFX(from4)(M, m);
	SFX(matrix_agreement)(st, fn, M, re, rt, rr, 4, p1);
	SFX(rotation_defects)(st, fn, M);
	ck_assert_int_eq(api->line_matrix(t, in->a, in->b, in->c, in->u, in->v, in->w, -in->theta), AXISROT_OK);
	SFX(from4)(X, t);
	SFX(inverse_defect)(st, fn, M, X, 4, p1);
	SFX(fixed_by_matrix)(st, fn, M, in);

	/* matrix and point function agree */
	{
		T p[3];
		long double got[3], want[3];
		ck_assert_int_eq(api->line_point(p, in->x, in->y, in->z, in->a, in->b, in->c, in->u, in->v,
					    in->w, in->theta), AXISROT_OK);
		got[0] = p[0], got[1] = p[1], got[2] = p[2];
		mp_apply(want, M, 4, in->x, in->y, in->z);
		measure(metric(TNAME, st, fn, "vs-point"),
			SFX(point_dist)(got, want, fmaxl(fmaxl(SFX(max3)(want), p1),
							fmaxl(fmaxl(fabsl(in->x), fabsl(in->y)), fabsl(in->z)))));
	}
	/* <u,v,w> times 2^k */
	{
		int k = rnd_int(-K2, K2);
		int s = api->line_matrix(t, in->a, in->b, in->c, (T)ldexpl(in->u, k), (T)ldexpl(in->v, k),
				    (T)ldexpl(in->w, k), in->theta);
		if (!API_HAS_RANGE(api))
			ck_assert_int_eq(s, AXISROT_OK);
		else
			ck_assert(s == AXISROT_OK || s == AXISROT_ERANGE);   /* paper: L out of range */
		if (s == AXISROT_OK) {
			SFX(from4)(X, t);
			measure(metric(TNAME, st, fn, "scale2k"), SFX(mat_dist)(X, M, 4, p1));
		}
	}
	/* <u,v,w> times any positive factor */
	{
		T f = (T)fabsl(rnd_logu(1e-3L, 1e3L));
		ck_assert_int_eq(api->line_matrix(t, in->a, in->b, in->c, f * in->u, f * in->v, f * in->w,
					     in->theta), AXISROT_OK);
		SFX(from4)(X, t);
		measure(metric(TNAME, st, fn, "scale"), SFX(mat_dist)(X, M, 4, p1));
	}
	/* -<u,v,w> by theta = <u,v,w> by -theta */
	ck_assert_int_eq(api->line_matrix(t, in->a, in->b, in->c, -in->u, -in->v, -in->w, -in->theta), AXISROT_OK);
	SFX(from4)(X, t);
	measure(metric(TNAME, st, fn, "reverse"), SFX(mat_dist)(X, M, 4, p1));
	/* theta1 then theta2 = theta1 + theta2 (dyadic angles: the sum is exact) */
	{
		T t1 = (T)ldexpl(rnd_int(-(1 << 20), 1 << 20), -18);
		T t2 = (T)ldexpl(rnd_int(-(1 << 20), 1 << 20), -18);
		T m1[4][4], m2[4][4];
		ldmat_t A, B;
		ck_assert_int_eq(api->line_matrix(m1, in->a, in->b, in->c, in->u, in->v, in->w, t1), AXISROT_OK);
		ck_assert_int_eq(api->line_matrix(m2, in->a, in->b, in->c, in->u, in->v, in->w, t2), AXISROT_OK);
		ck_assert_int_eq(api->line_matrix(t, in->a, in->b, in->c, in->u, in->v, in->w, t1 + t2), AXISROT_OK);
		SFX(from4)(A, m1);
		SFX(from4)(B, m2);
		mp_matmul(P, A, B, 4);
		SFX(from4)(X, t);
		measure(metric(TNAME, st, fn, "compose"), SFX(mat_dist)(P, X, 4, p1));
	}
	/* theta + 2 pi = theta, for theta within 1e-3 to 4 (the sum is rounded) */
	{
		T th = (T)rnd_logu(1e-3L, 4), m1[4][4];
		ldmat_t A;
		ck_assert_int_eq(api->line_matrix(m1, in->a, in->b, in->c, in->u, in->v, in->w, th), AXISROT_OK);
		ck_assert_int_eq(api->line_matrix(t, in->a, in->b, in->c, in->u, in->v, in->w, th + (T)TWO_PI_L),
				 AXISROT_OK);
		SFX(from4)(A, m1);
		SFX(from4)(X, t);
		measure(metric(TNAME, st, fn, "period"), SFX(mat_dist)(X, A, 4, p1));
	}
	/* the two-point form with P2 = P1 + <u,v,w> exactly equals the direction form */
	{
		T d = in->a + in->u, e = in->b + in->v, f = in->c + in->w;
		T du = d - in->a, dv = e - in->b, dw = f - in->c;
		if (mp_is_difference(du, d, in->a) && mp_is_difference(dv, e, in->b)
		    && mp_is_difference(dw, f, in->c) && (du != 0 || dv != 0 || dw != 0)) {
			T m1[4][4];
			ldmat_t A;
			ck_assert_int_eq(api->two_point_matrix(t, in->a, in->b, in->c, d, e, f, in->theta), AXISROT_OK);
			ck_assert_int_eq(api->line_matrix(m1, in->a, in->b, in->c, du, dv, dw, in->theta), AXISROT_OK);
			SFX(from4)(X, t);
			SFX(from4)(A, m1);
			measure(metric(TNAME, st, "two_point_matrix", "vs-direction"), SFX(mat_dist)(X, A, 4, p1));
			/* against the reference at the direction P2 - P1 (exact) */
			{
				ldmat_t te, tt, tr;
				ref_line_tail(te, tt, tr, BITS, in->a, in->b, in->c, du, dv, dw, in->theta);
				SFX(matrix_agreement)(st, "two_point_matrix", X, te, tt, tr, 4, p1);
			}
			SFX(rotation_defects)(st, "two_point_matrix", X);
		}
	}
}

static void SFX(line_unit_checks)(const SFX(line_api_t) *api, const SFX(line_in_t) *in,
				  ldmat_t re, ldmat_t rt, ldmat_t rr)
{
	const char *st = api->style, *fn = "line_matrix_unit";
	T m[4][4], t[4][4];
	ldmat_t M, X;
	long double p1 = SFX(p1_of)(in);
	api->line_matrix_unit(m, in->a, in->b, in->c, in->u, in->v, in->w, in->theta);
	SFX(from4)(M, m);
	SFX(matrix_agreement)(st, fn, M, re, rt, rr, 4, p1);
	SFX(rotation_defects)(st, fn, M);
	api->line_matrix_unit(t, in->a, in->b, in->c, in->u, in->v, in->w, -in->theta);
	SFX(from4)(X, t);
	SFX(inverse_defect)(st, fn, M, X, 4, p1);
	SFX(fixed_by_matrix)(st, fn, M, in);
	/* the general form at a unit direction is the unit form */
	ck_assert_int_eq(api->line_matrix(t, in->a, in->b, in->c, in->u, in->v, in->w, in->theta), AXISROT_OK);
	SFX(from4)(X, t);
	measure(metric(TNAME, st, "line_matrix", "vs-unit"), SFX(mat_dist)(X, M, 4, p1));
}

/* The point function of the api, general or unit; the status. */
static int SFX(call_point)(const SFX(line_api_t) *api, int unit, T out[3], T x, T y, T z,
			   const SFX(line_in_t) *in, T theta, int range_ok)
{
	int s = AXISROT_OK;
	if (unit)
		api->line_point_unit(out, x, y, z, in->a, in->b, in->c, in->u, in->v, in->w, theta);
	else
		s = api->line_point(out, x, y, z, in->a, in->b, in->c, in->u, in->v, in->w, theta);
	if (range_ok && API_HAS_RANGE(api) && s == AXISROT_ERANGE)
		return s;
	ck_assert_int_eq(s, AXISROT_OK);
	return s;
}

static void SFX(line_point_checks)(const SFX(line_api_t) *api, const SFX(line_in_t) *in, int unit)
{
	const char *st = api->style, *fn = unit ? "line_point_unit" : "line_point";
	T p[3], back[3], q[3], r[3];
	long double pe[3], pt[3], pr[3], scale, g[3], want[3];
	ref_point_tail(pe, pt, pr, BITS, in->x, in->y, in->z, in->a, in->b, in->c, in->u, in->v, in->w, in->theta);
	scale = fmaxl(fmaxl(SFX(p1_of)(in), SFX(max3)(pe)),
		      fmaxl(fmaxl(fabsl(in->x), fabsl(in->y)), fabsl(in->z)));
	SFX(call_point)(api, unit, p, in->x, in->y, in->z, in, in->theta, 0);
	SFX(point_agreement)(st, fn, p, pe, pt, pr, scale);
	/* by theta, then by -theta: back where it was */
	SFX(call_point)(api, unit, back, p[0], p[1], p[2], in, -in->theta, 0);
	g[0] = back[0], g[1] = back[1], g[2] = back[2];
	want[0] = in->x, want[1] = in->y, want[2] = in->z;
	measure(metric(TNAME, st, fn, "roundtrip"), SFX(point_dist)(g, want, scale));
	/* points of the line stay (the paper style may find them out of its
	   range: |<u,v,w>|^2 |P| overflows) */
	SFX(on_line)(q, in);
	if (SFX(call_point)(api, unit, r, q[0], q[1], q[2], in, in->theta, 1) == AXISROT_OK) {
		g[0] = r[0], g[1] = r[1], g[2] = r[2];
		want[0] = q[0], want[1] = q[1], want[2] = q[2];
		measure(metric(TNAME, st, fn, "fixed"),
			SFX(point_dist)(g, want, fmaxl(SFX(max3)(want), SFX(p1_of)(in))));
	}
}

/* The batch functions on points around the line: each against the
   reference; three arrays equal to triples, in place equal to out of place. */
#define NBATCH 13   /* a block of 8 and a remainder */

/* x rounded to its leading bits bits (0 stays 0). */
static T SFX(leading)(T x, int bits)
{
	int e;
	long double m = frexpl((long double)x, &e);
	return (T)ldexpl(nearbyintl(ldexpl(m, bits)), e - bits);
}

/* Points exactly on the line: P1 + t <u,v,w> with t = +-2^k, |t <u,v,w>| a
   few times |P1|, kept where t <u,v,w> and its sum with P1 are exact (then
   q - P1 = t <u,v,w> in every precision).  Returns how many of n. */
static int SFX(exact_on_line)(T q[][3], int n, const SFX(line_in_t) *in)
{
	const T p1[3] = {in->a, in->b, in->c}, d[3] = {in->u, in->v, in->w};
	long double big_p = fmaxl(fmaxl(fabsl(in->a), fabsl(in->b)), fabsl(in->c));
	long double big_d = fmaxl(fmaxl(fabsl(in->u), fabsl(in->v)), fabsl(in->w));
	int k0 = big_p == 0 ? -12 : ilogbl(big_p) - ilogbl(big_d), got = 0;
	for (int k = 0; k < 4 * n && got < n; k++) {
		T t = (T)ldexpl(rnd_unit() < 0.5 ? -1 : 1, k0 + (int)(rnd_unit() * 24) - (big_p == 0 ? 0 : 4));
		T tu[3], p[3];
		int exact = 1;
		for (int i = 0; i < 3; i++) {
			volatile T bb, err;     /* 2Sum: err is the rounding error of p1 + tu */
			tu[i] = t * d[i];
			p[i] = p1[i] + tu[i];
			bb = p[i] - p1[i];
			err = (p1[i] - (p[i] - bb)) + (tu[i] - bb);
			/* t <u,v,w> exact too: no underflow */
			exact &= isfinite(p[i]) && err == 0 && tu[i] / t == d[i];
		}
		if (exact) {
			q[got][0] = p[0], q[got][1] = p[1], q[got][2] = p[2];
			got++;
		}
	}
	return got;
}

/* The batch (both layouts) and the point function leave exact points of the
   line exactly where they are: metric "on-line-moved", coordinates moved. */
static void SFX(on_line_checks)(const SFX(line_api_t) *api, const SFX(line_in_t) *in, int unit)
{
	const char *st = api->style;
	T q[NBATCH][3], out[NBATCH][3], x[NBATCH], y[NBATCH], z[NBATCH], r[3];
	SFX(line_in_t) line = *in;   /* P1 (and a general direction) with short
					significands, so that many sums are exact */
	int n, moved_aos = 0, moved_soa = 0, moved_point = 0, ok_point = 1;
	line.a = SFX(leading)(in->a, BITS / 4);
	line.b = SFX(leading)(in->b, BITS / 4);
	line.c = SFX(leading)(in->c, BITS / 4);
	if (!unit) {
		line.u = SFX(leading)(in->u, BITS / 2);
		line.v = SFX(leading)(in->v, BITS / 2);
		line.w = SFX(leading)(in->w, BITS / 2);
	}
	in = &line;
	n = SFX(exact_on_line)(q, NBATCH, in);
	if (n == 0)
		return;
	for (int k = 0; k < n; k++)
		x[k] = q[k][0], y[k] = q[k][1], z[k] = q[k][2];
	if (unit) {
		api->line_points_unit(out, (const T (*)[3])q, (size_t)n, in->a, in->b, in->c, in->u, in->v, in->w,
				      in->theta);
		api->line_points_soa_unit(x, y, z, (size_t)n, in->a, in->b, in->c, in->u, in->v, in->w, in->theta);
	} else if (api->line_points(out, (const T (*)[3])q, (size_t)n, in->a, in->b, in->c, in->u, in->v, in->w,
				    in->theta) != AXISROT_OK
		   || api->line_points_soa(x, y, z, (size_t)n, in->a, in->b, in->c, in->u, in->v, in->w,
					   in->theta) != AXISROT_OK)
		return;     /* the paper style's range: checked elsewhere */
	for (int k = 0; k < n; k++) {
		moved_aos += (out[k][0] != q[k][0]) + (out[k][1] != q[k][1]) + (out[k][2] != q[k][2]);
		moved_soa += (x[k] != q[k][0]) + (y[k] != q[k][1]) + (z[k] != q[k][2]);
		if (SFX(call_point)(api, unit, r, q[k][0], q[k][1], q[k][2], in, in->theta, 1) == AXISROT_OK)
			moved_point += (r[0] != q[k][0]) + (r[1] != q[k][1]) + (r[2] != q[k][2]);
		else
			ok_point = 0;
	}
	measure(metric(TNAME, st, unit ? "line_points_unit" : "line_points", "on-line-moved"), moved_aos);
	measure(metric(TNAME, st, unit ? "line_points_soa_unit" : "line_points_soa", "on-line-moved"), moved_soa);
	if (ok_point)
		measure(metric(TNAME, st, unit ? "line_point_unit" : "line_point", "on-line-moved"), moved_point);
}
static void SFX(batch_checks)(const SFX(line_api_t) *api, const SFX(line_in_t) *in, int unit)
{
	const char *st = api->style, *fn = unit ? "line_points_unit" : "line_points";
	T pts[NBATCH][3], out[NBATCH][3], x[NBATCH], y[NBATCH], z[NBATCH];
	long double scale = SFX(p1_of)(in);
	for (int k = 0; k < NBATCH; k++) {
		pts[k][0] = in->a + (T)(rnd_gauss() * powl(10, -3 + 6 * rnd_unit()));
		pts[k][1] = in->b + (T)(rnd_gauss() * powl(10, -3 + 6 * rnd_unit()));
		pts[k][2] = in->c + (T)(rnd_gauss() * powl(10, -3 + 6 * rnd_unit()));
		x[k] = pts[k][0], y[k] = pts[k][1], z[k] = pts[k][2];
	}
	if (unit) {
		api->line_points_unit(out, (const T (*)[3])pts, NBATCH, in->a, in->b, in->c, in->u, in->v, in->w, in->theta);
		api->line_points_soa_unit(x, y, z, NBATCH, in->a, in->b, in->c, in->u, in->v, in->w, in->theta);
	} else {
		ck_assert_int_eq(api->line_points(out, (const T (*)[3])pts, NBATCH, in->a, in->b, in->c, in->u, in->v,
					     in->w, in->theta), AXISROT_OK);
		ck_assert_int_eq(api->line_points_soa(x, y, z, NBATCH, in->a, in->b, in->c, in->u, in->v, in->w, in->theta),
				 AXISROT_OK);
	}
	for (int k = 0; k < NBATCH; k++) {
		long double pe[3], pt[3], pr[3];
		long double s = fmaxl(scale, SFX(max3)((long double[3]){pts[k][0], pts[k][1], pts[k][2]}));
		ref_point_tail(pe, pt, pr, BITS, pts[k][0], pts[k][1], pts[k][2], in->a, in->b, in->c, in->u, in->v,
			  in->w, in->theta);
		SFX(point_agreement)(st, fn, out[k], pe, pt, pr, s);
		measure(metric(TNAME, st, fn, "soa-vs-aos"),
			(x[k] != out[k][0]) + (y[k] != out[k][1]) + (z[k] != out[k][2]));
	}
	/* in place: out = in */
	if (unit)
		api->line_points_unit(pts, (const T (*)[3])pts, NBATCH, in->a, in->b, in->c, in->u, in->v, in->w, in->theta);
	else
		ck_assert_int_eq(api->line_points(pts, (const T (*)[3])pts, NBATCH, in->a, in->b, in->c, in->u, in->v,
					     in->w, in->theta), AXISROT_OK);
	for (int k = 0; k < NBATCH; k++)
		measure(metric(TNAME, st, fn, "in-place"),
			(pts[k][0] != out[k][0]) + (pts[k][1] != out[k][1]) + (pts[k][2] != out[k][2]));
}

/* Past 4096 points a batch takes its first points one by one, until its
   input is on a 64-byte line, then blocks of 8 (16 in float), then the
   rest one by one: each point of a large batch, its input shifted by 0
   to 15 coordinates from a line, the same bits as that point alone
   (metric "large-vs-one", coordinates that differ), in both layouts.  It
   is what holds float's blocks: the 13 points of batch_checks are its
   remainder alone. */
#define NLARGE (4096 + 27)
static void SFX(large_batch_checks)(const SFX(line_api_t) *api, const SFX(line_in_t) *in, int unit, int shift,
				    uint64_t state)
{
	const char *st = api->style, *fn = unit ? "line_points_unit" : "line_points";
	const char *fs = unit ? "line_points_soa_unit" : "line_points_soa";
	size_t bytes = ((sizeof(T) * (3 * NLARGE + 16) + 63) / 64) * 64;
	T *ibuf = aligned_alloc(64, bytes), *obuf = aligned_alloc(64, bytes);
	T *xs = aligned_alloc(64, bytes), *ys = aligned_alloc(64, bytes), *zs = aligned_alloc(64, bytes);
	T (*pts)[3], (*out)[3], *x, *y, *z;
	int differ = 0, differ_soa = 0;
	ck_assert(ibuf && obuf && xs && ys && zs);
	pts = (T (*)[3])(ibuf + shift), out = (T (*)[3])(obuf + shift);
	x = xs + shift, y = ys + shift, z = zs + shift;
	/* the points from a state of their own, so that the suite's draws
	   after them are what they were */
	for (int k = 0; k < 3 * NLARGE; k++) {
		uint64_t r = rnd_u64_from(&state);
		long double off;
		/* +-10^e, e uniform in [-3, 3) */
		off = ((r & 1) ? -1 : 1) * powl(10, -3 + 6 * ldexpl((long double)(r >> 11), -53));
		pts[k / 3][k % 3] = (T)((k % 3 == 0 ? in->a : k % 3 == 1 ? in->b : in->c) + off);
	}
	for (int k = 0; k < NLARGE; k++)
		x[k] = pts[k][0], y[k] = pts[k][1], z[k] = pts[k][2];
	if (unit) {
		api->line_points_unit(out, (const T (*)[3])pts, NLARGE, in->a, in->b, in->c, in->u, in->v, in->w,
				      in->theta);
		api->line_points_soa_unit(x, y, z, NLARGE, in->a, in->b, in->c, in->u, in->v, in->w, in->theta);
	} else {
		ck_assert_int_eq(api->line_points(out, (const T (*)[3])pts, NLARGE, in->a, in->b, in->c, in->u,
						  in->v, in->w, in->theta), AXISROT_OK);
		ck_assert_int_eq(api->line_points_soa(x, y, z, NLARGE, in->a, in->b, in->c, in->u, in->v, in->w,
						      in->theta), AXISROT_OK);
	}
	for (int k = 0; k < NLARGE; k++) {
		T one[1][3];
		if (unit)
			api->line_points_unit(one, (const T (*)[3])&pts[k], 1, in->a, in->b, in->c, in->u, in->v,
					      in->w, in->theta);
		else
			ck_assert_int_eq(api->line_points(one, (const T (*)[3])&pts[k], 1, in->a, in->b, in->c,
							  in->u, in->v, in->w, in->theta), AXISROT_OK);
		for (int i = 0; i < 3; i++)
			differ += one[0][i] != out[k][i];
		differ_soa += (one[0][0] != x[k]) + (one[0][1] != y[k]) + (one[0][2] != z[k]);
	}
	measure(metric(TNAME, st, fn, "large-vs-one"), differ);
	measure(metric(TNAME, st, fs, "large-vs-one"), differ_soa);
	free(ibuf), free(obuf), free(xs), free(ys), free(zs);
}

static void SFX(line_sample)(int iter)
{
	SFX(line_in_t) in, un;
	ldmat_t re, rt, rr, ue, ut, ur;
	SFX(draw_line)(&in, 0);
	SFX(draw_line)(&un, 1);
	measure_context(iter, "%s: a,b,c = %La %La %La; u,v,w = %La %La %La; x,y,z = %La %La %La;"
			" theta = %La; unit: a,b,c = %La %La %La; u,v,w = %La %La %La; x,y,z = %La %La %La;"
			" theta = %La", TNAME,
			(long double)in.a, (long double)in.b, (long double)in.c, (long double)in.u,
			(long double)in.v, (long double)in.w, (long double)in.x, (long double)in.y,
			(long double)in.z, (long double)in.theta,
			(long double)un.a, (long double)un.b, (long double)un.c, (long double)un.u,
			(long double)un.v, (long double)un.w, (long double)un.x, (long double)un.y,
			(long double)un.z, (long double)un.theta);
	ref_line_tail(re, rt, rr, BITS, in.a, in.b, in.c, in.u, in.v, in.w, in.theta);
	ref_line_tail(ue, ut, ur, BITS, un.a, un.b, un.c, un.u, un.v, un.w, un.theta);
	{
		T d[3] = {un.u, un.v, un.w};
		SFX(direction_share)("line_matrix_unit", d, un.theta, ue);
	}
	{
		/* a direction unit only to float's precision, |d|^2 - 1 near 1e-7: the
		   accurate unit form corrects it to third order, so its error is
		   its rounding still (the paper style's is the 1e-7) */
		SFX(line_in_t) cu = un;
		float f[3] = {(float)un.u, (float)un.v, (float)un.w};
		ldmat_t ce, ct, cr;
		T m[4][4];
		ldmat_t M;
		cu.u = f[0], cu.v = f[1], cu.w = f[2];
		ref_line_tail(ce, ct, cr, BITS, cu.a, cu.b, cu.c, cu.u, cu.v, cu.w, cu.theta);
		SFX(line_apis)[0].line_matrix_unit(m, cu.a, cu.b, cu.c, cu.u, cu.v, cu.w, cu.theta);
		SFX(from4)(M, m);
		measure(metric(TNAME, "accurate", "line_matrix_unit", "float-unit"),
			SFX(mat_dist_tail)(M, ce, ct, 4, SFX(p1_of)(&cu)));
	}
	for (int s = 0; s < API_NSTYLES; s++) {
		SFX(line_matrix_checks)(&SFX(line_apis)[s], &in, re, rt, rr);
		SFX(line_unit_checks)(&SFX(line_apis)[s], &un, ue, ut, ur);
		SFX(line_point_checks)(&SFX(line_apis)[s], &in, 0);
		SFX(line_point_checks)(&SFX(line_apis)[s], &un, 1);
		SFX(batch_checks)(&SFX(line_apis)[s], &in, 0);
		SFX(batch_checks)(&SFX(line_apis)[s], &un, 1);
		SFX(on_line_checks)(&SFX(line_apis)[s], &in, 0);
		SFX(on_line_checks)(&SFX(line_apis)[s], &un, 1);
	}
	for (int s = 0; iter % 50 == 0 && s < API_NSTYLES; s++) {   /* 30 samples: each shift, both forms */
		SFX(large_batch_checks)(&SFX(line_apis)[s], &in, 0, (iter / 50) % 16, rng_seed + 2 * (uint64_t)iter);
		SFX(large_batch_checks)(&SFX(line_apis)[s], &un, 1, (iter / 50 + 8) % 16, rng_seed + 2 * (uint64_t)iter + 1);
	}
}
