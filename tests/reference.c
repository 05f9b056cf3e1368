/* SPDX-License-Identifier: MIT */
/* reference -- the article's algorithm done step by step in MPFR */
#include "reference.h"

#include <math.h>
#include <mpfr.h>

typedef mpfr_t mat_t[4][4];

static void mat_init(mat_t m)
{
	for (int i = 0; i < 4; i++)
		for (int j = 0; j < 4; j++)
			mpfr_init2(m[i][j], REF_PREC);
}

static void mat_clear(mat_t m)
{
	for (int i = 0; i < 4; i++)
		for (int j = 0; j < 4; j++)
			mpfr_clear(m[i][j]);
}

static void mat_identity(mat_t m)
{
	for (int i = 0; i < 4; i++)
		for (int j = 0; j < 4; j++)
			mpfr_set_ui(m[i][j], i == j, MPFR_RNDN);
}

static void mat_set_ld(mat_t m, ldmat_t x, int n)
{
	mat_identity(m);
	for (int i = 0; i < n; i++)
		for (int j = 0; j < n; j++)
			mpfr_set_ld(m[i][j], x[i][j], MPFR_RNDN);
}

/* r = x * r */
static void mat_lmul(mat_t r, mat_t x)
{
	mat_t t;
	mpfr_t p;
	mat_init(t);
	mpfr_init2(p, REF_PREC);
	for (int i = 0; i < 4; i++)
		for (int j = 0; j < 4; j++) {
			mpfr_set_ui(t[i][j], 0, MPFR_RNDN);
			for (int k = 0; k < 4; k++) {
				mpfr_mul(p, x[i][k], r[k][j], MPFR_RNDN);
				mpfr_add(t[i][j], t[i][j], p, MPFR_RNDN);
			}
		}
	for (int i = 0; i < 4; i++)
		for (int j = 0; j < 4; j++)
			mpfr_set(r[i][j], t[i][j], MPFR_RNDN);
	mpfr_clear(p);
	mat_clear(t);
}

/* the inverse of a rotation (3x3 block) is its transpose */
static void mat_transpose3(mat_t r, mat_t x)
{
	for (int i = 0; i < 4; i++)
		for (int j = 0; j < 4; j++)
			mpfr_set(r[i][j], (i < 3 && j < 3) ? x[j][i] : x[i][j], MPFR_RNDN);
}

static void get_tail(long double *exact, long double *tail, long double *rounded, int bits, mpfr_srcptr x)
{
	mpfr_t r;
	*exact = mpfr_get_ld(x, MPFR_RNDN);
	if (tail) {
		mpfr_init2(r, REF_PREC);
		mpfr_set_ld(r, *exact, MPFR_RNDN);
		mpfr_sub(r, x, r, MPFR_RNDN);
		*tail = mpfr_get_ld(r, MPFR_RNDN);
		mpfr_clear(r);
	}
	mpfr_init2(r, bits);
	mpfr_set(r, x, MPFR_RNDN);
	*rounded = mpfr_get_ld(r, MPFR_RNDN);
	mpfr_clear(r);
}

static void mat_get(ldmat_t exact, ldmat_t tail, ldmat_t rounded, int bits, mat_t m)
{
	for (int i = 0; i < 4; i++)
		for (int j = 0; j < 4; j++)
			get_tail(&exact[i][j], tail ? &tail[i][j] : NULL, &rounded[i][j], bits, m[i][j]);
}

/* Angles in degrees (ref_angles_in_degrees), per thread */
static _Thread_local int in_degrees;

void ref_angles_in_degrees(int on)
{
	in_degrees = on;
}

/* sin and cos of t, radians or degrees (MPFR's sinu and cosu with u =
   360 take the degrees exactly, however large) */
static void sin_cos_of(mpfr_ptr s, mpfr_ptr c, mpfr_srcptr t)
{
	if (in_degrees) {
		mpfr_sinu(s, t, 360, MPFR_RNDN);
		mpfr_cosu(c, t, 360, MPFR_RNDN);
	} else {
		mpfr_sin_cos(s, c, t, MPFR_RNDN);
	}
}

/* R_x (axis 0), R_y, R_z as the article writes them */
static void elementary(mat_t m, int axis, mpfr_srcptr t)
{
	mpfr_t s, c;
	int i = (axis + 1) % 3, j = (axis + 2) % 3;
	mpfr_inits2(REF_PREC, s, c, (mpfr_ptr)0);
	sin_cos_of(s, c, t);
	mat_identity(m);
	mpfr_set(m[i][i], c, MPFR_RNDN);
	mpfr_set(m[j][j], c, MPFR_RNDN);
	mpfr_set(m[j][i], s, MPFR_RNDN);
	mpfr_neg(m[i][j], s, MPFR_RNDN);
	mpfr_clears(s, c, (mpfr_ptr)0);
}

