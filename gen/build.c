/* SPDX-License-Identifier: MIT */
/* build -- each function's code, as a tree built from the derivation and
   proved equal to its product */
#include "build.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "horner.h"
#include "util.h"

static int param(fn_ctx_t *c, const char *name, int var)
{
	int n = tree_param(&c->t, name, var);
	if (var >= 0)
		c->bind[var] = n;
	return n;
}

/* What rat_diff differentiates in for the parameter named name: its
   symbol, or for an angle the angle of its cosine */
static int diff_var(const char *name)
{
	const param_t *q = param_by_name(name);
	return q->role == ROLE_ANGLE ? DIFF_ANGLE(q->var) : q->var;
}

/* The outputs of the function, from the general derivation: its product
   or matrix, as a matrix or applied to the point. */
static void set_targets(fn_ctx_t *c)
{
	derivation_t *d = c->d;
	const fn_spec_t *fn = c->fn;
	rat_t (*m)[4] = NULL, inst[4][4];
	matrix_init(inst);
	if (fn->product) {
		m = derivation_product(d, fn->product);
	} else {
		int k = article_find_matrix(&d->art, fn->matrix);
		if (k < 0)
			fatal("internal: %s: the data file has no matrix %s", fn->name, fn->matrix);
		matrix_at_angle(inst, d->art.matrix[k].m, fn->angle ? angle_lookup(fn->angle) : -1);
		m = inst;
	}
	if (!m)
		fatal("internal: %s: the data file has no product %s", fn->name, fn->product);
	if (fn_is_point(fn)) {
		rat_t p[3];
		for (int i = 0; i < 3; i++)
			rat_init(p[i]);
		apply_to_point(p, m, &d->general);
		for (int i = 0; i < 3; i++) {
			rat_set(c->target[i], p[i]);
			rat_clear(p[i]);
		}
		c->nout = 3;
		c->rows = 3;
		c->cols = 0;
		if (fn->shape == SHAPE_JACOBIAN) {
			/* J[i][k] = dp_i / dq_k, exactly */
			const char *names[FN_MAX_PARAMS];
			int n = fn_params(fn, names);
			for (int i = 0; i < 3; i++)
				for (int k = 0; k < n; k++) {
					rat_diff(c->target[3 + i * n + k], c->target[i], diff_var(names[k]), &d->general);
				}
			c->nout = 3 + 3 * n;
		}
	} else if (fn->shape == SHAPE_MATRIX_DERIV) {
		/* m, then D[k] = dm/dq_k, each row by row */
		const char *names[FN_MAX_PARAMS];
		int n = fn_params(fn, names), r = fn->jacobian_of->shape == SHAPE_MATRIX3 ? 3 : 4;
		for (int i = 0; i < r; i++)
			for (int j = 0; j < r; j++) {
				rat_set(c->target[i * r + j], m[i][j]);
				for (int k = 0; k < n; k++) {
					rat_diff(c->target[r * r * (k + 1) + i * r + j], m[i][j], diff_var(names[k]),
						 &d->general);
				}
			}
		c->nout = r * r * (n + 1);
		c->rows = r;
		c->cols = 0;
	} else {
		c->rows = c->cols = fn->shape == SHAPE_MATRIX3 ? 3 : 4;
		c->nout = c->rows * c->cols;
		for (int i = 0; i < c->rows; i++)
			for (int j = 0; j < c->cols; j++) {
				rat_set(c->target[i * c->cols + j], m[i][j]);
				if (fn->derivative)    /* dM/dtheta, exactly */
					rat_diff(c->target[i * c->cols + j], m[i][j], DIFF_THETA, &d->general);
			}
	}
	matrix_clear(inst);
	if (fn_has_role(fn, ROLE_SECOND_POINT)) {
		/* <u,v,w> = <d-a, e-b, f-c> */
		static const int dir[3] = {V_u, V_v, V_w}, p2[3] = {V_d, V_e, V_f}, p1[3] = {V_a, V_b, V_c};
		rat_t s, t1;
		rat_init(s);
		rat_init(t1);
		for (int k = 0; k < 3; k++) {
			rat_set_var(s, p2[k]);
			rat_set_var(t1, p1[k]);
			rat_sub(s, s, t1);
			for (int e = 0; e < c->nout; e++) {
				rat_subst(c->goal[e], k ? c->goal[e] : c->target[e], dir[k], s);
				rat_normalize(c->goal[e], &d->two_point);
			}
		}
		rat_clear(s);
		rat_clear(t1);
	} else {
		for (int e = 0; e < c->nout; e++)
			rat_set(c->goal[e], c->target[e]);
	}
}

/* The parameters of the function but its angles, bound to their symbols;
   dir gets the direction's nodes: u, v, w, or for the line through two
   points d - a, e - b, f - c.  A batch function reads each point into px,
   py, pz. */
static void bind_params(fn_ctx_t *c, int dir[3])
{
	const char *names[FN_MAX_PARAMS];
	int n = fn_params(c->fn, names);
	if (fn_is_point(c->fn)) {
		param(c, c->fn->batch ? "px" : "x", V_x);
		param(c, c->fn->batch ? "py" : "y", V_y);
		param(c, c->fn->batch ? "pz" : "z", V_z);
	}
	for (int i = 0; i < n; i++) {
		const param_t *p = param_by_name(names[i]);
		if (p->role == ROLE_ANGLE || p->role == ROLE_POINT)
			continue;
		param(c, p->name, p->var);
	}
	if (fn_has_role(c->fn, ROLE_SECOND_POINT)) {
		static const int p1[3] = {V_a, V_b, V_c}, p2[3] = {V_d, V_e, V_f};
		for (int k = 0; k < 3; k++) {
			dir[k] = c->bind[V_u + k] = tree_sub(&c->t, c->bind[p2[k]], c->bind[p1[k]]);
			tree_name(&c->t, dir[k], var_name(V_u + k));
		}
	} else {
		for (int k = 0; k < 3; k++)
			dir[k] = c->bind[V_u + k];
	}
}

/* term = coefficient * factor, with its sign; the coefficient is a
   polynomial p (zero: no term). */
typedef struct {
	int node, sign;
} sterm_t;

static int add_term(fn_ctx_t *c, sterm_t *acc, int *have, sterm_t term)
{
	if (!*have) {
		*acc = term;
		*have = 1;
	} else {
		int s;
		acc->node = signed_sum(&c->t, acc->node, acc->sign, term.node, term.sign, &s);
		acc->sign = s;
	}
	return 1;
}

