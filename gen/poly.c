/* SPDX-License-Identifier: MIT */
/* poly -- sparse multivariate polynomials with exact rational coefficients */
#include "poly.h"

#include <stdlib.h>
#include <string.h>

#include "util.h"

int mono_cmp(const mono_t *a, const mono_t *b)
{
	for (int i = 0; i < NVARS; i++)
		if (a->e[i] != b->e[i])
			return a->e[i] < b->e[i] ? -1 : 1;
	return 0;
}

int mono_divides(const mono_t *d, const mono_t *m)
{
	for (int i = 0; i < NVARS; i++)
		if (d->e[i] > m->e[i])
			return 0;
	return 1;
}

int mono_is_one(const mono_t *m)
{
	for (int i = 0; i < NVARS; i++)
		if (m->e[i])
			return 0;
	return 1;
}

static void mono_mul(mono_t *r, const mono_t *a, const mono_t *b)
{
	for (int i = 0; i < NVARS; i++) {
		unsigned s = (unsigned)a->e[i] + b->e[i];
		if (s > 255)
			fatal("exponent overflow");
		r->e[i] = (unsigned char)s;
	}
}

void poly_init(poly_ptr p)
{
	p->t = NULL;
	p->n = p->alloc = 0;
}

static void truncate_to(poly_ptr p, size_t n)
{
	for (size_t i = n; i < p->n; i++)
		mpq_clear(p->t[i].q);
	if (n < p->n)
		p->n = n;
}

void poly_clear(poly_ptr p)
{
	truncate_to(p, 0);
	free(p->t);
	poly_init(p);
}

/* Make room for n terms; new terms have initialized coefficients. */
static void fit(poly_ptr p, size_t n)
{
	if (n > p->alloc) {
		size_t a = p->alloc ? p->alloc * 2 : 4;
		while (a < n)
			a *= 2;
		p->t = xrealloc(p->t, a * sizeof *p->t);
		p->alloc = a;
	}
	for (size_t i = p->n; i < n; i++)
		mpq_init(p->t[i].q);
	p->n = n;
}

void poly_zero(poly_ptr p)
{
	truncate_to(p, 0);
}

void poly_swap(poly_ptr p, poly_ptr a)
{
	poly_struct t = *p;
	*p = *a;
	*a = t;
}

void poly_set(poly_ptr p, poly_srcptr a)
{
	if (p == a)
		return;
	truncate_to(p, 0);
	fit(p, a->n);
	for (size_t i = 0; i < a->n; i++) {
		p->t[i].m = a->t[i].m;
		mpq_set(p->t[i].q, a->t[i].q);
	}
}

void poly_set_term(poly_ptr p, const mono_t *m, const mpq_t q)
{
	truncate_to(p, 0);
	if (mpq_sgn(q) == 0)
		return;
	fit(p, 1);
	p->t[0].m = *m;
	mpq_set(p->t[0].q, q);
}

void poly_set_q(poly_ptr p, const mpq_t q)
{
	mono_t one = {{0}};
	poly_set_term(p, &one, q);
}

void poly_set_si(poly_ptr p, long n)
{
	mpq_t q;
	mpq_init(q);
	mpq_set_si(q, n, 1);
	poly_set_q(p, q);
	mpq_clear(q);
}

void poly_set_var(poly_ptr p, int var)
{
	mono_t m = {{0}};
	mpq_t one;
	m.e[var] = 1;
	mpq_init(one);
	mpq_set_ui(one, 1, 1);
	poly_set_term(p, &m, one);
	mpq_clear(one);
}

static int term_cmp_desc(const void *x, const void *y)
{
	const term_t *a = x, *b = y;
	return mono_cmp(&b->m, &a->m);
}

