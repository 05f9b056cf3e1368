/* subjects -- the functions the audit measures, behind one convention */
#include "subjects.h"

#include <cglm/cglm.h>
#include <math.h>

#include "axisrot.h"

/* The peers, as those projects write them (here, not exported). */

/* GLM glm::rotate / Eigen AngleAxis: t = 1 - cos theta on the outer product
   of the unit axis, cos theta on the diagonal, sin theta times the axis off
   it; about a point as GLM users write it: translate(p) R translate(-p),
   multiplied out in floating point. */
static void glm_rotation(double r[3][3], double u, double v, double w, double theta)
{
	double c = cos(theta), s = sin(theta), t = 1 - c;
	r[0][0] = t * u * u + c, r[0][1] = t * u * v - s * w, r[0][2] = t * u * w + s * v;
	r[1][0] = t * u * v + s * w, r[1][1] = t * v * v + c, r[1][2] = t * v * w - s * u;
	r[2][0] = t * u * w - s * v, r[2][1] = t * v * w + s * u, r[2][2] = t * w * w + c;
}

static void mul4(double o[4][4], double x[4][4], double y[4][4])
{
	double t[4][4];
	for (int i = 0; i < 4; i++)
		for (int j = 0; j < 4; j++)
			t[i][j] = x[i][0] * y[0][j] + x[i][1] * y[1][j] + x[i][2] * y[2][j] + x[i][3] * y[3][j];
	for (int i = 0; i < 4; i++)
		for (int j = 0; j < 4; j++)
			o[i][j] = t[i][j];
}

static void normalize_d(double *u, double *v, double *w)
{
	double n = sqrt(*u * *u + *v * *v + *w * *w);
	*u /= n, *v /= n, *w /= n;
}

static int peer_glm(long double out[16], const sample_t *in, sample_t *seen)
{
	double u = (double)in->u, v = (double)in->v, w = (double)in->w, r[3][3];
	double a = (double)in->a, b = (double)in->b, c = (double)in->c;
	double tp[4][4] = {{1, 0, 0, a}, {0, 1, 0, b}, {0, 0, 1, c}, {0, 0, 0, 1}};
	double tm[4][4] = {{1, 0, 0, -a}, {0, 1, 0, -b}, {0, 0, 1, -c}, {0, 0, 0, 1}};
	double m[4][4] = {{0}};
	normalize_d(&u, &v, &w);
	glm_rotation(r, u, v, w, (double)in->theta);
	for (int i = 0; i < 3; i++)
		for (int j = 0; j < 3; j++)
			m[i][j] = r[i][j];
	m[3][3] = 1;
	mul4(m, tp, m);
	mul4(m, m, tm);
	for (int i = 0; i < 16; i++)
		out[i] = m[i / 4][i % 4];
	*seen = *in;
	seen->a = a, seen->b = b, seen->c = c, seen->u = u, seen->v = v, seen->w = w;
	seen->theta = (double)in->theta;
	return 0;
}

/* Gohlke's transformations.py rotation_matrix(angle, direction, point): R
   about the origin, translation p - R p. */
static int peer_gohlke(long double out[16], const sample_t *in, sample_t *seen)
{
	double u = (double)in->u, v = (double)in->v, w = (double)in->w, r[3][3];
	double p[3] = {(double)in->a, (double)in->b, (double)in->c};
	normalize_d(&u, &v, &w);
	glm_rotation(r, u, v, w, (double)in->theta);
	for (int i = 0; i < 3; i++) {
		for (int j = 0; j < 3; j++)
			out[i * 4 + j] = r[i][j];
		out[i * 4 + 3] = p[i] - (r[i][0] * p[0] + r[i][1] * p[1] + r[i][2] * p[2]);
		out[12 + i] = 0;
	}
	out[15] = 1;
	*seen = *in;
	seen->a = p[0], seen->b = p[1], seen->c = p[2], seen->u = u, seen->v = v, seen->w = w;
	seen->theta = (double)in->theta;
	return 0;
}

/* The article's algorithm in floating point: the seven step matrices,
   multiplied; undefined (0/0) where u = v = 0. */
static int peer_product(long double out[16], const sample_t *in, sample_t *seen)
{
	double u = (double)in->u, v = (double)in->v, w = (double)in->w;
	double a = (double)in->a, b = (double)in->b, c = (double)in->c, th = (double)in->theta;
	double r = sqrt(u * u + v * v), l = sqrt(u * u + v * v + w * w), cs = cos(th), sn = sin(th);
	double tp1[4][4] = {{1, 0, 0, -a}, {0, 1, 0, -b}, {0, 0, 1, -c}, {0, 0, 0, 1}};
	double tp1i[4][4] = {{1, 0, 0, a}, {0, 1, 0, b}, {0, 0, 1, c}, {0, 0, 0, 1}};
	double txz[4][4] = {{u / r, v / r, 0, 0}, {-v / r, u / r, 0, 0}, {0, 0, 1, 0}, {0, 0, 0, 1}};
	double txzi[4][4] = {{u / r, -v / r, 0, 0}, {v / r, u / r, 0, 0}, {0, 0, 1, 0}, {0, 0, 0, 1}};
	double tz[4][4] = {{w / l, 0, -r / l, 0}, {0, 1, 0, 0}, {r / l, 0, w / l, 0}, {0, 0, 0, 1}};
	double tzi[4][4] = {{w / l, 0, r / l, 0}, {0, 1, 0, 0}, {-r / l, 0, w / l, 0}, {0, 0, 0, 1}};
	double rz[4][4] = {{cs, -sn, 0, 0}, {sn, cs, 0, 0}, {0, 0, 1, 0}, {0, 0, 0, 1}}, m[4][4];
	mul4(m, txz, tp1);
	mul4(m, tz, m);
	mul4(m, rz, m);
	mul4(m, tzi, m);
	mul4(m, txzi, m);
	mul4(m, tp1i, m);
	for (int i = 0; i < 16; i++)
		out[i] = m[i / 4][i % 4];
	*seen = *in;
	seen->a = a, seen->b = b, seen->c = c, seen->u = u, seen->v = v, seen->w = w, seen->theta = th;
	return 0;
}