static int times(fn_ctx_t *c, poly_srcptr p, int factor, sterm_t *out)
{
	if (poly_is_zero(p))
		return 0;
	if (factor < 0) {
		out->node = horner_signed(&c->t, p, c->bind, &out->sign);
		return 1;
	}
	/* +-factor alone; and a fast derivative's entry of R or I - R, K~ u v
	   or K~ u^2, the factor times each variable in turn, so that no
	   product of the direction's components is a node the point shares.
	   Were u^2 one (L's), the point's sums could not fuse it as the point
	   function's do (fma.c fuses a product only where every use is a
	   sum), and the point would not be the point function's, bit for bit
	   (tests/jacobian-body.h) */
	if (p->n == 1 && mpz_cmpabs_ui(mpq_numref(p->t[0].q), 1) == 0 && mpz_cmp_ui(mpq_denref(p->t[0].q), 1) == 0
	    && (poly_is_const(p) || (c->fma && c->style == STYLE_FAST && fn_is_derivative(c->fn)))) {
		int node = factor;
		for (int v = 0; v < NVARS; v++)
			for (int k = 0; k < p->t[0].m.e[v]; k++)
				node = tree_mul(&c->t, node, c->bind[v]);
		out->node = node;
		out->sign = mpq_sgn(p->t[0].q);
		return 1;
	}
	out->node = tree_mul(&c->t, horner_signed(&c->t, p, c->bind, &out->sign), factor);
	return 1;
}

static int finish(fn_ctx_t *c, sterm_t acc, int have)
{
	if (!have)
		return tree_const_si(&c->t, 0);
	return apply_sign(&c->t, acc.node, acc.sign);
}

/* p with x, y, z written X + a, Y + b, Z + c: the point relative to P1 */
static void to_relative(poly_ptr p)
{
	static const int abs_[3] = {V_x, V_y, V_z}, rel_[3] = {V_X, V_Y, V_Z}, p1[3] = {V_a, V_b, V_c};
	for (int k = 0; k < 3; k++) {
		poly_t s, t;
		poly_init(s);
		poly_init(t);
		poly_set_var(s, rel_[k]);
		poly_set_var(t, p1[k]);
		poly_add(s, s, t);
		poly_subst(p, p, abs_[k], s);
		poly_clear(s);
		poly_clear(t);
	}
}

/* entry = e0 + pK(u,v,w) K~ + pS(u,v,w) S~, from the general product, with
   pK and pS its coefficients in the unit direction, homogeneous of degree 2
   and 1.  with_e0 = 0: the entry minus its value at theta = 0 (R - I). */
static int entry_accurate_e0(fn_ctx_t *c, rat_srcptr target, int K, int S, int relative, int with_e0)
{
	poly_t n0, n1, n2, pK, pS;
	rat_t e0, cK, cS;
	sterm_t acc, term;
	int have = 0, node = -1;
	poly_init(n0); poly_init(n1); poly_init(n2); poly_init(pK); poly_init(pS);
	rat_init(e0); rat_init(cK); rat_init(cS);
	if (!split_cs(n0, n1, n2, target))
		goto done;
	poly_add(e0->num, n0, n1);
	e0->den = target->den;
	rat_normalize(e0, &c->d->general);
	poly_neg(cK->num, n1);
	cK->den = target->den;
	poly_set(cS->num, n2);
	cS->den = target->den;
	if (!mono_is_one(&e0->den) || poly_has_var(e0->num, V_u) || poly_has_var(e0->num, V_v)
	    || poly_has_var(e0->num, V_w) || !in_unit_direction(pK, cK) || !in_unit_direction(pS, cS))
		goto done;
	if (relative) {
		to_relative(pK);
		to_relative(pS);
	}
	if (with_e0 && c->cos_node >= 0 && !poly_is_zero(n1) && poly_is_const(e0->num)
	    && mpq_cmp_ui(e0->num->t[0].q, 1, 1) == 0) {
		/* the fast style's diagonal: 1 - K~ (v^2 + w^2) as C + K~ u^2,
		   C = 1 - K (e0 = 1, so the entry is C + K~ n0): K~ is not
		   multiplied by a rounded sum of squares (a point's e0 is x, not
		   1: this is a matrix's entry, or a Jacobian's dp/dx) */
		rat_t cN;
		rat_init(cN);
		poly_set(cN->num, n0);
		cN->den = target->den;
		if (in_unit_direction(pK, cN)) {   /* pK is left as it was if not */
			add_term(c, &acc, &have, (sterm_t){c->cos_node, 1});
			with_e0 = 0;
		}
		rat_clear(cN);
	}
	if (with_e0 && c->cos_node >= 0 && poly_is_zero(e0->num) && !poly_is_zero(n1) && pK->n > 1) {
		/* and the diagonal of I - R (a Jacobian's dp/dP1): K~ (v^2 + w^2)
		   as K - K~ u^2, since K~ L = K: K alone carries libm's error,
		   where K~ (v^2 + w^2) carries L's, 1/L's and the sum's too */
		poly_t d, sq;
		poly_init(d);
		poly_init(sq);
		poly_set(d, pK);
		for (int v = V_u; v <= V_w; v++) {
			poly_set_var(sq, v);
			poly_mul(sq, sq, sq);
			poly_sub(d, d, sq);
		}
		if (d->n == 1) {
			add_term(c, &acc, &have, (sterm_t){c->raw_K, 1});
			poly_set(pK, d);
		}
		poly_clear(d);
		poly_clear(sq);
	}
	if (with_e0 && times(c, e0->num, -1, &term))
		add_term(c, &acc, &have, term);
	{
		sterm_t rot;
		int hr = 0;
		if (times(c, pK, K, &term))
			add_term(c, &rot, &hr, term);
		if (times(c, pS, S, &term))
			add_term(c, &rot, &hr, term);
		if (hr)
			add_term(c, &acc, &have, rot);
	}
	node = finish(c, acc, have);
done:
	poly_clear(n0); poly_clear(n1); poly_clear(n2); poly_clear(pK); poly_clear(pS);
	rat_clear(e0); rat_clear(cK); rat_clear(cS);
	return node;
}

static int entry_accurate(fn_ctx_t *c, rat_srcptr target, int K, int S, int relative)
{
	return entry_accurate_e0(c, target, K, S, relative, 1);
}

/* The article's form: (A K + B C + l D S) / L or (A + B C + l D S) / L,
   whichever has fewer terms; unit: L = l = 1. */
