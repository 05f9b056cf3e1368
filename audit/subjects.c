/* SPDX-License-Identifier: MIT */
/* subjects -- the functions the audit measures, behind one convention */
#include "subjects.h"

#include <cglm/cglm.h>
#include <math.h>

#include "axisrot.h"
#include "catalog.h"
#include "peers-cxx.h"
#include "peers.h"

/* The peers, from bench/peers.h: in double, each given the direction it
   expects (normalized in double for the Rodrigues forms). */
static void to_out(long double out[SUBJECT_OUT], double m[4][4])
{
	for (int i = 0; i < 16; i++)
		out[i] = m[i / 4][i % 4];
}

static void seen_double(sample_t *seen, const sample_t *in, double u, double v, double w)
{
	*seen = *in;
	seen->a = (double)in->a, seen->b = (double)in->b, seen->c = (double)in->c;
	seen->u = u, seen->v = v, seen->w = w, seen->theta = (double)in->theta;
}

static void unit_double(const sample_t *in, double *u, double *v, double *w)
{
	double n;
	*u = (double)in->u, *v = (double)in->v, *w = (double)in->w;
	n = sqrt(*u * *u + *v * *v + *w * *w);
	*u /= n, *v /= n, *w /= n;
}

/* A peer's 4x4 matrix about a line through a point, in double, given the
   axis normalized in double: Eigen and GLM, the libraries
   (bench/peers-cxx.cpp), and Gohlke's formula (bench/peers.h). */
typedef void peer_line_d(double m[4][4], double a, double b, double c, double u, double v, double w,
			 double theta);
static int run_line_d(peer_line_d *peer, long double out[SUBJECT_OUT], const sample_t *in, sample_t *seen)
{
	double m[4][4], u, v, w;
	unit_double(in, &u, &v, &w);
	peer(m, (double)in->a, (double)in->b, (double)in->c, u, v, w, (double)in->theta);
	to_out(out, m);
	seen_double(seen, in, u, v, w);
	return 0;
}

static int run_eigen(long double out[SUBJECT_OUT], const sample_t *in, sample_t *seen)
{
	return run_line_d(peer_eigen_line, out, in, seen);
}

static int run_glm(long double out[SUBJECT_OUT], const sample_t *in, sample_t *seen)
{
	return run_line_d(peer_glm_line, out, in, seen);
}

static int run_gohlke(long double out[SUBJECT_OUT], const sample_t *in, sample_t *seen)
{
	return run_line_d(peer_rodrigues, out, in, seen);
}

/* The same in float: inputs rounded to float, the axis normalized in
   float; -1 where float cannot hold them. */