/* cglm's glm_rotate_atm, in float (cglm's mat4 is column-major). */
static int peer_cglm(long double out[16], const sample_t *in, sample_t *seen)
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
	static int ID(long double out[16], const sample_t *in, sample_t *seen)                        \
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
	static int ID(long double out[16], const sample_t *in, sample_t *seen)                        \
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
	static int ID(long double out[16], const sample_t *in, sample_t *seen)                        \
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

#define PRECISION(S, T)                                                                                               \
	WRAP_MATRIX4(lm##S, T, s = axisrot_line_matrix##S(m, a, b, c, u, v, w, th), 0)                                \
	WRAP_MATRIX4(plm##S, T, s = axisrot_paper_line_matrix##S(m, a, b, c, u, v, w, th), 0)                         \
	WRAP_MATRIX4(lmu##S, T, axisrot_line_matrix_unit##S(m, a, b, c, u, v, w, th), 1)                              \
	WRAP_MATRIX4(plmu##S, T, axisrot_paper_line_matrix_unit##S(m, a, b, c, u, v, w, th), 1)                       \
	WRAP_MATRIX3(am##S, T, s = axisrot_axis_matrix##S(m, u, v, w, th), 0)                                         \
	WRAP_MATRIX3(pam##S, T, s = axisrot_paper_axis_matrix##S(m, u, v, w, th), 0)                                  \
	WRAP_MATRIX3(amu##S, T, axisrot_axis_matrix_unit##S(m, u, v, w, th), 1)                                       \
	WRAP_MATRIX3(pamu##S, T, axisrot_paper_axis_matrix_unit##S(m, u, v, w, th), 1)                                \
	WRAP_POINT(lp##S, T, s = axisrot_line_point##S(p, x, y, z, a, b, c, u, v, w, th), 0)                          \
	WRAP_POINT(plp##S, T, s = axisrot_paper_line_point##S(p, x, y, z, a, b, c, u, v, w, th), 0)                   \
	WRAP_POINT(lpu##S, T, axisrot_line_point_unit##S(p, x, y, z, a, b, c, u, v, w, th), 1)                        \
	WRAP_POINT(plpu##S, T, axisrot_paper_line_point_unit##S(p, x, y, z, a, b, c, u, v, w, th), 1)                 \
	WRAP_POINT(ap##S, T, s = axisrot_axis_point##S(p, x, y, z, u, v, w, th), 0)                                   \
	WRAP_POINT(pap##S, T, s = axisrot_paper_axis_point##S(p, x, y, z, u, v, w, th), 0)                            \
	WRAP_POINT(apu##S, T, axisrot_axis_point_unit##S(p, x, y, z, u, v, w, th), 1)                                 \
	WRAP_POINT(papu##S, T, axisrot_paper_axis_point_unit##S(p, x, y, z, u, v, w, th), 1)

PRECISION(, double)
PRECISION(f, float)
PRECISION(l, long double)

#define ROWS(S, P)                                                                             \
	{"line_matrix", "accurate", P, OUT_MATRIX4, 0, 1, lm##S},                              \
	{"line_matrix", "paper", P, OUT_MATRIX4, 0, 1, plm##S},                                \
	{"line_matrix_unit", "accurate", P, OUT_MATRIX4, 1, 1, lmu##S},                        \
	{"line_matrix_unit", "paper", P, OUT_MATRIX4, 1, 1, plmu##S},                          \
	{"axis_matrix", "accurate", P, OUT_MATRIX3, 0, 0, am##S},                              \
	{"axis_matrix", "paper", P, OUT_MATRIX3, 0, 0, pam##S},                                \
	{"axis_matrix_unit", "accurate", P, OUT_MATRIX3, 1, 0, amu##S},                        \
	{"axis_matrix_unit", "paper", P, OUT_MATRIX3, 1, 0, pamu##S},                          \
	{"line_point", "accurate", P, OUT_POINT, 0, 1, lp##S},                                 \
	{"line_point", "paper", P, OUT_POINT, 0, 1, plp##S},                                   \
	{"line_point_unit", "accurate", P, OUT_POINT, 1, 1, lpu##S},                           \
	{"line_point_unit", "paper", P, OUT_POINT, 1, 1, plpu##S},                             \
	{"axis_point", "accurate", P, OUT_POINT, 0, 0, ap##S},                                 \
	{"axis_point", "paper", P, OUT_POINT, 0, 0, pap##S},                                   \
	{"axis_point_unit", "accurate", P, OUT_POINT, 1, 0, apu##S},                           \
	{"axis_point_unit", "paper", P, OUT_POINT, 1, 0, papu##S}

const subject_t subjects[] = {
	ROWS(, 0), ROWS(f, 1), ROWS(l, 2),
	{"peer: seven step matrices, numerically", "peer", 0, OUT_MATRIX4, 0, 1, peer_product},
	{"peer: Rodrigues, T(p) R T(-p) (GLM, Eigen)", "peer", 0, OUT_MATRIX4, 1, 1, peer_glm},
	{"peer: Rodrigues, p - R p (Gohlke)", "peer", 0, OUT_MATRIX4, 1, 1, peer_gohlke},
	{"peer: cglm glm_rotate_atm", "peer", 1, OUT_MATRIX4, 1, 1, peer_cglm},
};
const int nsubjects = sizeof subjects / sizeof subjects[0];