/* T_xz and T_z of the article (section 4), from r = sqrt(u^2+v^2) and
   l = sqrt(L).  Where u = v = 0 the axis is already on the z axis and T_xz
   is undefined (0/0): its limit along any path is some rotation about z,
   and since R_z(theta) commutes with every rotation about z, every choice
   gives the same final product; the identity is taken. */
static void steps(mat_t txz, mat_t tz, mpfr_srcptr u, mpfr_srcptr v, mpfr_srcptr w)
{
	mpfr_t r, l, t;
	mpfr_inits2(REF_PREC, r, l, t, (mpfr_ptr)0);
	mpfr_mul(r, u, u, MPFR_RNDN);
	mpfr_fma(r, v, v, r, MPFR_RNDN);
	mpfr_fma(l, w, w, r, MPFR_RNDN);
	mpfr_sqrt(r, r, MPFR_RNDN);
	mpfr_sqrt(l, l, MPFR_RNDN);
	mat_identity(txz);
	if (!mpfr_zero_p(r)) {
		mpfr_div(txz[0][0], u, r, MPFR_RNDN);
		mpfr_div(txz[0][1], v, r, MPFR_RNDN);
		mpfr_div(t, v, r, MPFR_RNDN);
		mpfr_neg(txz[1][0], t, MPFR_RNDN);
		mpfr_div(txz[1][1], u, r, MPFR_RNDN);
	}
	mat_identity(tz);
	mpfr_div(tz[0][0], w, l, MPFR_RNDN);
	mpfr_div(t, r, l, MPFR_RNDN);
	mpfr_neg(tz[0][2], t, MPFR_RNDN);
	mpfr_set(tz[2][0], t, MPFR_RNDN);
	mpfr_div(tz[2][2], w, l, MPFR_RNDN);
	mpfr_clears(r, l, t, (mpfr_ptr)0);
}

/* acc = the seven steps, applied right to left */
static void product(mat_t acc, long double a, long double b, long double c,
		    long double u, long double v, long double w, long double theta)
{
	mat_t tp1, txz, tz, rz, inv;
	mpfr_t U, V, W, t;
	mat_init(tp1); mat_init(txz); mat_init(tz); mat_init(rz); mat_init(inv);
	mpfr_inits2(REF_PREC, U, V, W, t, (mpfr_ptr)0);
	mpfr_set_ld(U, u, MPFR_RNDN);
	mpfr_set_ld(V, v, MPFR_RNDN);
	mpfr_set_ld(W, w, MPFR_RNDN);
	/* (1) T_P1 takes P1 to the origin */
	mat_identity(tp1);
	mpfr_set_ld(tp1[0][3], -a, MPFR_RNDN);
	mpfr_set_ld(tp1[1][3], -b, MPFR_RNDN);
	mpfr_set_ld(tp1[2][3], -c, MPFR_RNDN);
	/* (2) T_xz, (3) T_z */
	steps(txz, tz, U, V, W);
	/* (4) R_z(theta) */
	mpfr_set_ld(t, theta, MPFR_RNDN);
	elementary(rz, 2, t);
	mat_identity(acc);
	mat_lmul(acc, tp1);
	mat_lmul(acc, txz);
	mat_lmul(acc, tz);
	mat_lmul(acc, rz);
	/* (5) T_z^-1, (6) T_xz^-1, (7) T_P1^-1 */
	mat_transpose3(inv, tz);
	mat_lmul(acc, inv);
	mat_transpose3(inv, txz);
	mat_lmul(acc, inv);
	for (int i = 0; i < 3; i++)
		mpfr_neg(tp1[i][3], tp1[i][3], MPFR_RNDN);
	mat_lmul(acc, tp1);
	mpfr_clears(U, V, W, t, (mpfr_ptr)0);
	mat_clear(tp1); mat_clear(txz); mat_clear(tz); mat_clear(rz); mat_clear(inv);
}

void ref_line_tail(ldmat_t exact, ldmat_t tail, ldmat_t rounded, int bits, long double a, long double b,
		   long double c, long double u, long double v, long double w, long double theta)
{
	mat_t acc;
	mat_init(acc);
	product(acc, a, b, c, u, v, w, theta);
	mat_get(exact, tail, rounded, bits, acc);
	mat_clear(acc);
}

void ref_line(ldmat_t exact, ldmat_t rounded, int bits, long double a, long double b,
	      long double c, long double u, long double v, long double w, long double theta)
{
	ref_line_tail(exact, NULL, rounded, bits, a, b, c, u, v, w, theta);
}