static int entry_paper(fn_ctx_t *c, rat_srcptr target, int C, int S, int K, int Lnode, int lnode)
{
	poly_t n0, n1, n2, B, Bq, Lp, t;
	sterm_t acc, term;
	int have = 0, node = -1, unit = c->fn->form == FORM_UNIT, overL;
	mono_t lmono = {{0}};
	poly_init(n0); poly_init(n1); poly_init(n2); poly_init(B); poly_init(Bq);
	poly_init(Lp); poly_init(t);
	lmono.e[V_l] = 1;
	overL = target->den.e[V_l] == 2 && target->den.e[V_r] == 0;
	if (!split_cs(n0, n1, n2, target) || (!mono_is_one(&target->den) && !overL))
		goto done;
	/* L as a polynomial */
	for (int v = V_u; v <= V_w; v++) {
		poly_set_var(t, v);
		poly_mul(t, t, t);
		poly_add(Lp, Lp, t);
	}
	if (!poly_is_zero(n2)) {
		mono_t g;
		poly_mono_gcd(&g, n2);
		if (!g.e[V_l] || poly_deg(n2, V_l) > 1)
			goto done;
		poly_div_mono(n2, n2, &lmono);
	}
	poly_add(B, n0, n1);
	{
		/* As published: the diagonal as A + B cos, the rest on 1 - cos
		   (a point function's B is L x, printed so). */
		int divL = poly_divexact(Bq, B, Lp) && !poly_is_zero(B);
		if (poly_is_zero(B) || (divL && !poly_is_const(Bq))) {
			if (times(c, n0, K, &term))
				add_term(c, &acc, &have, term);
			if (divL) {
				int f = unit ? C : tree_mul(&c->t, Lnode, C);
				if (times(c, Bq, f, &term))
					add_term(c, &acc, &have, term);
			}
		} else {
			if (times(c, n0, -1, &term))
				add_term(c, &acc, &have, term);
			if (times(c, n1, C, &term))
				add_term(c, &acc, &have, term);
		}
	}
	if (times(c, n2, unit ? S : tree_mul(&c->t, lnode, S), &term))
		add_term(c, &acc, &have, term);
	node = finish(c, acc, have);
	if (overL && !unit)
		node = tree_div(&c->t, node, Lnode);
done:
	poly_clear(n0); poly_clear(n1); poly_clear(n2); poly_clear(B); poly_clear(Bq);
	poly_clear(Lp); poly_clear(t);
	return node;
}

/* The accurate style evaluates each entry's polynomials in the direction as
   given (scaled by a power of two in the general form), whose products are
   exact in double-word arithmetic, and puts the normalization on the two
   factors: K~ = K / L, S~ = S / l, since the coefficient of K is of degree
   2 in the direction and that of S of degree 1.  *kf and *sf get L and l,
   to divide by.

   A unit direction as given is unit only to its rounding: |u|^2 = 1 + d
   with d near the type's epsilon, which the exact unit formula would turn
   into an error of about an ulp.  The unit form takes 1/|u| to third
   order, rho = 1 + d ((3/8 - 5/16 d) d - 1/2), within 35/128 d^4 of it:
   below double-word's precision for |d| < 2^-20 (the fast style takes it
   to second order, below plain arithmetic's), and *kf and *sf get rho^2 and rho, to
   multiply by.  Modulo u^2 + v^2 + w^2 = 1, d is 0 and rho 1, so what is
   proved is the unit formula. */
/* The direction scaled by two powers of two, exactly, its largest
   component into [0.5, 1): sigma, clamped to the type's exponent range,
   takes it there but for a subnormal direction, which it takes above
   2^-54; tau, 1 but for those, takes that one the rest of the way.  Both
   are symbols of their own in the proof, and cancel.  Returns sigma's
   node and sets *tau's; both -1 where the evaluation type is wider than the
   argument's (float's squares cannot overflow in double).  The fast style
   takes sigma alone: plain arithmetic has no low parts to keep normal, and
   a direction above 2^-54 squares to well inside the normal range.
   Only the first n components (2 or 3) are scaled and looked at: T_xz
   normalizes <u,v> alone, which a scale that w set could take below the
   least subnormal (u = v = 2^-1000, w = 2^1000 would make r = 0). */
static int scale_direction(fn_ctx_t *c, int dir[3], int n, int *tau)
{
	int sigma;
	*tau = -1;
	if (precs[c->prec].accurate_eval != (prec_id)c->prec)
		return -1;
	sigma = tree_scale(&c->t, dir[0], dir[1], dir[n - 1], V_sigma);
	for (int k = 0; k < n; k++)
		dir[k] = tree_mul(&c->t, dir[k], sigma);
	tree_name(&c->t, sigma, "sc");
	if (c->style == STYLE_FAST)
		return sigma;
	*tau = tree_scale(&c->t, dir[0], dir[1], dir[n - 1], V_tau);
	for (int k = 0; k < n; k++)
		dir[k] = tree_mul(&c->t, dir[k], *tau);
	tree_name(&c->t, *tau, "sc2");
	return sigma;
}

/* value *= sigma tau, the scale of the direction (tau where there is one) */
static void times_scale(rat_ptr value, int tau)
{
	rat_t s;
	rat_init(s);
	rat_set_var(s, V_sigma);
	rat_mul(value, value, s);
	if (tau >= 0) {
		rat_set_var(s, V_tau);
		rat_mul(value, value, s);
	}
	rat_clear(s);
}

/* The node of a sum of squares is the square of value (a monomial in the
   lengths and the scales, modulo the relations): what the printed C's
   square root is checked against. */
static void declare_square(fn_ctx_t *c, int node, rat_srcptr value)
{
	rat_t sq;
	rat_init(sq);
	rat_mul(sq, value, value);
	tree_declare(&c->t, node, sq);
	rat_clear(sq);
}

static void direction_accurate(fn_ctx_t *c, int dir[3], int *kf, int *sf)
{
	static const int var[3] = {V_u, V_v, V_w};
	int sq[3], L, l, e = -1, tau;   /* e: the scale sigma */
	rat_t val;
	if (c->fn->form != FORM_UNIT) {
		e = scale_direction(c, dir, 3, &tau);
		c->sigma = e;
		c->tau = tau;
	}
	for (int k = 0; k < 3; k++) {
		sq[k] = tree_mul(&c->t, dir[k], dir[k]);
		c->bind[var[k]] = dir[k];
	}
	L = tree_add(&c->t, tree_add(&c->t, sq[0], sq[1]), sq[2]);
	if (c->fn->form == FORM_UNIT) {
		mpq_t q;
		int d, rho;
		mpq_init(q);
		d = tree_sub(&c->t, L, tree_const_si(&c->t, 1));
		tree_name(&c->t, d, "Lm1");
		if (c->style == STYLE_FAST) {
			mpq_set_si(q, 3, 8);
			rho = tree_mul(&c->t, d, tree_const_q(&c->t, q));
		} else {
			/* to third order: d^3 is 2^-60 at |d| = 2^-20, far above
			   double-word's precision */
			mpq_set_si(q, 5, 16);
			rho = tree_mul(&c->t, d, tree_const_q(&c->t, q));
			mpq_set_si(q, 3, 8);
			rho = tree_mul(&c->t, d, tree_sub(&c->t, tree_const_q(&c->t, q), rho));
		}
		mpq_set_si(q, 1, 2);
		rho = tree_mul(&c->t, d, tree_sub(&c->t, rho, tree_const_q(&c->t, q)));
		if (c->style == STYLE_FAST) {
			/* rho - 1 and rho^2 - 1 = d (d - 1) to second order, to be
			   added to S and K as S (rho - 1) + S: the correction is
			   rounded, not S */
			*sf = rho;
			*kf = tree_mul(&c->t, d, tree_sub(&c->t, d, tree_const_si(&c->t, 1)));
			tree_name(&c->t, *sf, "cS");
			tree_name(&c->t, *kf, "cK");
			mpq_clear(q);
			return;
		}
		rho = tree_add(&c->t, tree_const_si(&c->t, 1), rho);
		tree_name(&c->t, rho, "rl");
		*kf = tree_mul(&c->t, rho, rho);
		*sf = rho;
		mpq_clear(q);
		return;
	}
	tree_name(&c->t, L, "L");
	rat_init(val);
	/* sqrt((sigma tau)^2 L) = sigma tau l */
	rat_set_var(val, V_l);
	if (e >= 0)
		times_scale(val, tau);
	declare_square(c, L, val);    /* sigma^2 l^2, a monomial */
	l = tree_call_valued(&c->t, "sqrt", L, -1, val);
	tree_name(&c->t, l, "l");
	c->l_node = l;
	*kf = L;
	*sf = l;
	rat_clear(val);
}

