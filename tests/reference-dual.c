/* SPDX-License-Identifier: MIT */
/* reference-dual -- the derivatives of the article's seven steps, by
   forward-mode dual numbers in MPFR: each step computed on value +
   derivative pairs, one input at a time.  It shares nothing with the
   generator's formulas (nor with reference.c's code but its idea). */
#include "reference.h"

#include <math.h>
#include <mpfr.h>

/* The working precision, per thread: REF_PREC bits, and twice the spread
   of the direction's exponents more.  With u = 2^-88, v = 2^-337 and
   w = 2^177, the steps' terms span 2^530 before they cancel to dp/dv, and
   256 bits alone give dp/dv 400 times too large. */
static _Thread_local mpfr_prec_t dual_prec = REF_PREC;

static void set_precision(long double u, long double v, long double w)
{
	const long double d[3] = {u, v, w};
	int lo = 0, hi = 0, any = 0;
	for (int i = 0; i < 3; i++) {
		int e;
		if (d[i] == 0 || !isfinite(d[i]))
			continue;
		frexpl(d[i], &e);
		lo = any && lo < e ? lo : e;
		hi = any && hi > e ? hi : e;
		any = 1;
	}
	dual_prec = REF_PREC + 2 * (hi - lo);
}

/* x + eps dx, eps^2 = 0 */
typedef struct {
	mpfr_t v, d;
} dual_t;

typedef dual_t dmat_t[4][4];

static void d_init(dual_t *x)
{
	mpfr_inits2(dual_prec, x->v, x->d, (mpfr_ptr)0);
	mpfr_set_ui(x->v, 0, MPFR_RNDN);
	mpfr_set_ui(x->d, 0, MPFR_RNDN);
}

static void d_clear(dual_t *x)
{
	mpfr_clears(x->v, x->d, (mpfr_ptr)0);
}

static void d_set(dual_t *r, const dual_t *x)
{
	mpfr_set(r->v, x->v, MPFR_RNDN);
	mpfr_set(r->d, x->d, MPFR_RNDN);
}

static void d_add(dual_t *r, const dual_t *x, const dual_t *y)
{
	mpfr_add(r->v, x->v, y->v, MPFR_RNDN);
	mpfr_add(r->d, x->d, y->d, MPFR_RNDN);
}

static void d_neg(dual_t *r, const dual_t *x)
{
	mpfr_neg(r->v, x->v, MPFR_RNDN);
	mpfr_neg(r->d, x->d, MPFR_RNDN);
}

/* (x y)' = x' y + x y' */
static void d_mul(dual_t *r, const dual_t *x, const dual_t *y)
{
	mpfr_t a, b;
	mpfr_inits2(dual_prec, a, b, (mpfr_ptr)0);
	mpfr_mul(a, x->d, y->v, MPFR_RNDN);
	mpfr_mul(b, x->v, y->d, MPFR_RNDN);
	mpfr_mul(r->v, x->v, y->v, MPFR_RNDN);
	mpfr_add(r->d, a, b, MPFR_RNDN);
	mpfr_clears(a, b, (mpfr_ptr)0);
}

/* (x / y)' = (x' - (x / y) y') / y */
static void d_div(dual_t *r, const dual_t *x, const dual_t *y)
{
	mpfr_t q, t;
	mpfr_inits2(dual_prec, q, t, (mpfr_ptr)0);
	mpfr_div(q, x->v, y->v, MPFR_RNDN);
	mpfr_mul(t, q, y->d, MPFR_RNDN);
	mpfr_sub(t, x->d, t, MPFR_RNDN);
	mpfr_div(r->d, t, y->v, MPFR_RNDN);
	mpfr_set(r->v, q, MPFR_RNDN);
	mpfr_clears(q, t, (mpfr_ptr)0);
}

/* sqrt(x)' = x' / (2 sqrt(x)) */
static void d_sqrt(dual_t *r, const dual_t *x)
{
	mpfr_t s;
	mpfr_init2(s, dual_prec);
	mpfr_sqrt(s, x->v, MPFR_RNDN);
	mpfr_div(r->d, x->d, s, MPFR_RNDN);
	mpfr_div_2ui(r->d, r->d, 1, MPFR_RNDN);
	mpfr_set(r->v, s, MPFR_RNDN);
	mpfr_clear(s);
}

static void dm_init(dmat_t m)
{
	for (int i = 0; i < 4; i++)
		for (int j = 0; j < 4; j++)
			d_init(&m[i][j]);
}

static void dm_clear(dmat_t m)
{
	for (int i = 0; i < 4; i++)
		for (int j = 0; j < 4; j++)
			d_clear(&m[i][j]);
}

static void dm_identity(dmat_t m)
{
	for (int i = 0; i < 4; i++)
		for (int j = 0; j < 4; j++) {
			mpfr_set_ui(m[i][j].v, i == j, MPFR_RNDN);
			mpfr_set_ui(m[i][j].d, 0, MPFR_RNDN);
		}
}

