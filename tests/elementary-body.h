/* SPDX-License-Identifier: MIT */
/* elementary-body.h -- R_x, R_y, R_z, the composed rotations, and the step
   matrices T_P1, T_xz, T_z, one precision.  Included by t-elementary.c with
   T, SFX, EPS, TINY, BITS and TNAME defined. */

#include "api-table.h"
#include "rotation-common.h"

typedef struct {
	const char *style;
	void (*rx)(T[4][4], T);
	void (*ry)(T[4][4], T);
	void (*rz)(T[4][4], T);
	void (*xyz)(T[4][4], T, T, T);
	void (*zyx)(T[4][4], T, T, T);
	void (*t_p1)(T[4][4], T, T, T);     /* the step matrices: accurate only */
	int (*t_xz)(T[4][4], T, T, T);
	int (*t_z)(T[4][4], T, T, T);
} SFX(elem_api_t);

/* the elementary rotations and the step matrices, from the catalog */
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
#define API_FIELD_M4_A API_TAKE
#define API_FIELD_M4_AAA API_TAKE
#define API_FIELD_M4_L API_TAKE
#define API_FIELD_M4_D API_TAKE
#define API_FIELD_M3_DA API_SKIP
#define API_FIELD_P3_XDA API_SKIP
#define API_FIELD_M4_LDA API_SKIP
#define API_FIELD_P3_XLDA API_SKIP
#define API_FIELD_M4_LQA API_SKIP
#define API_FIELD_AOS_LDA API_SKIP
#define API_FIELD_SOA_LDA API_SKIP
static const SFX(elem_api_t) SFX(elem_apis)[API_NSTYLES] = {API_STYLES, AXISROT_CATALOG(API_ENTRY)};
#undef API_FIELD_M4_A
#undef API_FIELD_M4_AAA
#undef API_FIELD_M4_L
#undef API_FIELD_M4_D
#undef API_FIELD_M3_DA
#undef API_FIELD_P3_XDA
#undef API_FIELD_M4_LDA
#undef API_FIELD_P3_XLDA
#undef API_FIELD_M4_LQA
#undef API_FIELD_AOS_LDA
#undef API_FIELD_SOA_LDA

static const char *const SFX(elem_names)[3] = {"rx", "ry", "rz"};

static void SFX(elementary_checks)(const SFX(elem_api_t) *api, const T angle[3])
{
	const char *st = api->style;
	void (*const r[3])(T[4][4], T) = {api->rx, api->ry, api->rz};
	T m[4][4];
	ldmat_t M[3], X, re, rr, P, Q;
	for (int k = 0; k < 3; k++) {
		const char *fn = SFX(elem_names)[k];
		r[k](m, angle[k]);
		SFX(from4)(M[k], m);
		ref_elementary(re, rr, BITS, k, angle[k]);
		SFX(matrix_agreement)(st, fn, M[k], re, NULL, rr, 4, 0);
		SFX(rotation_defects)(st, fn, M[k]);
		r[k](m, -angle[k]);
		SFX(from4)(X, m);
		SFX(inverse_defect)(st, fn, M[k], X, 4, 0);
	}
	for (int xyz = 1; xyz >= 0; xyz--) {
		const char *fn = xyz ? "xyz" : "zyx";
		(xyz ? api->xyz : api->zyx)(m, angle[0], angle[1], angle[2]);
		SFX(from4)(X, m);
		ref_composed(re, rr, BITS, xyz, angle[0], angle[1], angle[2]);
		SFX(matrix_agreement)(st, fn, X, re, NULL, rr, 4, 0);
		SFX(rotation_defects)(st, fn, X);
		/* equals the product of the library's own R_x, R_y, R_z */
		if (xyz) {
			mp_matmul(P, M[1], M[0], 4);
			mp_matmul(Q, M[2], P, 4);
		} else {
			mp_matmul(P, M[1], M[2], 4);
			mp_matmul(Q, M[0], P, 4);
		}
		measure(metric(TNAME, st, fn, "vs-product"), SFX(mat_dist)(X, Q, 4, 0));
	}
}

static void SFX(step_checks)(T u, T v, T w, T a, T b, T c)
{
	T m[4][4];
	ldmat_t xz, z, re, rr, P;
	long double got[3], want[3], len;
	/* T_P1 is exact */
	SFX(elem_apis)[0].t_p1(m, a, b, c);
	SFX(from4)(P, m);
	for (int i = 0; i < 4; i++)
		for (int j = 0; j < 4; j++)
			re[i][j] = rr[i][j] = SFX(identity)[i][j];
	re[0][3] = rr[0][3] = -(long double)a;
	re[1][3] = rr[1][3] = -(long double)b;
	re[2][3] = rr[2][3] = -(long double)c;
	SFX(matrix_agreement)("accurate", "t_p1", P, re, NULL, rr, 4,
			      fmaxl(fmaxl(fabsl(a), fabsl(b)), fabsl(c)));

	ck_assert_int_eq(SFX(elem_apis)[0].t_xz(m, u, v, w), AXISROT_OK);
	SFX(from4)(xz, m);
	ref_t_xz(re, rr, BITS, u, v, w);
	SFX(matrix_agreement)("accurate", "t_xz", xz, re, NULL, rr, 4, 0);
	SFX(rotation_defects)("accurate", "t_xz", xz);
	ck_assert_int_eq(SFX(elem_apis)[0].t_z(m, u, v, w), AXISROT_OK);
	SFX(from4)(z, m);
	ref_t_z(re, rr, BITS, u, v, w);
	SFX(matrix_agreement)("accurate", "t_z", z, re, NULL, rr, 4, 0);
	SFX(rotation_defects)("accurate", "t_z", z);
	/* T_z T_xz <u,v,w> = (0, 0, sqrt(L)) */
	mp_matmul(P, z, xz, 4);
	mp_apply(got, P, 3, u, v, w);
	len = sqrtl((long double)u * u + (long double)v * v + (long double)w * w);
	want[0] = want[1] = 0;
	want[2] = len;
	measure(metric(TNAME, "accurate", "t_z t_xz", "maps-to-z"), SFX(point_dist)(got, want, len));
}

static void SFX(elementary_sample)(int iter)
{
	T angle[3], u, v, w, a, b, c;
	long double d[3];
	int k = rnd_int(-40, 40);
	for (int i = 0; i < 3; i++)
		angle[i] = (T)rnd_logu(1e-12L, 1e6L);
	rnd_direction(d);
	u = (T)ldexpl(d[0], k);
	v = (T)ldexpl(d[1], k);
	w = (T)ldexpl(d[2], k);
	a = (T)(rnd_gauss() * powl(10, 4 * rnd_unit()));
	b = (T)(rnd_gauss() * powl(10, 4 * rnd_unit()));
	c = (T)(rnd_gauss() * powl(10, 4 * rnd_unit()));
	measure_context(iter, "%s: alpha,beta,gamma = %La %La %La; u,v,w = %La %La %La; a,b,c = %La %La %La",
			TNAME, (long double)angle[0], (long double)angle[1], (long double)angle[2],
			(long double)u, (long double)v, (long double)w, (long double)a, (long double)b,
			(long double)c);
	for (int s = 0; s < API_NSTYLES; s++)
		SFX(elementary_checks)(&SFX(elem_apis)[s], angle);
	if (u != 0 || v != 0)
		SFX(step_checks)(u, v, w, a, b, c);
}