/* Each output as its polynomial divided by its denominator's symbols. */
static void entries_as_written(fn_ctx_t *c)
{
	for (int e = 0; e < c->nout; e++) {
		rat_srcptr r = c->target[e];
		int n = horner(&c->t, r->num, c->bind);
		for (int v = 0; v < NVARS; v++)
			for (int p = 0; p < r->den.e[v]; p++)
				n = tree_div(&c->t, n, c->bind[v]);
		c->root[e] = n;
	}
}

/* Say once for each function that its product is not the article's. */
static void warn_unsimplified(const char *name)
{
	static char said[1024];
	char key[96];
	snprintf(key, sizeof key, " %.90s ", name);
	if (strstr(said, key))
		return;
	if (strlen(said) + strlen(key) < sizeof said)
		strcat(said, key);
	fprintf(stderr, "axisrot-gen: warning: %s: the product is not a rotation of the article's form; "
		"emitting its entries unsimplified\n", name);
}

/* A product without the structure of a rotation (the data file says
   something else than the article): its entries as they are, each its
   polynomial over its monomial denominator.  Still proved. */
static void build_unsimplified(fn_ctx_t *c, const int dir[3], int C, int S)
{
	rat_t val;
	int sq[3], L;
	c->unsimplified = 1;
	warn_unsimplified(c->fn->name);
	rat_init(val);
	c->bind[V_u] = dir[0];
	c->bind[V_v] = dir[1];
	c->bind[V_w] = dir[2];
	c->bind[V_C] = C;
	c->bind[V_S] = S;
	rat_set_var(val, V_r);
	c->bind[V_r] = tree_call_valued(&c->t, "hypot", dir[0], dir[1], val);
	for (int k = 0; k < 3; k++)
		sq[k] = tree_mul(&c->t, dir[k], dir[k]);
	L = tree_add(&c->t, tree_add(&c->t, sq[0], sq[1]), sq[2]);
	rat_set_var(val, V_l);
	c->bind[V_l] = tree_call_valued(&c->t, "sqrt", L, -1, val);
	entries_as_written(c);
	rat_clear(val);
}

static int any_failed(const fn_ctx_t *c)
{
	for (int e = 0; e < c->nout; e++)
		if (c->root[e] < 0)
			return 1;
	return 0;
}

/* Positions below 1 scaled up by a power of two kappa, exactly (at most
   2^1020), so that the double-word low parts of what they make stay out
   of the subnormal range; above 1 they stay as they are (kappa = 1).  The
   point functions' and the translation column's results are divided by it
   again.  Only where the evaluation type is the argument's and not in the
   batches (float is evaluated in double, where float's positions are
   normal).  Returns kappa's node, or -1. */
static int scale_positions(fn_ctx_t *c)
{
	static const int line[3] = {V_a, V_b, V_c}, point[3] = {V_x, V_y, V_z};
	int has_line = fn_has_role(c->fn, ROLE_LINE_POINT), has_point = fn_is_point(c->fn);
	int arg[3], ps;
	if (c->fn->batch || (!has_line && !has_point) || precs[c->prec].accurate_eval != (prec_id)c->prec)
		return -1;
	for (int k = 0; k < 3; k++) {
		if (has_line && has_point) {
			/* one node after the other: C leaves the order of a call's
			   arguments open, and the nodes' order is the printed code's */
			int ap = tree_call(&c->t, "fabs", c->bind[point[k]], -1);
			int al = tree_call(&c->t, "fabs", c->bind[line[k]], -1);
			arg[k] = tree_call2(&c->t, "fmax", ap, al);
		}
		else
			arg[k] = c->bind[has_line ? line[k] : point[k]];
	}
	ps = tree_scale_up(&c->t, arg[0], arg[1], arg[2], V_kappa);
	tree_name(&c->t, ps, "sp");
	for (int k = 0; k < 3; k++) {
		if (has_line)
			c->bind[line[k]] = tree_mul(&c->t, c->bind[line[k]], ps);
		if (has_point)
			c->bind[point[k]] = tree_mul(&c->t, c->bind[point[k]], ps);
	}
	return ps;
}

/* sin theta and 1 - cos theta.  In radians, from one sin/cos evaluation,
   of theta/2: sin theta = 2 sh ch and 1 - cos theta = 2 sh^2 keep their
   accuracy for small theta.  In degrees, from one helper call, which
   reduces theta exactly (by 360, then to the nearest quarter turn) and
   takes the rest's sin and cos of half of it, so that both are exact at
   quarter turns. */
static void angle_factors(fn_ctx_t *c, int theta, int *K, int *S)
{
	int h, sh, ch, tsh;
	mpq_t half;
	if (c->fn->degrees) {
		rat_t one_minus_c, one;
		rat_init(one_minus_c);
		rat_init(one);
		rat_set_var(one_minus_c, V_C);
		poly_neg(one_minus_c->num, one_minus_c->num);
		rat_set_si(one, 1);
		rat_add(one_minus_c, one_minus_c, one);
		*S = tree_call(&c->t, "sin_deg", theta, V_S);
		*K = tree_call_declared(&c->t, "vers_deg", theta, one_minus_c);
		rat_clear(one_minus_c);
		rat_clear(one);
		return;
	}
	mpq_init(half);
	mpq_set_ui(half, 1, 2);
	h = tree_mul(&c->t, tree_const_q(&c->t, half), theta);
	mpq_clear(half);
	sh = tree_call(&c->t, "sin", h, V_sh);
	ch = tree_call(&c->t, "cos", h, V_ch);
	tree_name(&c->t, sh, "sh");
	tree_name(&c->t, ch, "ch");
	tsh = tree_mul(&c->t, tree_const_si(&c->t, 2), sh);
	*S = tree_mul(&c->t, tsh, ch);
	*K = tree_mul(&c->t, tsh, sh);
}