/* Sort the terms and merge equal monomials, dropping zeros. */
static void canonicalize(poly_ptr p)
{
	size_t k = 0;
	if (p->n > 1)
		qsort(p->t, p->n, sizeof *p->t, term_cmp_desc);
	for (size_t i = 0; i < p->n; i++) {
		if (k > 0 && mono_cmp(&p->t[k - 1].m, &p->t[i].m) == 0) {
			mpq_add(p->t[k - 1].q, p->t[k - 1].q, p->t[i].q);
			continue;
		}
		if (k > 0 && mpq_sgn(p->t[k - 1].q) == 0)
			k--;
		if (k != i) {
			/* swap so every slot keeps an initialized mpq_t */
			term_t t = p->t[k];
			p->t[k] = p->t[i];
			p->t[i] = t;
		}
		k++;
	}
	if (k > 0 && mpq_sgn(p->t[k - 1].q) == 0)
		k--;
	truncate_to(p, k);
}

/* Merge a + sign*b; both sorted.  r may not alias a or b. */
static void merge(poly_ptr r, poly_srcptr a, poly_srcptr b, int sign)
{
	size_t i = 0, j = 0, k = 0;
	truncate_to(r, 0);
	fit(r, a->n + b->n);
	while (i < a->n || j < b->n) {
		int c = i == a->n ? -1 : j == b->n ? 1
			: mono_cmp(&a->t[i].m, &b->t[j].m);
		if (c > 0) {
			r->t[k].m = a->t[i].m;
			mpq_set(r->t[k].q, a->t[i++].q);
		} else if (c < 0) {
			r->t[k].m = b->t[j].m;
			if (sign > 0)
				mpq_set(r->t[k].q, b->t[j++].q);
			else
				mpq_neg(r->t[k].q, b->t[j++].q);
		} else {
			r->t[k].m = a->t[i].m;
			if (sign > 0)
				mpq_add(r->t[k].q, a->t[i++].q, b->t[j++].q);
			else
				mpq_sub(r->t[k].q, a->t[i++].q, b->t[j++].q);
			if (mpq_sgn(r->t[k].q) == 0)
				continue;
		}
		k++;
	}
	truncate_to(r, k);
}

static void add_signed(poly_ptr p, poly_srcptr a, poly_srcptr b, int sign)
{
	poly_t r;
	poly_init(r);
	merge(r, a, b, sign);
	poly_swap(p, r);
	poly_clear(r);
}

void poly_add(poly_ptr p, poly_srcptr a, poly_srcptr b)
{
	add_signed(p, a, b, 1);
}

void poly_sub(poly_ptr p, poly_srcptr a, poly_srcptr b)
{
	add_signed(p, a, b, -1);
}

void poly_neg(poly_ptr p, poly_srcptr a)
{
	poly_set(p, a);
	for (size_t i = 0; i < p->n; i++)
		mpq_neg(p->t[i].q, p->t[i].q);
}

void poly_diff(poly_ptr p, poly_srcptr a, int var)
{
	poly_t r, t;
	mpq_t q;
	poly_init(r);
	poly_init(t);
	mpq_init(q);
	for (size_t i = 0; i < a->n; i++) {
		mono_t m = a->t[i].m;
		if (!m.e[var])
			continue;
		mpq_set_ui(q, m.e[var], 1);
		mpq_mul(q, q, a->t[i].q);
		m.e[var]--;
		poly_set_term(t, &m, q);
		poly_add(r, r, t);
	}
	poly_swap(p, r);
	poly_clear(r);
	poly_clear(t);
	mpq_clear(q);
}

void poly_mul(poly_ptr p, poly_srcptr a, poly_srcptr b)
{
	poly_t r;
	size_t k = 0;
	poly_init(r);
	fit(r, a->n * b->n);
	for (size_t i = 0; i < a->n; i++)
		for (size_t j = 0; j < b->n; j++, k++) {
			mono_mul(&r->t[k].m, &a->t[i].m, &b->t[j].m);
			mpq_mul(r->t[k].q, a->t[i].q, b->t[j].q);
		}
	canonicalize(r);
	poly_swap(p, r);
	poly_clear(r);
}

void poly_mul_q(poly_ptr p, poly_srcptr a, const mpq_t q)
{
	if (mpq_sgn(q) == 0) {
		poly_zero(p);
		return;
	}
	poly_set(p, a);
	for (size_t i = 0; i < p->n; i++)
		mpq_mul(p->t[i].q, p->t[i].q, q);
}