typedef void peer_line_f(float m[4][4], float a, float b, float c, float u, float v, float w, float theta);
static int run_line_f(peer_line_f *peer, long double out[SUBJECT_OUT], const sample_t *in, sample_t *seen)
{
	float m[4][4], p[3] = {(float)in->a, (float)in->b, (float)in->c};
	float d[3] = {(float)in->u, (float)in->v, (float)in->w}, n;
	n = sqrtf(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
	d[0] /= n, d[1] /= n, d[2] /= n;
	*seen = *in;
	seen->a = p[0], seen->b = p[1], seen->c = p[2], seen->u = d[0], seen->v = d[1], seen->w = d[2];
	seen->theta = (float)in->theta;
	if (!(isfinite(p[0]) && isfinite(p[1]) && isfinite(p[2]) && isfinite(d[0]) && isfinite(d[1])
	      && isfinite(d[2]) && isfinite((float)in->theta)))
		return -1;
	peer(m, p[0], p[1], p[2], d[0], d[1], d[2], (float)in->theta);
	for (int i = 0; i < 16; i++)
		out[i] = m[i / 4][i % 4];
	return 0;
}

static int run_eigen_f(long double out[SUBJECT_OUT], const sample_t *in, sample_t *seen)
{
	return run_line_f(peer_eigen_linef, out, in, seen);
}

static int run_glm_f(long double out[SUBJECT_OUT], const sample_t *in, sample_t *seen)
{
	return run_line_f(peer_glm_linef, out, in, seen);
}

/* the article's algorithm in floating point: undefined (0/0) where u = v = 0 */
static int run_product(long double out[SUBJECT_OUT], const sample_t *in, sample_t *seen)
{
	double m[4][4], u = (double)in->u, v = (double)in->v, w = (double)in->w;
	peer_product(m, (double)in->a, (double)in->b, (double)in->c, u, v, w, (double)in->theta);
	to_out(out, m);
	seen_double(seen, in, u, v, w);
	return 0;
}

/* cglm's glm_rotate_atm, in float (cglm's mat4 is column-major). */
static int peer_cglm(long double out[SUBJECT_OUT], const sample_t *in, sample_t *seen)
{
	float u = (float)in->u, v = (float)in->v, w = (float)in->w, n;
	mat4 m;
	vec3 pivot = {(float)in->a, (float)in->b, (float)in->c};
	n = sqrtf(u * u + v * v + w * w);
	u /= n, v /= n, w /= n;
	{
		vec3 axis = {u, v, w};
		glm_rotate_atm(m, pivot, (float)in->theta, axis);
	}
	for (int i = 0; i < 16; i++)
		out[i] = m[i % 4][i / 4];
	*seen = *in;
	seen->a = pivot[0], seen->b = pivot[1], seen->c = pivot[2], seen->u = u, seen->v = v, seen->w = w;
	seen->theta = (float)in->theta;
	return 0;
}

/* axisrot's functions: one wrapper per function, precision and style */
#define ROUND_IN(T)                                                                                  \
	T a = (T)in->a, b = (T)in->b, c = (T)in->c, u = (T)in->u, v = (T)in->v, w = (T)in->w;           \
	T x = (T)in->x, y = (T)in->y, z = (T)in->z, th = (T)in->theta;                                  \
	(void)a, (void)b, (void)c, (void)x, (void)y, (void)z
/* as a careful caller would: in long double, rounded once to T */
#define NORMALIZE(T)                                                                                 \
	do {                                                                                         \
		long double n_ = sqrtl((long double)u * u + (long double)v * v + (long double)w * w);   \
		u = (T)(u / n_), v = (T)(v / n_), w = (T)(w / n_);                                    \
	} while (0)
/* inputs the type cannot hold (a direction of length 1e150 in float) are
   not measured: -1 */
#define REPRESENTABLE()                                                                              \
	do {                                                                                         \
		if (!(isfinite(a) && isfinite(b) && isfinite(c) && isfinite(u) && isfinite(v)          \
		      && isfinite(w) && isfinite(x) && isfinite(y) && isfinite(z) && isfinite(th))       \
		    || (u == 0 && v == 0 && w == 0))                                                      \
			return -1;                                                                    \
	} while (0)
#define SEEN()                                                                                       \
	(seen->a = a, seen->b = b, seen->c = c, seen->u = u, seen->v = v, seen->w = w, seen->x = x,    \
	 seen->y = y, seen->z = z, seen->theta = th)

#define WRAP_MATRIX4(ID, T, CALL, UNIT)                                                               \
	static int ID(long double out[SUBJECT_OUT], const sample_t *in, sample_t *seen)                        \
	{                                                                                             \
		ROUND_IN(T);                                                                          \
		T m[4][4];                                                                            \
		int s = 0;                                                                            \
		REPRESENTABLE();                                                                      \
		if (UNIT)                                                                             \
			NORMALIZE(T);                                                                 \
		SEEN();                                                                               \
		CALL;                                                                                 \
		for (int i = 0; i < 16; i++)                                                          \
			out[i] = m[i / 4][i % 4];                                                     \
		return s;                                                                             \
	}
#define WRAP_MATRIX3(ID, T, CALL, UNIT)                                                               \
	static int ID(long double out[SUBJECT_OUT], const sample_t *in, sample_t *seen)                        \
	{                                                                                             \
		ROUND_IN(T);                                                                          \
		T m[3][3];                                                                            \
		int s = 0;                                                                            \
		REPRESENTABLE();                                                                      \
		if (UNIT)                                                                             \
			NORMALIZE(T);                                                                 \
		SEEN();                                                                               \
		CALL;                                                                                 \
		for (int i = 0; i < 16; i++)                                                          \
			out[i] = i / 4 < 3 && i % 4 < 3 ? m[i / 4][i % 4] : i == 15;                  \
		return s;                                                                             \
	}
#define WRAP_POINT(ID, T, CALL, UNIT)                                                                 \
	static int ID(long double out[SUBJECT_OUT], const sample_t *in, sample_t *seen)                        \
	{                                                                                             \
		ROUND_IN(T);                                                                          \
		T p[3];                                                                               \
		int s = 0;                                                                            \
		REPRESENTABLE();                                                                      \
		if (UNIT)                                                                             \
			NORMALIZE(T);                                                                 \
		SEEN();                                                                               \
		CALL;                                                                                 \
		for (int i = 0; i < 3; i++)                                                           \
			out[i] = p[i];                                                                \
		return s;                                                                             \
	}

/* p, then J row by row (N columns) */
#define WRAP_JACOBIAN(ID, T, N, CALL)                                                                 \
	static int ID(long double out[SUBJECT_OUT], const sample_t *in, sample_t *seen)               \
	{                                                                                             \
		ROUND_IN(T);                                                                          \
		T p[3], J[3][N];                                                                      \
		int s = 0;                                                                            \
		REPRESENTABLE();                                                                      \
		SEEN();                                                                               \
		CALL;                                                                                 \
		for (int i = 0; i < 3; i++)                                                           \
			out[i] = p[i];                                                                \
		for (int i = 0; i < 3 * N; i++)                                                       \
			out[3 + i] = (&J[0][0])[i];                                                   \
		return s;                                                                             \
	}

/* Every function of the catalog (tests/catalog.h) whose signature the
   audit's reference computes: the matrices and points about a line or an
   axis, in every precision and style.  STATUS is the call's status, or 0
   for a function that returns none. */
#define STATUS_int(call) (call)
#define STATUS_void(call) ((call), 0)
#define IS_UNIT_general 0
#define IS_UNIT_unit 1
#define CAT_(a, b) a##b
#define CAT(a, b) CAT_(a, b)
#define ID(S, style, name) CAT(CAT(CAT(run_, style), CAT(_, name)), S)
#define SUBJECT_M4_LDA(S, T, name, style, sym, ret, form)                                                \
	WRAP_MATRIX4(ID(S, style, name), T, s = STATUS_##ret(CAT(sym, S)(m, a, b, c, u, v, w, th)), IS_UNIT_##form)
#define SUBJECT_M3_DA(S, T, name, style, sym, ret, form)                                                 \
	WRAP_MATRIX3(ID(S, style, name), T, s = STATUS_##ret(CAT(sym, S)(m, u, v, w, th)), IS_UNIT_##form)
#define SUBJECT_P3_XLDA(S, T, name, style, sym, ret, form)                                               \
	WRAP_POINT(ID(S, style, name), T, s = STATUS_##ret(CAT(sym, S)(p, x, y, z, a, b, c, u, v, w, th)), IS_UNIT_##form)
#define SUBJECT_P3_XDA(S, T, name, style, sym, ret, form)                                                \
	WRAP_POINT(ID(S, style, name), T, s = STATUS_##ret(CAT(sym, S)(p, x, y, z, u, v, w, th)), IS_UNIT_##form)
/* angles in degrees: the sample's theta in degrees, rounded to T (the
   reference then takes it in degrees: audit.c) */
#define DEG_CALL(T, CALL)                                                                                \
	th = (T)(in->theta * 57.295779513082320876798154814105170332L);                                \
	if (!isfinite(th))                                                                             \
		return -1;                                                                             \
	seen->theta = th;                                                                              \
	CALL
#define SUBJECT_M4_LDG(S, T, name, style, sym, ret, form)                                                \
	WRAP_MATRIX4(ID(S, style, name), T, DEG_CALL(T, s = STATUS_##ret(CAT(sym, S)(m, a, b, c, u, v, w, th))), \
		     IS_UNIT_##form)
#define SUBJECT_M3_DG(S, T, name, style, sym, ret, form)                                                 \
	WRAP_MATRIX3(ID(S, style, name), T, DEG_CALL(T, s = STATUS_##ret(CAT(sym, S)(m, u, v, w, th))), IS_UNIT_##form)
#define SUBJECT_P3_XLDG(S, T, name, style, sym, ret, form)                                               \
	WRAP_POINT(ID(S, style, name), T,                                                                \
		   DEG_CALL(T, s = STATUS_##ret(CAT(sym, S)(p, x, y, z, a, b, c, u, v, w, th))), IS_UNIT_##form)
#define SUBJECT_P3_XDG(S, T, name, style, sym, ret, form)                                                \
	WRAP_POINT(ID(S, style, name), T, DEG_CALL(T, s = STATUS_##ret(CAT(sym, S)(p, x, y, z, u, v, w, th))), \
		   IS_UNIT_##form)
#define SUBJECT_M4_G(S, T, name, style, sym, ret, form)
#define SUBJECT_M4_GGG(S, T, name, style, sym, ret, form)
/* the derivatives, against dual numbers in MPFR (tests/reference-dual.c) */
#define SUBJECT_J3_XLDA(S, T, name, style, sym, ret, form)                                               \
	WRAP_JACOBIAN(ID(S, style, name), T, 10, s = CAT(sym, S)(p, J, x, y, z, a, b, c, u, v, w, th))
#define SUBJECT_J3_XDA(S, T, name, style, sym, ret, form)                                                \
	WRAP_JACOBIAN(ID(S, style, name), T, 7, s = CAT(sym, S)(p, J, x, y, z, u, v, w, th))
#define SUBJECT_D4_LDA(S, T, name, style, sym, ret, form)                                                \
	WRAP_MATRIX4(ID(S, style, name), T, s = CAT(sym, S)(m, a, b, c, u, v, w, th), 0)
#define ROW_J3_XLDA(S, P, name, style, form) {#name, #style, P, OUT_JACOBIAN, 0, 1, ID(S, style, name), 0},
#define ROW_J3_XDA(S, P, name, style, form) {#name, #style, P, OUT_JACOBIAN, 0, 0, ID(S, style, name), 0},
#define ROW_D4_LDA(S, P, name, style, form) {#name, #style, P, OUT_DTHETA, 0, 1, ID(S, style, name), 0},
/* the batches, on a batch of one point: their own formulas, the same
   for every point of a batch */
#define AOS_CALL(T, S, sym, ret)                                                                         \
	const T in1[1][3] = {{x, y, z}};                                                               \
	T out1[1][3];                                                                                  \
	s = STATUS_##ret(CAT(sym, S)(out1, in1, 1, a, b, c, u, v, w, th));                             \
	for (int i = 0; i < 3; i++)                                                                    \
		p[i] = out1[0][i]
#define SOA_CALL(T, S, sym, ret)                                                                         \
	T px1[1] = {x}, py1[1] = {y}, pz1[1] = {z};                                                    \
	s = STATUS_##ret(CAT(sym, S)(px1, py1, pz1, 1, a, b, c, u, v, w, th));                         \
	p[0] = px1[0], p[1] = py1[0], p[2] = pz1[0]
#define SUBJECT_AOS_LDA(S, T, name, style, sym, ret, form)                                               \
	WRAP_POINT(ID(S, style, name), T, AOS_CALL(T, S, sym, ret), IS_UNIT_##form)
#define SUBJECT_SOA_LDA(S, T, name, style, sym, ret, form)                                               \
	WRAP_POINT(ID(S, style, name), T, SOA_CALL(T, S, sym, ret), IS_UNIT_##form)
/* the line through two points: P2 = P1 + <u,v,w> rounded to T, and the
   reference's direction P2 - P1 as the function sees it, where that
   difference is exact in long double (by two-sum; else not measured) */
#define WRAP_TWO_POINT(ID, T, CALL)                                                                   \
	static int ID(long double out[SUBJECT_OUT], const sample_t *in, sample_t *seen)               \
	{                                                                                             \
		ROUND_IN(T);                                                                          \
		T m[4][4], q[3] = {(T)(in->a + in->u), (T)(in->b + in->v), (T)(in->c + in->w)};          \
		long double dir[3];                                                                   \
		const T p[3] = {a, b, c};                                                             \
		int s = 0;                                                                            \
		REPRESENTABLE();                                                                      \
		for (int k = 0; k < 3; k++) {                                                         \
			long double x = q[k], y = -(long double)p[k], t = x + y, bb = t - x;          \
			if (!isfinite(q[k]) || (x - (t - bb)) + (y - bb) != 0)                          \
				return -1;                                                            \
			dir[k] = t;                                                                   \
		}                                                                                     \
		if (dir[0] == 0 && dir[1] == 0 && dir[2] == 0)                                        \
			return -1;                                                                    \
		SEEN();                                                                               \
		seen->u = dir[0], seen->v = dir[1], seen->w = dir[2];                                 \
		CALL;                                                                                 \
		for (int i = 0; i < 16; i++)                                                          \
			out[i] = m[i / 4][i % 4];                                                     \
		return s;                                                                             \
	}
#define SUBJECT_M4_LQA(S, T, name, style, sym, ret, form)                                                \
	WRAP_TWO_POINT(ID(S, style, name), T, s = STATUS_##ret(CAT(sym, S)(m, a, b, c, q[0], q[1], q[2], th)))
/* no reference for these */
#define SUBJECT_M4_A(S, T, name, style, sym, ret, form)
#define SUBJECT_M4_AAA(S, T, name, style, sym, ret, form)
#define SUBJECT_M4_L(S, T, name, style, sym, ret, form)
#define SUBJECT_M4_D(S, T, name, style, sym, ret, form)
#define ROW_M4_LDA(S, P, name, style, form) {#name, #style, P, OUT_MATRIX4, IS_UNIT_##form, 1, ID(S, style, name), 0},
#define ROW_M3_DA(S, P, name, style, form) {#name, #style, P, OUT_MATRIX3, IS_UNIT_##form, 0, ID(S, style, name), 0},
#define ROW_P3_XLDA(S, P, name, style, form) {#name, #style, P, OUT_POINT, IS_UNIT_##form, 1, ID(S, style, name), 0},
#define ROW_P3_XDA(S, P, name, style, form) {#name, #style, P, OUT_POINT, IS_UNIT_##form, 0, ID(S, style, name), 0},
#define ROW_M4_LDG(S, P, name, style, form) {#name, #style, P, OUT_MATRIX4, IS_UNIT_##form, 1, ID(S, style, name), 1},
#define ROW_M3_DG(S, P, name, style, form) {#name, #style, P, OUT_MATRIX3, IS_UNIT_##form, 0, ID(S, style, name), 1},
#define ROW_P3_XLDG(S, P, name, style, form) {#name, #style, P, OUT_POINT, IS_UNIT_##form, 1, ID(S, style, name), 1},
#define ROW_P3_XDG(S, P, name, style, form) {#name, #style, P, OUT_POINT, IS_UNIT_##form, 0, ID(S, style, name), 1},
#define ROW_M4_G(S, P, name, style, form)
#define ROW_M4_GGG(S, P, name, style, form)
#define ROW_M4_LQA(S, P, name, style, form) {#name, #style, P, OUT_MATRIX4, 0, 1, ID(S, style, name), 0},
#define ROW_AOS_LDA(S, P, name, style, form) {#name, #style, P, OUT_POINT, IS_UNIT_##form, 1, ID(S, style, name), 0},
#define ROW_SOA_LDA(S, P, name, style, form) {#name, #style, P, OUT_POINT, IS_UNIT_##form, 1, ID(S, style, name), 0},
#define ROW_M4_A(S, P, name, style, form)
#define ROW_M4_AAA(S, P, name, style, form)
#define ROW_M4_L(S, P, name, style, form)
#define ROW_M4_D(S, P, name, style, form)

#define WRAP_D(name, style, sym, sig, ret, form) SUBJECT_##sig(, double, name, style, sym, ret, form)
#define WRAP_F(name, style, sym, sig, ret, form) SUBJECT_##sig(f, float, name, style, sym, ret, form)
#define WRAP_L(name, style, sym, sig, ret, form) SUBJECT_##sig(l, long double, name, style, sym, ret, form)
AXISROT_CATALOG(WRAP_D)
AXISROT_CATALOG(WRAP_F)
AXISROT_CATALOG(WRAP_L)

#define ROW_D(name, style, sym, sig, ret, form) ROW_##sig(, 0, name, style, form)
#define ROW_F(name, style, sym, sig, ret, form) ROW_##sig(f, 1, name, style, form)
#define ROW_L(name, style, sym, sig, ret, form) ROW_##sig(l, 2, name, style, form)

const subject_t subjects[] = {
	AXISROT_CATALOG(ROW_D) AXISROT_CATALOG(ROW_F) AXISROT_CATALOG(ROW_L)
	{"peer: Eigen 3.4, Translation * AngleAxis * Translation", "peer", 0, OUT_MATRIX4, 1, 1, run_eigen, 0},
	{"peer: GLM 0.9.9, translate * rotate * translate", "peer", 0, OUT_MATRIX4, 1, 1, run_glm, 0},
	{"peer (hand-written): seven step matrices, numerically", "peer", 0, OUT_MATRIX4, 0, 1, run_product, 0},
	{"peer (hand-written): Rodrigues, p - R p (Gohlke)", "peer", 0, OUT_MATRIX4, 1, 1, run_gohlke, 0},
	{"peer: cglm 0.8, glm_rotate_atm", "peer", 1, OUT_MATRIX4, 1, 1, peer_cglm, 0},
	{"peer: Eigen 3.4, float", "peer", 1, OUT_MATRIX4, 1, 1, run_eigen_f, 0},
	{"peer: GLM 0.9.9, float", "peer", 1, OUT_MATRIX4, 1, 1, run_glm_f, 0},
};
const int nsubjects = sizeof subjects / sizeof subjects[0];