/* The factors of the rotation, K~ and S~ into *K and *S: K and S
   (angle_factors) with the direction's normalization kf and sf.  The fast
   style rounds a unit form's correction to K and S on its own, K (rho^2 -
   1) + K, so that K~ and S~ are rounded once, not three times, and its
   diagonal takes the form C + K~ u^2 with C = 1 - K (entry_accurate_e0):
   measured, that halves the 3x3 block's worst error. */
static void rotation_factors(fn_ctx_t *c, int theta, int kf, int sf, int *K, int *S)
{
	angle_factors(c, theta, K, S);
	tree_name(&c->t, *S, "S");
	tree_name(&c->t, *K, "K");
	c->raw_K = *K;
	c->raw_S = *S;
	if (c->style == STYLE_FAST) {
		c->cos_node = tree_sub(&c->t, tree_const_si(&c->t, 1), *K);
		tree_name(&c->t, c->cos_node, "C");
	}
	if (c->style == STYLE_FAST && c->fn->form == FORM_UNIT) {
		*K = tree_add(&c->t, tree_mul(&c->t, *K, kf), *K);
		*S = tree_add(&c->t, tree_mul(&c->t, *S, sf), *S);
	} else if (c->fn->form == FORM_UNIT || c->style == STYLE_FAST) {
		*K = tree_mul(&c->t, *K, kf);
		*S = tree_mul(&c->t, *S, sf);
	} else {
		*K = tree_div(&c->t, *K, kf);
		*S = tree_div(&c->t, *S, sf);
	}
}

/* node times the direction's scale (sigma tau) to the power k, exactly */
static int times_scale_power(fn_ctx_t *c, int node, int k)
{
	for (; k > 0; k--) {
		if (c->sigma >= 0)
			node = tree_mul(&c->t, node, c->sigma);
		if (c->tau >= 0)
			node = tree_mul(&c->t, node, c->tau);
	}
	for (; k < 0; k++) {
		if (c->sigma >= 0)
			node = tree_div(&c->t, node, c->sigma);
		if (c->tau >= 0)
			node = tree_div(&c->t, node, c->tau);
	}
	return node;
}

static int direction_degree(const mono_t *m)
{
	return m->e[V_u] + m->e[V_v] + m->e[V_w];
}

/* A derivative's entry (dM/dtheta, a Jacobian's): E + Kc K + Sc S (or Cc C
   + Sc S), its coefficients of 1, K = 1 - cos theta (or C = cos theta) and
   S = sin theta rationals in the
   direction over a power l^k of l (the derivatives in u, v, w are of degree
   -1 in the direction, the others of degree 0).  Each term is written
   N f / l^k, N's part of degree m in the direction evaluated at the scaled
   direction (value sigma tau u) and corrected by (sigma tau)^(k - m), an
   exact power of two; il is 1/l.  -1 if the entry is not of that form. */
/* 1/l^power, power >= 1, from iL = 1/L and il = 1/l: iL^(power/2), times il
   if power is odd.  1/l^4 is so one product of two quotients, each of one
   rounding over L's, where four products by 1/l carry eight roundings. */
static int inverse_power(fn_ctx_t *c, int il, int iL, int power)
{
	int node = power % 2 ? il : -1;
	for (int q = 0; q < power / 2; q++)
		node = node < 0 ? iL : tree_mul(&c->t, node, iL);
	return node;
}

static int entry_derived(fn_ctx_t *c, rat_srcptr target, int il, int iL, int relative)
{
	poly_t n[3], part, t;
	int factor[3] = {-1, c->raw_K, c->raw_S}, node = -1, have = 0, k = target->den.e[V_l];
	sterm_t acc, term;
	for (int f = 0; f < 3; f++)
		poly_init(n[f]);
	poly_init(part);
	poly_init(t);
	for (int v = 0; v < NVARS; v++)
		if (v != V_l && target->den.e[v])
			goto done;
	if (!split_cs(n[0], n[1], n[2], target))
		goto done;
	/* n0 + n1 C + n2 S = (n0 + n1) - n1 K + n2 S: but where n0 = 0 (dM/dtheta:
	   K' = S, S' = C) the fast style keeps n1 C, C = 1 - K, one term where
	   n1 - n1 K would be two, rounded apart, that cancel as cos theta -> 0 */
	if (c->cos_node >= 0 && poly_is_zero(n[0])) {
		factor[1] = c->cos_node;
	} else {
		poly_add(n[0], n[0], n[1]);
		poly_neg(n[1], n[1]);
	}
	for (int f = 0; f < 3; f++) {
		int top = 0;
		if (relative)
			to_relative(n[f]);
		for (size_t i = 0; i < n[f]->n; i++)
			top = direction_degree(&n[f]->t[i].m) > top ? direction_degree(&n[f]->t[i].m) : top;
		/* by degree m in the direction and power j of l (0 or 1 in the
		   normal form): N l^j / l^k = N / l^(k - j) */
		for (int m = 0; m <= top; m++)
			for (int j = 0; j <= 1; j++) {
				int power = k - j;
				poly_zero(part);
				for (size_t i = 0; i < n[f]->n; i++) {
					mono_t mo = n[f]->t[i].m;
					if (direction_degree(&mo) != m || mo.e[V_l] != j)
						continue;
					mo.e[V_l] = 0;
					poly_set_term(t, &mo, n[f]->t[i].q);
					poly_add(part, part, t);
				}
				if (!times(c, part, factor[f], &term))
					continue;
				if (power > 0 && iL >= 0)
					term.node = tree_mul(&c->t, term.node, inverse_power(c, il, iL, power));
				for (int q = 0; q < power && iL < 0; q++)
					term.node = tree_mul(&c->t, term.node, il);
				for (int q = power; q < 0; q++)
					term.node = tree_mul(&c->t, term.node, c->l_node);
				term.node = times_scale_power(c, term.node, power - m);
				add_term(c, &acc, &have, term);
			}
		for (size_t i = 0; i < n[f]->n; i++)
			if (n[f]->t[i].m.e[V_l] > 1)
				goto done;
	}
	node = finish(c, acc, have);
done:
	for (int f = 0; f < 3; f++)
		poly_clear(n[f]);
	poly_clear(part);
	poly_clear(t);
	return node;
}

/* The relative coordinates X = x - a, ... of the positions bound */
static void bind_relative(fn_ctx_t *c)
{
	static const int abs_[3] = {V_x, V_y, V_z}, rel_[3] = {V_X, V_Y, V_Z}, p1[3] = {V_a, V_b, V_c};
	for (int i = 0; i < 3; i++) {
		c->bind[rel_[i]] = tree_sub(&c->t, c->bind[abs_[i]], c->bind[p1[i]]);
		tree_name(&c->t, c->bind[rel_[i]], var_name(rel_[i]));
	}
}

