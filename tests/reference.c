/* reference -- the article's algorithm done step by step in MPFR */
#include "reference.h"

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

static void mat_transpose3(mat_t r, mat_t x)
{
	for (int i = 0; i < 4; i++)
		for (int j = 0; j < 4; j++)
			mpfr_set(r[i][j], (i < 3 && j < 3) ? x[j][i] : x[i][j], MPFR_RNDN);
}

/* acc = the product, in MPFR */
static void product(mat_t acc, long double a, long double b, long double c,
		    long double u, long double v, long double w, long double theta)
{
	mat_t tp1, txz, tz, rz, inv;
	mpfr_t U, V, W, r, l, t, cs, sn;
	mat_init(tp1); mat_init(txz); mat_init(tz); mat_init(rz); mat_init(inv);
	mpfr_inits2(REF_PREC, U, V, W, r, l, t, cs, sn, (mpfr_ptr)0);
	mpfr_set_ld(U, u, MPFR_RNDN);
	mpfr_set_ld(V, v, MPFR_RNDN);
	mpfr_set_ld(W, w, MPFR_RNDN);
	/* r = sqrt(u^2 + v^2), l = sqrt(L) */
	mpfr_hypot(r, U, V, MPFR_RNDN);
	mpfr_hypot(l, r, W, MPFR_RNDN);

	/* step 1: T_P1 */
	mat_identity(tp1);
	mpfr_set_ld(tp1[0][3], -a, MPFR_RNDN);
	mpfr_set_ld(tp1[1][3], -b, MPFR_RNDN);
	mpfr_set_ld(tp1[2][3], -c, MPFR_RNDN);
	/* step 2: T_xz.  Where u = v = 0 the axis is already in the xz plane
	   (on the z axis) and T_xz is undefined: its limit along any path
	   is a rotation about z, and every one of them gives the same final
	   product; the identity is taken. */
	mat_identity(txz);
	if (!mpfr_zero_p(r)) {
		mpfr_div(txz[0][0], U, r, MPFR_RNDN);
		mpfr_div(txz[0][1], V, r, MPFR_RNDN);
		mpfr_div(txz[1][0], V, r, MPFR_RNDN);
		mpfr_neg(txz[1][0], txz[1][0], MPFR_RNDN);
		mpfr_div(txz[1][1], U, r, MPFR_RNDN);
	}
	/* step 3: T_z */
	mat_identity(tz);
	mpfr_div(tz[0][0], W, l, MPFR_RNDN);
	mpfr_div(tz[0][2], r, l, MPFR_RNDN);
	mpfr_neg(tz[0][2], tz[0][2], MPFR_RNDN);
	mpfr_div(tz[2][0], r, l, MPFR_RNDN);
	mpfr_div(tz[2][2], W, l, MPFR_RNDN);
	/* step 4: R_z(theta) */
	mat_identity(rz);
	mpfr_set_ld(t, theta, MPFR_RNDN);
	mpfr_sin_cos(sn, cs, t, MPFR_RNDN);
	mpfr_set(rz[0][0], cs, MPFR_RNDN);
	mpfr_neg(rz[0][1], sn, MPFR_RNDN);
	mpfr_set(rz[1][0], sn, MPFR_RNDN);
	mpfr_set(rz[1][1], cs, MPFR_RNDN);

	mat_identity(acc);
	mat_lmul(acc, tp1);
	mat_lmul(acc, txz);
	mat_lmul(acc, tz);
	mat_lmul(acc, rz);
	/* steps 5 to 7: the inverses, in reverse order (rotations: transposes) */
	mat_transpose3(inv, tz);
	mat_lmul(acc, inv);
	mat_transpose3(inv, txz);
	mat_lmul(acc, inv);
	mpfr_neg(tp1[0][3], tp1[0][3], MPFR_RNDN);
	mpfr_neg(tp1[1][3], tp1[1][3], MPFR_RNDN);
	mpfr_neg(tp1[2][3], tp1[2][3], MPFR_RNDN);
	mat_lmul(acc, tp1);
	mpfr_clears(U, V, W, r, l, t, cs, sn, (mpfr_ptr)0);
	mat_clear(tp1); mat_clear(txz); mat_clear(tz); mat_clear(rz); mat_clear(inv);
}

void ref_line_matrix(long double m[4][4], long double a, long double b, long double c,
		     long double u, long double v, long double w, long double theta)
{
	mat_t acc;
	mat_init(acc);
	product(acc, a, b, c, u, v, w, theta);
	for (int i = 0; i < 4; i++)
		for (int j = 0; j < 4; j++)
			m[i][j] = mpfr_get_ld(acc[i][j], MPFR_RNDN);
	mat_clear(acc);
}

void ref_line_point(long double p[3], long double x, long double y, long double z,
		    long double a, long double b, long double c,
		    long double u, long double v, long double w, long double theta)
{
	mat_t acc;
	mpfr_t s, t, q[3];
	const long double in[3] = {x, y, z};
	mat_init(acc);
	mpfr_inits2(REF_PREC, s, t, q[0], q[1], q[2], (mpfr_ptr)0);
	product(acc, a, b, c, u, v, w, theta);
	for (int j = 0; j < 3; j++)
		mpfr_set_ld(q[j], in[j], MPFR_RNDN);
	for (int i = 0; i < 3; i++) {
		mpfr_set(s, acc[i][3], MPFR_RNDN);
		for (int j = 0; j < 3; j++) {
			mpfr_mul(t, acc[i][j], q[j], MPFR_RNDN);
			mpfr_add(s, s, t, MPFR_RNDN);
		}
		p[i] = mpfr_get_ld(s, MPFR_RNDN);
	}
	mpfr_clears(s, t, q[0], q[1], q[2], (mpfr_ptr)0);
	mat_clear(acc);
}