void ref_point(long double exact[3], long double rounded[3], int bits,
	       long double x, long double y, long double z, long double a, long double b,
	       long double c, long double u, long double v, long double w, long double theta)
{
	ref_point_tail(exact, NULL, rounded, bits, x, y, z, a, b, c, u, v, w, theta);
}

void ref_point_tail(long double exact[3], long double tail[3], long double rounded[3], int bits,
		    long double x, long double y, long double z, long double a, long double b,
		    long double c, long double u, long double v, long double w, long double theta)
{
	mat_t acc;
	mpfr_t s, q[3];
	const long double in[3] = {x, y, z};
	mat_init(acc);
	mpfr_inits2(REF_PREC, s, q[0], q[1], q[2], (mpfr_ptr)0);
	product(acc, a, b, c, u, v, w, theta);
	for (int j = 0; j < 3; j++)
		mpfr_set_ld(q[j], in[j], MPFR_RNDN);
	for (int i = 0; i < 3; i++) {
		mpfr_set(s, acc[i][3], MPFR_RNDN);
		for (int j = 0; j < 3; j++)
			mpfr_fma(s, acc[i][j], q[j], s, MPFR_RNDN);
		get_tail(&exact[i], tail ? &tail[i] : NULL, &rounded[i], bits, s);
	}
	mpfr_clears(s, q[0], q[1], q[2], (mpfr_ptr)0);
	mat_clear(acc);
}

void ref_unit_formula(ldmat_t out, long double u, long double v, long double w, long double theta)
{
	mpfr_t d[3], s, c, k, t;
	mpfr_inits2(REF_PREC, d[0], d[1], d[2], s, c, k, t, (mpfr_ptr)0);
	mpfr_set_ld(d[0], u, MPFR_RNDN);
	mpfr_set_ld(d[1], v, MPFR_RNDN);
	mpfr_set_ld(d[2], w, MPFR_RNDN);
	mpfr_set_ld(t, theta, MPFR_RNDN);
	sin_cos_of(s, c, t);
	mpfr_ui_sub(k, 1, c, MPFR_RNDN);
	for (int i = 0; i < 3; i++)
		for (int j = 0; j < 3; j++) {
			/* (1 - cos) d_i d_j + cos delta_ij + sin [d]x_ij */
			mpfr_mul(t, d[i], d[j], MPFR_RNDN);
			mpfr_mul(t, t, k, MPFR_RNDN);
			if (i == j)
				mpfr_add(t, t, c, MPFR_RNDN);
			else {
				int m = 3 - i - j, sign = (j == (i + 1) % 3) ? -1 : 1;
				mpfr_t e;
				mpfr_init2(e, REF_PREC);
				mpfr_mul(e, s, d[m], MPFR_RNDN);
				if (sign < 0)
					mpfr_sub(t, t, e, MPFR_RNDN);
				else
					mpfr_add(t, t, e, MPFR_RNDN);
				mpfr_clear(e);
			}
			out[i][j] = mpfr_get_ld(t, MPFR_RNDN);
		}
	mpfr_clears(d[0], d[1], d[2], s, c, k, t, (mpfr_ptr)0);
}

void ref_elementary(ldmat_t exact, ldmat_t rounded, int bits, int axis, long double angle)
{
	mat_t m;
	mpfr_t t;
	mat_init(m);
	mpfr_init2(t, REF_PREC);
	mpfr_set_ld(t, angle, MPFR_RNDN);
	elementary(m, axis, t);
	mat_get(exact, NULL, rounded, bits, m);
	mpfr_clear(t);
	mat_clear(m);
}

void ref_composed(ldmat_t exact, ldmat_t rounded, int bits, int xyz, long double alpha,
		  long double beta, long double gamma)
{
	const long double angle[3] = {alpha, beta, gamma};
	mat_t acc, r;
	mpfr_t t;
	mat_init(acc);
	mat_init(r);
	mpfr_init2(t, REF_PREC);
	mat_identity(acc);
	/* x, then y, then z: R_x is applied first (rightmost) */
	for (int k = 0; k < 3; k++) {
		int axis = xyz ? k : 2 - k;
		mpfr_set_ld(t, angle[axis], MPFR_RNDN);
		elementary(r, axis, t);
		mat_lmul(acc, r);
	}
	mat_get(exact, NULL, rounded, bits, acc);
	mpfr_clear(t);
	mat_clear(r);
	mat_clear(acc);
}

static void step_matrix(ldmat_t exact, ldmat_t rounded, int bits, int z, long double u,
			long double v, long double w)
{
	mat_t txz, tz;
	mpfr_t U, V, W;
	mat_init(txz);
	mat_init(tz);
	mpfr_inits2(REF_PREC, U, V, W, (mpfr_ptr)0);
	mpfr_set_ld(U, u, MPFR_RNDN);
	mpfr_set_ld(V, v, MPFR_RNDN);
	mpfr_set_ld(W, w, MPFR_RNDN);
	steps(txz, tz, U, V, W);
	mat_get(exact, NULL, rounded, bits, z ? tz : txz);
	mpfr_clears(U, V, W, (mpfr_ptr)0);
	mat_clear(txz);
	mat_clear(tz);
}