void fn_output_name(const fn_ctx_t *c, int e, char *buf, size_t size)
{
	const char *names[FN_MAX_PARAMS];
	int n = fn_params(c->fn, names);
	if (c->cols)
		snprintf(buf, size, "m[%d][%d]", e / c->cols, e % c->cols);
	else if (c->fn->shape == SHAPE_MATRIX_DERIV) {
		int r = c->rows, k = e / (r * r) - 1, ij = e % (r * r);
		if (k < 0)
			snprintf(buf, size, "m[%d][%d]", ij / r, ij % r);
		else
			snprintf(buf, size, "D[%d][%d][%d]", k, ij / r, ij % r);
	} else if (e < 3 || c->fn->shape != SHAPE_JACOBIAN)
		snprintf(buf, size, "p[%d]", e);
	else
		snprintf(buf, size, "J[%d][%d]", (e - 3) / n, (e - 3) % n);
}

int fn_output_by_name(const fn_ctx_t *c, const char *name)
{
	char buf[32];
	for (int e = 0; e < c->nout; e++) {
		fn_output_name(c, e, buf, sizeof buf);
		if (strcmp(buf, name) == 0)
			return e;
	}
	return -1;
}

int fn_output_derived(const fn_ctx_t *c, int e)
{
	if (c->fn->derivative)
		return 1;
	if (c->fn->shape == SHAPE_MATRIX_DERIV)
		return e >= c->rows * c->rows;
	if (fn_output_role(c, e) >= 0) {
		/* the point's derivatives in x, y, z and P1 are entries of R
		   and I - R: written in the rotation's form, as they are */
		role_t role = (role_t)fn_output_role(c, e);
		return role != ROLE_POINT && role != ROLE_LINE_POINT;
	}
	return 0;
}

int fn_output_role(const fn_ctx_t *c, int e)
{
	const char *names[FN_MAX_PARAMS];
	int n;
	if (c->fn->shape != SHAPE_JACOBIAN || e < 3)
		return -1;
	n = fn_params(c->fn, names);
	return (int)param_by_name(names[(e - 3) % n])->role;
}

static void build_accurate(fn_ctx_t *c)
{
	int dir[3], given[3], theta, K, S, kf, sf, ps, il = -1, iL = -1, two_pass;
	int relative = fn_is_point(c->fn) && fn_has_role(c->fn, ROLE_LINE_POINT);
	bind_params(c, dir);
	memcpy(given, dir, sizeof given);
	direction_accurate(c, dir, &kf, &sf);
	/* the fast style's plain arithmetic has no low parts to keep normal */
	ps = c->style == STYLE_FAST ? -1 : scale_positions(c);
	if (c->style == STYLE_FAST && c->fn->form != FORM_UNIT) {
		/* 1/L and 1/l do not wait for sin and cos: two multiplications
		   after them, where two divisions would be; computed first, so that
		   they are printed before the call */
		int one = tree_const_si(&c->t, 1);
		kf = tree_div(&c->t, one, kf);
		sf = tree_div(&c->t, one, sf);
		tree_name(&c->t, kf, "iL");
		tree_name(&c->t, sf, "il");
		iL = kf;
	}

	if (relative)
		bind_relative(c);
	theta = tree_param(&c->t, "theta", -1);
	rotation_factors(c, theta, kf, sf, &K, &S);
	tree_name(&c->t, S, "St");
	tree_name(&c->t, K, "Kt");
	if (c->fn->batch && (c->style == STYLE_FAST || fn_double_word(c->fn, c->style, c->prec))) {
		/* p' = p + D (p - P1), D = R - I computed once: nine products a
		   point, where the cross products below take fifteen; in
		   double-word (the accurate style in double and long double),
		   p - P1 exact and each point rounded once */
		static const int abs_[3] = {V_x, V_y, V_z}, rel_[3] = {V_X, V_Y, V_Z};
		int D[3][3], failed = 0;
		for (int i = 0; i < 3; i++)
			for (int j = 0; j < 3; j++) {
				D[i][j] = entry_accurate_e0(c, c->d->line[i][j], K, S, 0, 0);
				failed |= D[i][j] < 0;
			}
		for (int i = 0; i < 3 && !failed; i++) {
			int sum = tree_mul(&c->t, D[i][0], c->bind[rel_[0]]);
			sum = tree_add(&c->t, sum, tree_mul(&c->t, D[i][1], c->bind[rel_[1]]));
			sum = tree_add(&c->t, sum, tree_mul(&c->t, D[i][2], c->bind[rel_[2]]));
			c->root[i] = tree_add(&c->t, c->bind[abs_[i]], sum);
		}
		if (!failed)
			return;
		for (int e = 0; e < c->nout; e++)
			c->root[e] = -1;
	} else if (c->fn->batch) {
		/* the accurate style in float, evaluated in plain double:
		   p' = p + St (d x q) + (Kt d) x (d x q), q = p - P1 and d the
		   scaled direction: (R - I) q as two cross products, so that a
		   point whose q is exactly parallel to d (d x q is then exactly
		   zero, its two products being the same real number rounded) is
		   left exactly where it is */
		static const int abs_[3] = {V_x, V_y, V_z}, rel_[3] = {V_X, V_Y, V_Z}, var[3] = {V_u, V_v, V_w};
		int d[3], q[3], cr[3], e[3];
		for (int i = 0; i < 3; i++) {
			d[i] = c->bind[var[i]];
			q[i] = c->bind[rel_[i]];
			e[i] = tree_mul(&c->t, K, d[i]);
		}
		for (int i = 0; i < 3; i++) {
			int p = tree_mul(&c->t, d[(i + 1) % 3], q[(i + 2) % 3]);
			int m = tree_mul(&c->t, d[(i + 2) % 3], q[(i + 1) % 3]);
			cr[i] = tree_sub(&c->t, p, m);
		}
		for (int i = 0; i < 3; i++) {
			int p = tree_mul(&c->t, e[(i + 1) % 3], cr[(i + 2) % 3]);
			int m = tree_mul(&c->t, e[(i + 2) % 3], cr[(i + 1) % 3]);
			int ec = tree_sub(&c->t, p, m);
			c->root[i] = tree_add(&c->t, c->bind[abs_[i]],
					      tree_add(&c->t, tree_mul(&c->t, S, cr[i]), ec));
		}
		return;
	}
	/* The fast style's derivatives in two passes: what its plain
	   arithmetic computes (the point, R and I - R), then, from the
	   positions scaled as the accurate style scales them, the others,
	   which the emitter prints in double-word arithmetic (emit.c,
	   fast_derived_dd), whose low parts must stay normal */
	two_pass = c->style == STYLE_FAST && fn_is_derivative(c->fn);
	for (int pass = 0; pass < 1 + two_pass; pass++) {
		if (pass == 1 && (ps = scale_positions(c)) >= 0 && relative)
			bind_relative(c);
		for (int e = 0; e < c->nout && !c->fn->batch; e++) {
			int derived = fn_output_derived(c, e);
			if (two_pass && derived != pass)
				continue;
			if (derived && il < 0)    /* 1/l, once */
				il = c->style == STYLE_FAST ? sf : tree_div(&c->t, tree_const_si(&c->t, 1), sf);
			c->root[e] = derived ? entry_derived(c, c->target[e], il, iL, relative)
					     : entry_accurate(c, c->target[e], K, S, relative);
			/* what the positions scaled, unscaled: exact but where the
			   result is subnormal, rounded once there */
			if (ps >= 0 && c->root[e] >= 0 && tree_value(&c->t, c->root[e])
			    && poly_has_var(tree_value(&c->t, c->root[e])->num, V_kappa))
				c->root[e] = tree_div(&c->t, c->root[e], ps);
		}
	}
	if (c->fn->batch || any_failed(c))
		build_unsimplified(c, given, tree_sub(&c->t, tree_const_si(&c->t, 1), K), S);
}