void poly_mul_si(poly_ptr p, poly_srcptr a, long n)
{
	mpq_t q;
	mpq_init(q);
	mpq_set_si(q, n, 1);
	poly_mul_q(p, a, q);
	mpq_clear(q);
}

void poly_mul_mono(poly_ptr p, poly_srcptr a, const mono_t *m)
{
	poly_set(p, a);
	for (size_t i = 0; i < p->n; i++)
		mono_mul(&p->t[i].m, &p->t[i].m, m);
}

void poly_pow_ui(poly_ptr p, poly_srcptr a, unsigned long k)
{
	poly_t r, base;
	poly_init(r);
	poly_init(base);
	poly_set_si(r, 1);
	poly_set(base, a);
	while (k) {
		if (k & 1)
			poly_mul(r, r, base);
		k >>= 1;
		if (k)
			poly_mul(base, base, base);
	}
	poly_swap(p, r);
	poly_clear(r);
	poly_clear(base);
}

int poly_is_zero(poly_srcptr p)
{
	return p->n == 0;
}

int poly_is_const(poly_srcptr p)
{
	return p->n == 0 || (p->n == 1 && mono_is_one(&p->t[0].m));
}

int poly_equal(poly_srcptr a, poly_srcptr b)
{
	if (a->n != b->n)
		return 0;
	for (size_t i = 0; i < a->n; i++)
		if (mono_cmp(&a->t[i].m, &b->t[i].m) != 0
		    || !mpq_equal(a->t[i].q, b->t[i].q))
			return 0;
	return 1;
}

int poly_deg(poly_srcptr p, int var)
{
	int d = p->n ? 0 : -1;
	for (size_t i = 0; i < p->n; i++)
		if (p->t[i].m.e[var] > d)
			d = p->t[i].m.e[var];
	return d;
}

int poly_has_var(poly_srcptr p, int var)
{
	return poly_deg(p, var) > 0;
}

void poly_subst(poly_ptr p, poly_srcptr a, int var, poly_srcptr s)
{
	int deg = poly_deg(a, var);
	poly_t r, c;
	if (deg <= 0) {
		poly_set(p, a);
		return;
	}
	poly_init(r);
	poly_init(c);
	/* Horner in var: r = (...(c_deg s + c_{deg-1}) s + ...) + c_0 */
	for (int k = deg; k >= 0; k--) {
		poly_mul(r, r, s);
		poly_coeff(c, a, var, k);
		poly_add(r, r, c);
	}
	poly_swap(p, r);
	poly_clear(r);
	poly_clear(c);
}

void poly_coeff(poly_ptr p, poly_srcptr a, int var, int k)
{
	poly_t r;
	size_t n = 0;
	poly_init(r);
	fit(r, a->n);
	for (size_t i = 0; i < a->n; i++)
		if (a->t[i].m.e[var] == k) {
			r->t[n].m = a->t[i].m;
			r->t[n].m.e[var] = 0;
			mpq_set(r->t[n].q, a->t[i].q);
			n++;
		}
	truncate_to(r, n);
	canonicalize(r);
	poly_swap(p, r);
	poly_clear(r);
}

void poly_reduce_square(poly_ptr p, poly_srcptr a, int var, poly_srcptr rhs)
{
	int deg = poly_deg(a, var);
	poly_t r, even, odd, c, pw;
	if (deg < 2) {
		poly_set(p, a);
		return;
	}
	poly_init(r);
	poly_init(c);
	poly_init(pw);
	poly_init(even);
	poly_init(odd);
	/* a = sum_k c_k var^k = sum_j (c_2j + c_2j+1 var) rhs^j */
	poly_set_si(pw, 1);
	for (int k = 0; k <= deg; k += 2) {
		poly_coeff(even, a, var, k);
		poly_coeff(odd, a, var, k + 1);
		if (!poly_is_zero(odd)) {
			mono_t m = {{0}};
			m.e[var] = 1;
			poly_mul_mono(odd, odd, &m);
			poly_add(even, even, odd);
		}
		poly_mul(c, even, pw);
		poly_add(r, r, c);
		poly_mul(pw, pw, rhs);
	}
	poly_swap(p, r);
	poly_clear(r);
	poly_clear(c);
	poly_clear(pw);
	poly_clear(even);
	poly_clear(odd);
}

