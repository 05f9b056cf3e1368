/* SPDX-License-Identifier: MIT */
/* horner -- turn a polynomial into code: greedy multivariate Horner form,
   sharing every repeated subexpression through the tree */
#include "horner.h"

#include "util.h"

int apply_sign(tree_t *t, int n, int s)
{
	return s < 0 ? tree_neg(t, n) : n;
}

int signed_sum(tree_t *t, int a, int sa, int b, int sb, int *sign)
{
	if (sa == sb) {
		*sign = sa;
		return tree_add(t, a, b);
	}
	*sign = 1;
	return sa > 0 ? tree_sub(t, a, b) : tree_sub(t, b, a);
}

static int bound(const int *bind, int v)
{
	if (bind[v] < 0)
		fatal("its entries use the symbol %s, which no parameter of the function gives", var_name(v));
	return bind[v];
}

/* |q| * m as a product, left to right in variable order. */
static int monomial(tree_t *t, const term_t *term, const int *bind)
{
	int n = -1;
	mpq_t absq;
	mpq_init(absq);
	mpq_abs(absq, term->q);
	if (mpq_cmp_ui(absq, 1, 1) != 0 || mono_is_one(&term->m))
		n = tree_const_q(t, absq);
	for (int v = 0; v < NVARS; v++)
		for (int k = 0; k < term->m.e[v]; k++) {
			int x = bound(bind, v);
			n = n < 0 ? x : tree_mul(t, n, x);
		}
	mpq_clear(absq);
	return n;
}

int horner_signed(tree_t *t, poly_srcptr p, const int *bind, int *sign)
{
	int count[NVARS] = {0}, best = -1, node, qs, rs;
	poly_t q, r, tmp;
	if (poly_is_zero(p)) {
		*sign = 1;
		return tree_const_si(t, 0);
	}
	if (p->n == 1) {
		*sign = mpq_sgn(p->t[0].q);
		return monomial(t, &p->t[0], bind);
	}
	for (size_t i = 0; i < p->n; i++)
		for (int v = 0; v < NVARS; v++)
			if (p->t[i].m.e[v])
				count[v]++;
	for (int v = 0; v < NVARS; v++)
		if (count[v] > 1 && (best < 0 || count[v] > count[best]))
			best = v;
	poly_init(q);
	poly_init(r);
	poly_init(tmp);
	if (best < 0) {
		/* no variable is shared: a plain sum, first term first */
		int s;
		node = monomial(t, &p->t[0], bind);
		*sign = mpq_sgn(p->t[0].q);
		for (size_t i = 1; i < p->n; i++) {
			int m = monomial(t, &p->t[i], bind);
			node = signed_sum(t, node, *sign, m, mpq_sgn(p->t[i].q), &s);
			*sign = s;
		}
	} else {
		/* p = best * q + r */
		mono_t m = {{0}};
		m.e[best] = 1;
		poly_set(tmp, p);
		poly_coeff(r, tmp, best, 0);
		poly_sub(q, tmp, r);
		poly_div_mono(q, q, &m);
		if (q->n == 1 && mono_is_one(&q->t[0].m) && mpz_cmpabs_ui(mpq_numref(q->t[0].q), 1) == 0
		    && mpz_cmp_ui(mpq_denref(q->t[0].q), 1) == 0) {
			qs = mpq_sgn(q->t[0].q);
			node = bound(bind, best);
		} else {
			node = horner_signed(t, q, bind, &qs);
			node = tree_mul(t, bound(bind, best), node);
		}
		if (poly_is_zero(r)) {
			*sign = qs;
		} else {
			int rn = horner_signed(t, r, bind, &rs);
			node = signed_sum(t, node, qs, rn, rs, sign);
		}
	}
	poly_clear(q);
	poly_clear(r);
	poly_clear(tmp);
	return node;
}

int horner(tree_t *t, poly_srcptr p, const int *bind)
{
	int s, n = horner_signed(t, p, bind, &s);
	return apply_sign(t, n, s);
}