static void build_paper(fn_ctx_t *c)
{
	int C, S, K, L = -1, l = -1, dir[3], u, v, w;
	bind_params(c, dir);
	u = dir[0], v = dir[1], w = dir[2];
	if (c->fn->form != FORM_UNIT) {
		rat_t val;
		rat_init(val);
		int uu = tree_mul(&c->t, u, u), vv = tree_mul(&c->t, v, v), ww = tree_mul(&c->t, w, w);
		L = tree_add(&c->t, tree_add(&c->t, uu, vv), ww);
		rat_set_var(val, V_l);
		rat_mul(val, val, val);
		tree_declare(&c->t, L, val);           /* L = l^2 */
		tree_name(&c->t, L, "L");
		rat_set_var(val, V_l);
		l = tree_call_valued(&c->t, "sqrt", L, -1, val);
		tree_name(&c->t, l, "l");
		rat_clear(val);
	}
	{
		int theta = tree_param(&c->t, "theta", -1);
		C = tree_call(&c->t, "cos", theta, V_C);
		S = tree_call(&c->t, "sin", theta, V_S);
		K = tree_sub(&c->t, tree_const_si(&c->t, 1), C);
		tree_name(&c->t, C, "C");
		tree_name(&c->t, S, "S");
		tree_name(&c->t, K, "K");
	}
	if (c->fn->batch) {
		/* p' = M (x, y, z, 1), M computed once */
		static const int abs_[3] = {V_x, V_y, V_z};
		int M[3][4], failed = 0;
		for (int i = 0; i < 3; i++)
			for (int j = 0; j < 4; j++) {
				M[i][j] = entry_paper(c, c->d->line[i][j], C, S, K, L, l);
				failed |= M[i][j] < 0;
			}
		for (int i = 0; i < 3 && !failed; i++) {
			int sum = tree_mul(&c->t, M[i][0], c->bind[abs_[0]]);
			sum = tree_add(&c->t, sum, tree_mul(&c->t, M[i][1], c->bind[abs_[1]]));
			sum = tree_add(&c->t, sum, tree_mul(&c->t, M[i][2], c->bind[abs_[2]]));
			c->root[i] = tree_add(&c->t, sum, M[i][3]);
		}
		if (!failed)
			return;
		build_unsimplified(c, (int[3]){u, v, w}, C, S);
		return;
	}
	for (int e = 0; e < c->nout; e++)
		c->root[e] = entry_paper(c, c->target[e], C, S, K, L, l);
	if (any_failed(c))
		build_unsimplified(c, (int[3]){u, v, w}, C, S);
}

/* The elementary rotations, their products, the step matrices and the data
   file's own products: each entry as its polynomial over its monomial
   denominator, with the angles' cosines and sines, r = hypot(u, v) and
   l = hypot(r, w) computed once where the entries use them (in
   double-word, fn_double_word, r and l as square roots of sums of exact
   squares). */
static void build_entries(fn_ctx_t *c)
{
	const char *names[FN_MAX_PARAMS];
	int n = fn_params(c->fn, names), uses_r = 0, uses_l = 0, dd = fn_double_word(c->fn, c->style, c->prec);
	for (int e = 0; e < c->nout; e++) {
		uses_r |= poly_has_var(c->target[e]->num, V_r) || c->target[e]->den.e[V_r];
		uses_l |= poly_has_var(c->target[e]->num, V_l) || c->target[e]->den.e[V_l];
	}
	for (int i = 0; i < n; i++) {
		const param_t *p = param_by_name(names[i]);
		if (p->role == ROLE_ANGLE) {
			int a = tree_param(&c->t, p->name, -1);
			char buf[8];
			c->bind[p->var] = tree_call(&c->t, c->fn->degrees ? "cosd" : "cos", a, p->var);
			c->bind[p->var + 1] = tree_call(&c->t, c->fn->degrees ? "sind" : "sin", a, p->var + 1);
			snprintf(buf, sizeof buf, "c%c", p->name[0]);
			tree_name(&c->t, c->bind[p->var], buf);
			snprintf(buf, sizeof buf, "s%c", p->name[0]);
			tree_name(&c->t, c->bind[p->var + 1], buf);
		} else {
			param(c, p->name, p->var);
		}
	}
	/* An entry of a matrix that reads what the function does not take (a
	   data file's R_y reading u) has no value to print: said here, with
	   the entry, before r and l are made of a direction there is not (as
	   horner() would say it of the others). */
	for (int e = 0; e < c->nout; e++)
		for (int v = 0; v < NVARS; v++) {
			int given = v == V_r ? c->bind[V_u] >= 0 && c->bind[V_v] >= 0
				  : v == V_l ? c->bind[V_u] >= 0 && c->bind[V_v] >= 0 && c->bind[V_w] >= 0
				  : c->bind[v] >= 0;
			if (!given && (poly_has_var(c->target[e]->num, v) || c->target[e]->den.e[v]))
				fatal("its entry %d,%d uses the symbol %s, which no parameter of the function gives (%s)",
				      c->cols ? e / c->cols + 1 : e + 1, c->cols ? e % c->cols + 1 : 1, var_name(v),
				      c->fn->params);
		}
	if (uses_r || uses_l) {
		/* the entries are of degree 0 in the direction: scaled, exactly,
		   it can be anything finite */
		int dir[3] = {c->bind[V_u], c->bind[V_v], c->bind[V_w]}, tau, scaled;
		rat_t val;
		rat_init(val);
		scaled = dir[2] >= 0 && scale_direction(c, dir, uses_l ? 3 : 2, &tau) >= 0;
		if (scaled)
			for (int k = 0; k < 3; k++)
				c->bind[V_u + k] = dir[k];
		rat_set_var(val, V_r);
		if (scaled)
			times_scale(val, tau);
		if (dd) {
			/* in double-word: r = sqrt(u^2 + v^2), l = sqrt(u^2 + v^2 + w^2),
			   the sums of exact squares */
			/* one node after the other: not in the order a compiler
			   evaluates arguments in */
			int uu = tree_mul(&c->t, c->bind[V_u], c->bind[V_u]);
			int vv = tree_mul(&c->t, c->bind[V_v], c->bind[V_v]);
			int r2 = tree_add(&c->t, uu, vv);
			declare_square(c, r2, val);
			c->bind[V_r] = tree_call_valued(&c->t, "sqrt", r2, -1, val);
			if (uses_l) {
				int ww = tree_mul(&c->t, c->bind[V_w], c->bind[V_w]);
				int l2 = tree_add(&c->t, r2, ww);
				rat_set_var(val, V_l);
				if (scaled)
					times_scale(val, tau);
				declare_square(c, l2, val);
				c->bind[V_l] = tree_call_valued(&c->t, "sqrt", l2, -1, val);
			}
		} else {
			c->bind[V_r] = tree_call_valued(&c->t, "hypot", c->bind[V_u], c->bind[V_v], val);    /* r^2 = u^2 + v^2 */
			if (uses_l) {
				rat_set_var(val, V_l);
				if (scaled)
					times_scale(val, tau);
				c->bind[V_l] = tree_call_valued(&c->t, "hypot", c->bind[V_r], c->bind[V_w], val);
			}
		}
		tree_name(&c->t, c->bind[V_r], "r");
		if (uses_l)
			tree_name(&c->t, c->bind[V_l], "l");
		rat_clear(val);
	}
	entries_as_written(c);
}