int poly_divexact(poly_ptr q, poly_srcptr a, poly_srcptr d)
{
	poly_t rem, quo, t, lt;
	mono_t m;
	mpq_t c;
	int ok = 1;
	if (poly_is_zero(d))
		fatal("division by the zero polynomial");
	poly_init(rem);
	poly_init(quo);
	poly_init(t);
	poly_init(lt);
	mpq_init(c);
	poly_set(rem, a);
	while (!poly_is_zero(rem)) {
		const mono_t *ra = &rem->t[0].m, *da = &d->t[0].m;
		if (!mono_divides(da, ra)) {
			ok = 0;
			break;
		}
		for (int i = 0; i < NVARS; i++)
			m.e[i] = (unsigned char)(ra->e[i] - da->e[i]);
		mpq_div(c, rem->t[0].q, d->t[0].q);
		poly_set_term(lt, &m, c);
		poly_add(quo, quo, lt);
		poly_mul(t, lt, d);
		poly_sub(rem, rem, t);
	}
	if (ok)
		poly_swap(q, quo);
	poly_clear(rem);
	poly_clear(quo);
	poly_clear(t);
	poly_clear(lt);
	mpq_clear(c);
	return ok;
}

void poly_mono_gcd(mono_t *g, poly_srcptr p)
{
	memset(g, 0, sizeof *g);
	if (p->n == 0)
		return;
	*g = p->t[0].m;
	for (size_t i = 1; i < p->n; i++)
		for (int v = 0; v < NVARS; v++)
			if (p->t[i].m.e[v] < g->e[v])
				g->e[v] = p->t[i].m.e[v];
}

void poly_div_mono(poly_ptr p, poly_srcptr a, const mono_t *m)
{
	poly_set(p, a);
	for (size_t i = 0; i < p->n; i++)
		for (int v = 0; v < NVARS; v++) {
			if (p->t[i].m.e[v] < m->e[v])
				fatal("poly_div_mono: monomial does not divide");
			p->t[i].m.e[v] = (unsigned char)(p->t[i].m.e[v] - m->e[v]);
		}
}

unsigned long poly_hash(poly_srcptr p)
{
	unsigned long h = 1469598103UL + p->n;
	for (size_t i = 0; i < p->n; i++) {
		for (int v = 0; v < NVARS; v++)
			h = h * 31 + p->t[i].m.e[v];
		h = h * 131 + mpz_get_ui(mpq_numref(p->t[i].q))
		    + (unsigned long)mpq_sgn(p->t[i].q);
		h = h * 137 + mpz_get_ui(mpq_denref(p->t[i].q));
	}
	return h;
}

void poly_fprint(FILE *out, poly_srcptr p)
{
	if (p->n == 0) {
		fputc('0', out);
		return;
	}
	for (size_t i = 0; i < p->n; i++) {
		const term_t *t = &p->t[i];
		int one = mono_is_one(&t->m), first = 1;
		mpq_t absq;
		mpq_init(absq);
		mpq_abs(absq, t->q);
		if (mpq_sgn(t->q) < 0)
			fputs(i ? " - " : "-", out);
		else if (i)
			fputs(" + ", out);
		if (one || mpq_cmp_ui(absq, 1, 1) != 0) {
			mpq_out_str(out, 10, absq);
			first = 0;
		}
		for (int v = 0; v < NVARS; v++) {
			if (!t->m.e[v])
				continue;
			fprintf(out, "%s%s", first ? "" : "*", var_name(v));
			if (t->m.e[v] > 1)
				fprintf(out, "^%d", t->m.e[v]);
			first = 0;
		}
		mpq_clear(absq);
	}
}