void ref_t_xz(ldmat_t exact, ldmat_t rounded, int bits, long double u, long double v, long double w)
{
	step_matrix(exact, rounded, bits, 0, u, v, w);
}

void ref_t_z(ldmat_t exact, ldmat_t rounded, int bits, long double u, long double v, long double w)
{
	step_matrix(exact, rounded, bits, 1, u, v, w);
}

void mp_matmul(ldmat_t out, ldmat_t a, ldmat_t b, int n)
{
	mat_t x, y;
	mat_init(x);
	mat_init(y);
	mat_set_ld(x, a, n);
	mat_set_ld(y, b, n);
	mat_lmul(y, x);
	for (int i = 0; i < 4; i++)
		for (int j = 0; j < 4; j++)
			out[i][j] = mpfr_get_ld(y[i][j], MPFR_RNDN);
	mat_clear(x);
	mat_clear(y);
}

void mp_apply(long double out[3], ldmat_t m, int n, long double x, long double y, long double z)
{
	const long double p[3] = {x, y, z};
	mpfr_t s, t;
	mpfr_inits2(REF_PREC, s, t, (mpfr_ptr)0);
	for (int i = 0; i < 3; i++) {
		mpfr_set_ld(s, n == 4 ? m[i][3] : 0, MPFR_RNDN);
		for (int j = 0; j < 3; j++) {
			mpfr_t q;
			mpfr_set_ld(t, m[i][j], MPFR_RNDN);
			mpfr_init2(q, REF_PREC);
			mpfr_set_ld(q, p[j], MPFR_RNDN);
			mpfr_fma(s, t, q, s, MPFR_RNDN);
			mpfr_clear(q);
		}
		out[i] = mpfr_get_ld(s, MPFR_RNDN);
	}
	mpfr_clears(s, t, (mpfr_ptr)0);
}

long double mp_orth_defect(ldmat_t r)
{
	mpfr_t s, t, a, b;
	long double worst = 0;
	mpfr_inits2(REF_PREC, s, t, a, b, (mpfr_ptr)0);
	for (int i = 0; i < 3; i++)
		for (int j = 0; j < 3; j++) {
			mpfr_set_si(s, -(i == j), MPFR_RNDN);
			for (int k = 0; k < 3; k++) {
				mpfr_set_ld(a, r[i][k], MPFR_RNDN);
				mpfr_set_ld(b, r[j][k], MPFR_RNDN);
				mpfr_fma(s, a, b, s, MPFR_RNDN);
			}
			mpfr_abs(s, s, MPFR_RNDN);
			if (mpfr_get_ld(s, MPFR_RNDN) > worst)
				worst = mpfr_get_ld(s, MPFR_RNDN);
		}
	mpfr_clears(s, t, a, b, (mpfr_ptr)0);
	return worst;
}

long double mp_det_defect(ldmat_t r)
{
	mat_t m;
	mpfr_t d, t, x;
	long double out;
	mat_init(m);
	mpfr_inits2(REF_PREC, d, t, x, (mpfr_ptr)0);
	mat_set_ld(m, r, 3);
	mpfr_set_si(d, -1, MPFR_RNDN);
	for (int i = 0; i < 3; i++) {
		/* m0i * (m1j m2k - m1k m2j), (i, j, k) cyclic */
		int j = (i + 1) % 3, k = (i + 2) % 3;
		mpfr_mul(t, m[1][j], m[2][k], MPFR_RNDN);
		mpfr_mul(x, m[1][k], m[2][j], MPFR_RNDN);
		mpfr_sub(t, t, x, MPFR_RNDN);
		mpfr_fma(d, m[0][i], t, d, MPFR_RNDN);
	}
	out = fabsl(mpfr_get_ld(d, MPFR_RNDN));
	mpfr_clears(d, t, x, (mpfr_ptr)0);
	mat_clear(m);
	return out;
}

int mp_is_difference(long double r, long double d, long double a)
{
	mpfr_t x, y;
	int same;
	mpfr_inits2(REF_PREC, x, y, (mpfr_ptr)0);
	mpfr_set_ld(x, d, MPFR_RNDN);
	mpfr_set_ld(y, a, MPFR_RNDN);
	mpfr_sub(x, x, y, MPFR_RNDN);
	mpfr_set_ld(y, r, MPFR_RNDN);
	same = mpfr_equal_p(x, y);
	mpfr_clears(x, y, (mpfr_ptr)0);
	return same;
}