int fn_data_line(const fn_ctx_t *c)
{
	const article_t *art = &c->d->art;
	if (c->fn->product && article_find_product(art, c->fn->product) >= 0)
		return art->product[article_find_product(art, c->fn->product)].line;
	if (c->fn->matrix && article_find_matrix(art, c->fn->matrix) >= 0)
		return art->matrix[article_find_matrix(art, c->fn->matrix)].line;
	return 1;
}

void fn_goal(rat_ptr want, const fn_ctx_t *c, int e)
{
	if (c->style != STYLE_PAPER && c->fn->build == BUILD_ROTATION && !c->fn->degrees)
		to_half_angle(want, c->goal[e], c->rel);
	else
		rat_set(want, c->goal[e]);
	rat_normalize(want, c->rel);
}

/* Every output's value must equal its product, modulo the relations. */
int fn_prove(fn_ctx_t *c, proof_log_t *log)
{
	int bad = c->t.failed, first = -1, count = 0;
	rat_t want, diff, shown;
	rat_init(want);
	rat_init(diff);
	rat_init(shown);
	for (int e = 0; e < c->nout; e++) {
		rat_srcptr value = tree_value(&c->t, c->root[e]);
		fn_goal(want, c, e);
		if (!value) {
			error_at(NULL, 0, "%s: output %d has no symbolic value", c->name, e);
			bad = 1;
			continue;
		}
		rat_sub(diff, value, want);
		rat_normalize(diff, c->rel);
		if (!poly_is_zero(diff->num)) {
			if (first < 0) {
				first = e;
				rat_set(shown, diff);
			}
			count++;
			bad = 1;
		}
	}
	if (first >= 0) {
		/* the first output that fails, its remainder shortened, at the
		   data file's line of its product */
		error_at(c->d->art.file, fn_data_line(c), "%s: output %d%s is not its product; remainder: ",
			 c->name, first, count > 1 ? " (and more)" : "");
		fputs("    ", stderr);
		rat_fprint_short(stderr, shown, 240);
		fputc('\n', stderr);
	}
	rat_clear(shown);
	if (log) {
		const char *what = "emitted %s = its product (%d outputs, %s relations)";
		if (bad) {
			char buf[200];
			snprintf(buf, sizeof buf, "emitted %.100s = its product", c->name);
			proof_log_fail(log, c->d->art.file, fn_data_line(c), buf);
		}
		log->proved += !bad;
		if (log->out) {
			fputs(bad ? "NOT PROVED: " : "proved: ", log->out);
			fprintf(log->out, what, c->name, c->nout, c->rel->name);
			fputc('\n', log->out);
		}
	}
	rat_clear(want);
	rat_clear(diff);
	return !bad;
}

void fn_build(fn_ctx_t *c, derivation_t *d, const fn_spec_t *fn, style_t style, prec_id prec,
	      const char *name)
{
	memset(c, 0, sizeof *c);
	c->cos_node = c->raw_K = c->raw_S = c->sigma = c->tau = c->l_node = -1;
	c->d = d;
	c->fn = fn;
	c->style = style;
	c->prec = prec;
	c->fma = fn_fma(style, prec);
	c->rel = fn->form == FORM_UNIT ? &d->unit : fn_has_role(fn, ROLE_SECOND_POINT) ? &d->two_point
										: &d->general;
	for (int v = 0; v < NVARS; v++)
		c->bind[v] = -1;
	for (int e = 0; e < FN_MAX_OUT; e++) {
		rat_init(c->target[e]);
		rat_init(c->goal[e]);
	}
	tree_init(&c->t, c->rel);
	{
		/* a fatal error names the data file's line the function comes from */
		static char what[128];
		int line = 0;
		if (fn->product && article_find_product(&d->art, fn->product) >= 0)
			line = d->art.product[article_find_product(&d->art, fn->product)].line;
		else if (fn->matrix && article_find_matrix(&d->art, fn->matrix) >= 0)
			line = d->art.matrix[article_find_matrix(&d->art, fn->matrix)].line;
		snprintf(what, sizeof what, "function %.100s", fn->name);
		error_context(d->art.file, line, what);
	}
	set_targets(c);
	if (fn->build == BUILD_ENTRIES)
		build_entries(c);
	else if (style != STYLE_PAPER)
		build_accurate(c);
	else
		build_paper(c);
	error_context(NULL, 0, NULL);
	if (name) {
		c->name = xstrdup(name);
	} else {
		size_t n = strlen(fn->name) + 32;
		c->name = xmalloc(n);
		snprintf(c->name, n, "axisrot_%s%s%s", style_infix(style), fn->name,
			 precs[prec].suffix);
	}
}

void fn_release(fn_ctx_t *c)
{
	tree_clear(&c->t);
	free(c->name);
	for (int e = 0; e < FN_MAX_OUT; e++) {
		rat_clear(c->target[e]);
		rat_clear(c->goal[e]);
	}
}
