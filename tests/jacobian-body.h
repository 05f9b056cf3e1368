/* SPDX-License-Identifier: MIT */
/* jacobian-body.h -- the derivatives, one precision: the point with its
   Jacobian about a line and about an axis, and dM/dtheta, against the
   dual-number reference (reference-dual.c), on random inputs with small
   angles and short and long directions; and the article's facts about
   them.  Included by t-jacobian.c with T, SFX, EPS, TINY, BITS and TNAME
   defined. */

#include "api-table.h"
#include "rotation-common.h"

typedef struct {
	const char *style;
	int (*line_point_jacobian)(T[3], T[3][10], T, T, T, T, T, T, T, T, T, T);
	int (*axis_point_jacobian)(T[3], T[3][7], T, T, T, T, T, T, T);
	int (*line_matrix_dtheta)(T[4][4], T, T, T, T, T, T, T);
	int (*line_point)(T[3], T, T, T, T, T, T, T, T, T, T);
	void (*line_point_unit)(T[3], T, T, T, T, T, T, T, T, T, T);   /* in the table, not used */
	int (*axis_point)(T[3], T, T, T, T, T, T, T);
	void (*axis_point_unit)(T[3], T, T, T, T, T, T, T);            /* in the table, not used */
} SFX(jac_api_t);

#define API_FIELD_J3_XLDA API_TAKE
#define API_FIELD_J3_XDA API_TAKE
#define API_FIELD_D4_LDA API_TAKE
#define API_FIELD_P3_XLDA API_TAKE
#define API_FIELD_M4_LDA API_SKIP
#define API_FIELD_M4_LQA API_SKIP
#define API_FIELD_AOS_LDA API_SKIP
#define API_FIELD_SOA_LDA API_SKIP
#define API_FIELD_M3_DA API_SKIP
#define API_FIELD_P3_XDA API_TAKE
#define API_FIELD_M4_A API_SKIP
#define API_FIELD_M4_AAA API_SKIP
#define API_FIELD_M4_L API_SKIP
#define API_FIELD_M4_D API_SKIP
#define API_FIELD_M4_LDG API_SKIP
#define API_FIELD_P3_XLDG API_SKIP
#define API_FIELD_M3_DG API_SKIP
#define API_FIELD_P3_XDG API_SKIP
#define API_FIELD_M4_G API_SKIP
#define API_FIELD_M4_GGG API_SKIP
static const SFX(jac_api_t) SFX(jac_apis)[API_NSTYLES] = {API_STYLES, AXISROT_CATALOG(API_ENTRY)};
#undef API_FIELD_P3_XLDA
#undef API_FIELD_P3_XDA

/* The Jacobian function's point is the point function's, bit for bit (a
   zero's sign too): none of the fast style's fmas may differ */
static void SFX(same_point)(const char *st, const char *name, const T p[3], const T q[3])
{
	for (int i = 0; i < 3; i++) {
		char what[256];
		snprintf(what, sizeof what, "%s %s %s: p[%d] = %La, the point function's %La", TNAME, st, name, i,
			 (long double)p[i], (long double)q[i]);
		measure_require(p[i] == q[i] && !signbit(p[i]) == !signbit(q[i]), what);
	}
}

/* The normwise error of column k of J (n columns) in ulps of its largest
   entry or, if larger, of 1 for the columns of x, y, z and P1 (they are
   entries of R and I - R), of the problem's scale s for theta's (a
   length), of s / |u,v,w| for the direction's (a length over a length). */
static long double SFX(column_error)(const T *J, int n, int k, long double Je[3][10], long double Jt[3][10],
				    int kind, long double s, long double dlen)
{
	long double worst = 0, scale = kind == 0 ? 1 : kind == 1 ? s : s / dlen;
	for (int i = 0; i < 3; i++)
		scale = fmaxl(scale, fabsl(Je[i][k]));
	for (int i = 0; i < 3; i++)
		worst = fmaxl(worst, ulps_of_tail(J[i * n + k], Je[i][k], Jt[i][k], scale, EPS));
	return worst;
}