/* r = x r */
static void dm_lmul(dmat_t r, dmat_t x)
{
	dmat_t t;
	dual_t p;
	dm_init(t);
	d_init(&p);
	for (int i = 0; i < 4; i++)
		for (int j = 0; j < 4; j++)
			for (int k = 0; k < 4; k++) {
				d_mul(&p, &x[i][k], &r[k][j]);
				d_add(&t[i][j], &t[i][j], &p);
			}
	for (int i = 0; i < 4; i++)
		for (int j = 0; j < 4; j++)
			d_set(&r[i][j], &t[i][j]);
	d_clear(&p);
	dm_clear(t);
}

static void dm_transpose3(dmat_t r, dmat_t x)
{
	for (int i = 0; i < 4; i++)
		for (int j = 0; j < 4; j++)
			d_set(&r[i][j], (i < 3 && j < 3) ? &x[j][i] : &x[i][j]);
}

/* The seven steps on duals: inputs q = (a, b, c, u, v, w, theta) at
   dual_prec bits, the derivative in q[seed] (-1: none) */
static void dual_product_mp(dmat_t acc, mpfr_t q[7], int seed)
{
	dmat_t tp1, txz, tz, rz, inv;
	dual_t in[7], r, l, t, s, c;
	dm_init(tp1); dm_init(txz); dm_init(tz); dm_init(rz); dm_init(inv);
	for (int k = 0; k < 7; k++) {
		d_init(&in[k]);
		mpfr_set(in[k].v, q[k], MPFR_RNDN);
		mpfr_set_ui(in[k].d, k == seed, MPFR_RNDN);
	}
	d_init(&r); d_init(&l); d_init(&t); d_init(&s); d_init(&c);
	/* (1) T_P1 */
	dm_identity(tp1);
	for (int i = 0; i < 3; i++)
		d_neg(&tp1[i][3], &in[i]);
	/* (2) T_xz, (3) T_z from r = sqrt(u^2 + v^2), l = sqrt(L) */
	d_mul(&r, &in[3], &in[3]);
	d_mul(&t, &in[4], &in[4]);
	d_add(&r, &r, &t);
	d_mul(&t, &in[5], &in[5]);
	d_add(&l, &r, &t);
	d_sqrt(&r, &r);
	d_sqrt(&l, &l);
	dm_identity(txz);
	if (!mpfr_zero_p(r.v)) {
		d_div(&txz[0][0], &in[3], &r);
		d_div(&txz[0][1], &in[4], &r);
		d_div(&t, &in[4], &r);
		d_neg(&txz[1][0], &t);
		d_div(&txz[1][1], &in[3], &r);
	}
	dm_identity(tz);
	d_div(&tz[0][0], &in[5], &l);
	d_div(&t, &r, &l);
	d_neg(&tz[0][2], &t);
	d_set(&tz[2][0], &t);
	d_div(&tz[2][2], &in[5], &l);
	/* (4) R_z(theta): (cos, sin)' = (-sin, cos) theta' */
	mpfr_sin_cos(s.v, c.v, in[6].v, MPFR_RNDN);
	mpfr_mul(s.d, c.v, in[6].d, MPFR_RNDN);
	mpfr_mul(c.d, s.v, in[6].d, MPFR_RNDN);
	mpfr_neg(c.d, c.d, MPFR_RNDN);
	dm_identity(rz);
	d_set(&rz[0][0], &c);
	d_set(&rz[1][1], &c);
	d_set(&rz[1][0], &s);
	d_neg(&rz[0][1], &s);
	dm_identity(acc);
	dm_lmul(acc, tp1);
	dm_lmul(acc, txz);
	dm_lmul(acc, tz);
	dm_lmul(acc, rz);
	/* (5) T_z^-1, (6) T_xz^-1, (7) T_P1^-1 */
	dm_transpose3(inv, tz);
	dm_lmul(acc, inv);
	dm_transpose3(inv, txz);
	dm_lmul(acc, inv);
	for (int i = 0; i < 3; i++)
		d_set(&tp1[i][3], &in[i]);
	dm_lmul(acc, tp1);
	for (int k = 0; k < 7; k++)
		d_clear(&in[k]);
	d_clear(&r); d_clear(&l); d_clear(&t); d_clear(&s); d_clear(&c);
	dm_clear(tp1); dm_clear(txz); dm_clear(tz); dm_clear(rz); dm_clear(inv);
}

static void dual_product(dmat_t acc, const long double q[7], int seed)
{
	mpfr_t m[7];
	for (int k = 0; k < 7; k++) {
		mpfr_init2(m[k], dual_prec);
		mpfr_set_ld(m[k], q[k], MPFR_RNDN);
	}
	dual_product_mp(acc, m, seed);
	for (int k = 0; k < 7; k++)
		mpfr_clear(m[k]);
}

/* x as long double, and the rest of it rounded */
static void get2(long double *exact, long double *tail, mpfr_srcptr x)
{
	mpfr_t e;
	mpfr_init2(e, dual_prec);
	*exact = mpfr_get_ld(x, MPFR_RNDN);
	mpfr_set_ld(e, *exact, MPFR_RNDN);
	mpfr_sub(e, x, e, MPFR_RNDN);
	*tail = mpfr_get_ld(e, MPFR_RNDN);
	mpfr_clear(e);
}