static void SFX(jac_sample_style)(const SFX(jac_api_t) *api, int iter)
{
	const char *st = api->style;
	long double d[3], pe[3], pt[3], Je[3][10], Jt[3][10], s, dlen;
	T P[3], X[3], g[3], th, p[3], J[3][10], JA[3][7], q[3], m[4][4];
	int k = rnd_int(-30, 30);
	rnd_direction(d);
	for (int i = 0; i < 3; i++) {
		g[i] = (T)ldexpl(d[i], k);
		P[i] = (T)(rnd_gauss() * powl(10, 3 * rnd_unit()));
		X[i] = (T)(P[i] + rnd_gauss() * powl(10, 3 * rnd_unit()));
	}
	/* half the angles small, down to 1e-12 */
	th = rnd_int(0, 1) ? (T)((rnd_unit() * 2 - 1) * 3.14159265358979323846L)
			   : (T)rnd_logu(1e-12L, 1e-3L);
	measure_context(iter, "%s: x,y,z = %La %La %La; a,b,c = %La %La %La; u,v,w = %La %La %La; theta = %La", st,
			(long double)X[0], (long double)X[1], (long double)X[2], (long double)P[0],
			(long double)P[1], (long double)P[2], (long double)g[0], (long double)g[1],
			(long double)g[2], (long double)th);
	dlen = sqrtl((long double)g[0] * g[0] + (long double)g[1] * g[1] + (long double)g[2] * g[2]);
	/* about the line */
	ck_assert_int_eq(api->line_point_jacobian(p, J, X[0], X[1], X[2], P[0], P[1], P[2], g[0], g[1], g[2], th),
			 AXISROT_OK);
	ref_point_jacobian(pe, pt, Je, Jt, X[0], X[1], X[2], P[0], P[1], P[2], g[0], g[1], g[2], th);
	s = 0;
	for (int i = 0; i < 3; i++)
		s = fmaxl(s, fmaxl(fmaxl(fabsl(X[i]), fabsl(P[i])), fabsl(pe[i])));
	{
		long double worst = 0;
		for (int i = 0; i < 3; i++)
			worst = fmaxl(worst, ulps_of_tail(p[i], pe[i], pt[i], s, EPS));
		measure(metric(TNAME, st, "line_point_jacobian", "norm"), worst);
	}
	{
		static const int kinds[10] = {0, 0, 0, 0, 0, 0, 2, 2, 2, 1};
		static const char *const what[3] = {"J-position", "J-theta", "J-direction"};
		for (int c = 0; c < 10; c++)
			measure(metric(TNAME, st, "line_point_jacobian", what[kinds[c] == 0 ? 0 : kinds[c] == 1 ? 1 : 2]),
				SFX(column_error)(&J[0][0], 10, c, Je, Jt, kinds[c], s, dlen));
	}
	/* the same point as line_point computes it, bit for bit */
	ck_assert_int_eq(api->line_point(q, X[0], X[1], X[2], P[0], P[1], P[2], g[0], g[1], g[2], th), AXISROT_OK);
	SFX(same_point)(st, "line_point_jacobian", p, q);
	/* the facts: J_x + J_P1 = I (moving the point and the line together
	   moves p with them), and the direction's columns are orthogonal to
	   the direction (J_u u = 0, its length does not matter) */
	{
		long double worst = 0, ortho = 0;
		for (int i = 0; i < 3; i++) {
			long double dot = 0;
			for (int j = 0; j < 3; j++)
				worst = fmaxl(worst, fabsl((long double)J[i][j] + J[i][3 + j] - (i == j)) / EPS);
			for (int j = 0; j < 3; j++)
				dot += (long double)J[i][6 + j] * g[j];
			ortho = fmaxl(ortho, fabsl(dot) / (s * EPS));
		}
		measure(metric(TNAME, st, "line_point_jacobian", "translation-sum"), worst);
		measure(metric(TNAME, st, "line_point_jacobian", "scale-free"), ortho);
	}
	/* about the axis, the point as axis_point computes it */
	ck_assert_int_eq(api->axis_point_jacobian(p, JA, X[0], X[1], X[2], g[0], g[1], g[2], th), AXISROT_OK);
	ck_assert_int_eq(api->axis_point(q, X[0], X[1], X[2], g[0], g[1], g[2], th), AXISROT_OK);
	SFX(same_point)(st, "axis_point_jacobian", p, q);
	ref_point_jacobian(pe, pt, Je, Jt, X[0], X[1], X[2], 0, 0, 0, g[0], g[1], g[2], th);
	s = 0;
	for (int i = 0; i < 3; i++)
		s = fmaxl(s, fmaxl(fabsl(X[i]), fabsl(pe[i])));
	{
		/* the axis function's columns: x, y, z, u, v, w, theta */
		long double Ja[3][10], Jat[3][10], worst = 0;
		static const int from[7] = {0, 1, 2, 6, 7, 8, 9}, kinds[7] = {0, 0, 0, 2, 2, 2, 1};
		for (int i = 0; i < 3; i++) {
			worst = fmaxl(worst, ulps_of_tail(p[i], pe[i], pt[i], s, EPS));
			for (int c = 0; c < 7; c++)
				Ja[i][c] = Je[i][from[c]], Jat[i][c] = Jt[i][from[c]];
		}
		measure(metric(TNAME, st, "axis_point_jacobian", "norm"), worst);
		worst = 0;
		for (int c = 0; c < 7; c++)
			worst = fmaxl(worst, SFX(column_error)(&JA[0][0], 7, c, Ja, Jat, kinds[c], s, dlen));
		measure(metric(TNAME, st, "axis_point_jacobian", "J-norm"), worst);
	}
	/* dM/dtheta */
	{
		ldmat_t me, mt, got;
		long double p1 = fmaxl(fmaxl(fabsl(P[0]), fabsl(P[1])), fabsl(P[2]));
		ck_assert_int_eq(api->line_matrix_dtheta(m, P[0], P[1], P[2], g[0], g[1], g[2], th), AXISROT_OK);
		ref_line_dtheta(me, mt, P[0], P[1], P[2], g[0], g[1], g[2], th);
		SFX(from4)(got, m);
		for (int j = 0; j < 4; j++)
			ck_assert_msg(m[3][j] == 0, "%s %s line_matrix_dtheta: m[3][%d] = %La", TNAME, st, j,
				      (long double)m[3][j]);
		measure(metric(TNAME, st, "line_matrix_dtheta", "norm"), SFX(mat_dist_tail)(got, me, mt, 4, p1));
	}
}

static void SFX(jacobian_sample)(int iter)
{
	for (int s = 0; s < API_NSTYLES; s++)
		if (SFX(jac_apis)[s].line_point_jacobian)
			SFX(jac_sample_style)(&SFX(jac_apis)[s], iter);
}