void ref_point_jacobian(long double p[3], long double p_tail[3], long double J[3][10], long double J_tail[3][10],
			long double x, long double y, long double z, long double a, long double b, long double c,
			long double u, long double v, long double w, long double theta)
{
	const long double q[7] = {a, b, c, u, v, w, theta}, X[3] = {x, y, z};
	dmat_t acc;
	mpfr_t sum, t;
	set_precision(u, v, w);
	dm_init(acc);
	mpfr_inits2(dual_prec, sum, t, (mpfr_ptr)0);
	/* p = M (x, y, z, 1); dp/dx_k = M's column k */
	dual_product(acc, q, -1);
	for (int i = 0; i < 3; i++) {
		mpfr_set(sum, acc[i][3].v, MPFR_RNDN);
		for (int j = 0; j < 3; j++) {
			mpfr_set_ld(t, X[j], MPFR_RNDN);
			mpfr_fma(sum, acc[i][j].v, t, sum, MPFR_RNDN);
			get2(&J[i][j], &J_tail[i][j], acc[i][j].v);
		}
		get2(&p[i], &p_tail[i], sum);
	}
	/* the others: dM/dq (x, y, z, 1) */
	for (int k = 0; k < 7; k++) {
		dual_product(acc, q, k);
		for (int i = 0; i < 3; i++) {
			mpfr_set(sum, acc[i][3].d, MPFR_RNDN);
			for (int j = 0; j < 3; j++) {
				mpfr_set_ld(t, X[j], MPFR_RNDN);
				mpfr_fma(sum, acc[i][j].d, t, sum, MPFR_RNDN);
			}
			get2(&J[i][3 + k], &J_tail[i][3 + k], sum);
		}
	}
	mpfr_clears(sum, t, (mpfr_ptr)0);
	dm_clear(acc);
}

void ref_line_dtheta(ldmat_t exact, ldmat_t tail, long double a, long double b, long double c, long double u,
		     long double v, long double w, long double theta)
{
	const long double q[7] = {a, b, c, u, v, w, theta};
	dmat_t acc;
	set_precision(u, v, w);
	dm_init(acc);
	dual_product(acc, q, 6);
	for (int i = 0; i < 4; i++)
		for (int j = 0; j < 4; j++)
			get2(&exact[i][j], &tail[i][j], acc[i][j].d);
	dm_clear(acc);
}

void ref_point_central(long double J[3][10], long double x, long double y, long double z, long double a,
		       long double b, long double c, long double u, long double v, long double w, long double theta)
{
	const long double in[10] = {x, y, z, a, b, c, u, v, w, theta};
	mpfr_t q[10], h, sum, t, p[2][3];
	dmat_t acc;
	dual_prec = REF_PREC;    /* h below is chosen for it */
	dm_init(acc);
	mpfr_inits2(dual_prec, h, sum, t, p[0][0], p[0][1], p[0][2], p[1][0], p[1][1], p[1][2], (mpfr_ptr)0);
	for (int k = 0; k < 10; k++)
		mpfr_init2(q[k], dual_prec);
	for (int k = 0; k < 10; k++) {
		/* h = 2^-80 max(|q_k|, 1): the error, O(h^2), is far below long
		   double's, and p's change, about h |dp/dq_k|, far above 256 bits' */
		mpfr_set_ld(h, fabsl(in[k]) > 1 ? fabsl(in[k]) : 1, MPFR_RNDN);
		mpfr_mul_2si(h, h, -80, MPFR_RNDN);
		for (int side = 0; side < 2; side++) {
			for (int j = 0; j < 10; j++)
				mpfr_set_ld(q[j], in[j], MPFR_RNDN);
			if (side)
				mpfr_sub(q[k], q[k], h, MPFR_RNDN);
			else
				mpfr_add(q[k], q[k], h, MPFR_RNDN);
			dual_product_mp(acc, q + 3, -1);
			for (int i = 0; i < 3; i++) {
				mpfr_set(sum, acc[i][3].v, MPFR_RNDN);
				for (int j = 0; j < 3; j++)
					mpfr_fma(sum, acc[i][j].v, q[j], sum, MPFR_RNDN);
				mpfr_set(p[side][i], sum, MPFR_RNDN);
			}
		}
		for (int i = 0; i < 3; i++) {
			mpfr_sub(t, p[0][i], p[1][i], MPFR_RNDN);
			mpfr_div(t, t, h, MPFR_RNDN);
			mpfr_div_2ui(t, t, 1, MPFR_RNDN);
			J[i][k] = mpfr_get_ld(t, MPFR_RNDN);
		}
	}
	for (int k = 0; k < 10; k++)
		mpfr_clear(q[k]);
	mpfr_clears(h, sum, t, p[0][0], p[0][1], p[0][2], p[1][0], p[1][1], p[1][2], (mpfr_ptr)0);
	dm_clear(acc);
}
