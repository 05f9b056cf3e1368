/* SPDX-License-Identifier: MIT */
#define _POSIX_C_SOURCE 200809L   /* open_memstream */
/* rat -- rational expressions over a monomial, and their normal forms
   modulo the side relations of the derivation */
#include "rat.h"

#include <stdlib.h>

#include <string.h>

#include "util.h"

/* var^2 -> c + sum of sign_i * v_i^2, the list ended by a zero sign. */
static void add_rule(rel_t *rel, int var, long c, const int *squares)
{
	poly_ptr rhs = rel->rule_rhs[rel->nrules];
	poly_t t;
	poly_init(rhs);
	poly_init(t);
	poly_set_si(rhs, c);
	for (const int *p = squares; p[0]; p += 2) {
		poly_set_var(t, p[1]);
		poly_mul(t, t, t);
		poly_mul_si(t, t, p[0]);
		poly_add(rhs, rhs, t);
	}
	rel->rule_var[rel->nrules++] = var;
	poly_clear(t);
}

/* sin^2 = 1 - cos^2 for every angle; sin is reduced, except for the half
   angle, where cos(theta/2) is (the accurate style is a polynomial in
   sin(theta/2)). */
static void add_circles(rel_t *rel)
{
	static const int pairs[][2] = {
		{V_S, V_C}, {V_ch, V_sh}, {V_Sa, V_Ca}, {V_Sb, V_Cb},
		{V_Sg, V_Cg}, {V_St, V_Ct},
	};
	for (size_t i = 0; i < sizeof pairs / sizeof pairs[0]; i++) {
		int sq[] = {-1, pairs[i][1], 0};
		add_rule(rel, pairs[i][0], 1, sq);
	}
}

void rel_init_general(rel_t *rel)
{
	memset(rel, 0, sizeof *rel);
	rel->name = "general";
	add_rule(rel, V_r, 0, (const int[]){1, V_u, 1, V_v, 0});
	add_rule(rel, V_l, 0, (const int[]){1, V_u, 1, V_v, 1, V_w, 0});
	add_circles(rel);
}

void rel_init_two_point(rel_t *rel)
{
	static const int p1[3] = {V_a, V_b, V_c}, p2[3] = {V_d, V_e, V_f};
	poly_t t, s;
	memset(rel, 0, sizeof *rel);
	rel->name = "two-point";
	poly_init(t);
	poly_init(s);
	for (int k = 0; k < 2; k++) {
		poly_ptr rhs = rel->rule_rhs[k];
		poly_init(rhs);
		for (int i = 0; i < 2 + k; i++) {
			poly_set_var(t, p2[i]);
			poly_set_var(s, p1[i]);
			poly_sub(t, t, s);
			poly_mul(t, t, t);
			poly_add(rhs, rhs, t);
		}
		rel->rule_var[k] = k == 0 ? V_r : V_l;
	}
	rel->nrules = 2;
	add_circles(rel);
	poly_clear(t);
	poly_clear(s);
}

void rel_init_unit(rel_t *rel)
{
	memset(rel, 0, sizeof *rel);
	rel->name = "unit";
	rel->subst_var[0] = V_l;
	poly_init(rel->subst_val[0]);
	poly_set_si(rel->subst_val[0], 1);
	rel->nsubst = 1;
	add_rule(rel, V_r, 0, (const int[]){1, V_u, 1, V_v, 0});
	add_circles(rel);
	add_rule(rel, V_w, 1, (const int[]){-1, V_u, -1, V_v, 0});
}

void rel_clear(rel_t *rel)
{
	for (int i = 0; i < rel->nsubst; i++)
		poly_clear(rel->subst_val[i]);
	for (int i = 0; i < rel->nrules; i++)
		poly_clear(rel->rule_rhs[i]);
	rel->nsubst = rel->nrules = 0;
}

void rat_init(rat_ptr r)
{
	poly_init(r->num);
	memset(&r->den, 0, sizeof r->den);
}

void rat_clear(rat_ptr r)
{
	poly_clear(r->num);
}

void rat_set(rat_ptr r, rat_srcptr a)
{
	poly_set(r->num, a->num);
	r->den = a->den;
}

void rat_swap(rat_ptr r, rat_ptr a)
{
	mono_t d = r->den;
	poly_swap(r->num, a->num);
	r->den = a->den;
	a->den = d;
}

void rat_set_si(rat_ptr r, long n)
{
	poly_set_si(r->num, n);
	memset(&r->den, 0, sizeof r->den);
}

void rat_set_var(rat_ptr r, int var)
{
	poly_set_var(r->num, var);
	memset(&r->den, 0, sizeof r->den);
}

void rat_set_poly(rat_ptr r, poly_srcptr p)
{
	poly_set(r->num, p);
	memset(&r->den, 0, sizeof r->den);
}

/* Bring a and b over the least common denominator: na/den + sign nb/den. */
static void add_signed(rat_ptr r, rat_srcptr a, rat_srcptr b, int sign)
{
	mono_t lcm, fa, fb;
	poly_t ta, tb;
	for (int i = 0; i < NVARS; i++) {
		unsigned char ea = a->den.e[i], eb = b->den.e[i];
		lcm.e[i] = ea > eb ? ea : eb;
		fa.e[i] = (unsigned char)(lcm.e[i] - ea);
		fb.e[i] = (unsigned char)(lcm.e[i] - eb);
	}
	poly_init(ta);
	poly_init(tb);
	poly_mul_mono(ta, a->num, &fa);
	poly_mul_mono(tb, b->num, &fb);
	if (sign > 0)
		poly_add(r->num, ta, tb);
	else
		poly_sub(r->num, ta, tb);
	r->den = lcm;
	poly_clear(ta);
	poly_clear(tb);
}

void rat_add(rat_ptr r, rat_srcptr a, rat_srcptr b)
{
	add_signed(r, a, b, 1);
}

void rat_sub(rat_ptr r, rat_srcptr a, rat_srcptr b)
{
	add_signed(r, a, b, -1);
}

void rat_neg(rat_ptr r, rat_srcptr a)
{
	poly_neg(r->num, a->num);
	r->den = a->den;
}

void rat_mul(rat_ptr r, rat_srcptr a, rat_srcptr b)
{
	mono_t d;
	for (int i = 0; i < NVARS; i++) {
		unsigned s = (unsigned)a->den.e[i] + b->den.e[i];
		if (s > 255)
			fatal("exponent overflow");
		d.e[i] = (unsigned char)s;
	}
	poly_mul(r->num, a->num, b->num);
	r->den = d;
}

int rat_div(rat_ptr r, rat_srcptr a, rat_srcptr b)
{
	mpq_t inv;
	poly_t t;
	mono_t d;
	if (b->num->n != 1)
		return 0;
	mpq_init(inv);
	poly_init(t);
	mpq_inv(inv, b->num->t[0].q);
	poly_mul_mono(t, a->num, &b->den);
	poly_mul_q(t, t, inv);
	for (int i = 0; i < NVARS; i++) {
		unsigned s = (unsigned)a->den.e[i] + b->num->t[0].m.e[i];
		if (s > 255)
			fatal("exponent overflow");
		d.e[i] = (unsigned char)s;
	}
	poly_swap(r->num, t);
	r->den = d;
	poly_clear(t);
	mpq_clear(inv);
	return 1;
}

void rat_subst(rat_ptr r, rat_srcptr a, int var, rat_srcptr s)
{
	/* a = sum_k c_k var^k over D; with var = n/m:
	   sum_k c_k n^k m^(deg-k) / (D m^deg) */
	int deg = poly_deg(a->num, var);
	poly_t acc, c, np, mp, t;
	mono_t d = a->den;
	if (a->den.e[var])
		fatal("rat_subst: %s occurs in a denominator", var_name(var));
	if (deg <= 0) {
		rat_set(r, a);
		return;
	}
	poly_init(acc);
	poly_init(c);
	poly_init(np);
	poly_init(mp);
	poly_init(t);
	for (int k = 0; k <= deg; k++) {
		poly_coeff(c, a->num, var, k);
		poly_pow_ui(np, s->num, (unsigned long)k);
		poly_set_si(mp, 1);
		poly_mul_mono(mp, mp, &s->den);
		poly_pow_ui(mp, mp, (unsigned long)(deg - k));
		poly_mul(t, c, np);
		poly_mul(t, t, mp);
		poly_add(acc, acc, t);
	}
	for (int i = 0; i < NVARS; i++) {
		unsigned e = (unsigned)d.e[i] + (unsigned)deg * s->den.e[i];
		if (e > 255)
			fatal("exponent overflow");
		d.e[i] = (unsigned char)e;
	}
	poly_swap(r->num, acc);
	r->den = d;
	poly_clear(acc);
	poly_clear(c);
	poly_clear(np);
	poly_clear(mp);
	poly_clear(t);
}

static void reduce(poly_ptr p, const rel_t *rel)
{
	for (int i = 0; i < rel->nsubst; i++)
		poly_subst(p, p, rel->subst_var[i], rel->subst_val[i]);
	for (int i = 0; i < rel->nrules; i++)
		poly_reduce_square(p, p, rel->rule_var[i], rel->rule_rhs[i]);
}

void rat_normalize(rat_ptr r, const rel_t *rel)
{
	mono_t g;
	poly_t q;
	for (int i = 0; i < rel->nsubst; i++)
		r->den.e[rel->subst_var[i]] = 0;   /* substituted by 1 */
	reduce(r->num, rel);
	if (poly_is_zero(r->num)) {
		memset(&r->den, 0, sizeof r->den);
		return;
	}
	poly_init(q);
	for (int progress = 1; progress;) {
		progress = 0;
		/* common variables */
		poly_mono_gcd(&g, r->num);
		for (int i = 0; i < NVARS; i++)
			if (g.e[i] > r->den.e[i])
				g.e[i] = r->den.e[i];
		if (!mono_is_one(&g)) {
			poly_div_mono(r->num, r->num, &g);
			for (int i = 0; i < NVARS; i++)
				r->den.e[i] = (unsigned char)(r->den.e[i] - g.e[i]);
			progress = 1;
		}
		/* var^2 in the denominator against its right side in the numerator */
		for (int i = 0; i < rel->nrules; i++) {
			int v = rel->rule_var[i];
			if (r->den.e[v] >= 2 && poly_divexact(q, r->num, rel->rule_rhs[i])) {
				poly_swap(r->num, q);
				r->den.e[v] = (unsigned char)(r->den.e[v] - 2);
				reduce(r->num, rel);
				progress = 1;
			}
		}
	}
	poly_clear(q);
}

int rat_is_zero_mod(rat_srcptr a, const rel_t *rel)
{
	poly_t t;
	int z;
	poly_init(t);
	poly_set(t, a->num);
	reduce(t, rel);
	z = poly_is_zero(t);
	poly_clear(t);
	return z;
}

int rat_equal_mod(rat_srcptr a, rat_srcptr b, const rel_t *rel)
{
	rat_t d;
	int z;
	rat_init(d);
	rat_sub(d, a, b);
	z = rat_is_zero_mod(d, rel);
	rat_clear(d);
	return z;
}

int rat_is_const(rat_srcptr a)
{
	return poly_is_const(a->num) && mono_is_one(&a->den);
}

void rat_fprint(FILE *out, rat_srcptr r)
{
	int first = 1;
	if (mono_is_one(&r->den)) {
		poly_fprint(out, r->num);
		return;
	}
	fputc('(', out);
	poly_fprint(out, r->num);
	fputs(")/(", out);
	for (int v = 0; v < NVARS; v++) {
		if (!r->den.e[v])
			continue;
		fprintf(out, "%s%s", first ? "" : "*", var_name(v));
		if (r->den.e[v] > 1)
			fprintf(out, "^%d", r->den.e[v]);
		first = 0;
	}
	fputc(')', out);
}

void rat_fprint_short(FILE *out, rat_srcptr r, size_t max)
{
	char *text = NULL;
	size_t size = 0;
	FILE *mem = open_memstream(&text, &size);
	if (!mem) {
		rat_fprint(out, r);
		return;
	}
	rat_fprint(mem, r);
	fclose(mem);
	if (size <= max)
		fputs(text, out);
	else
		fprintf(out, "%.*s ... (%zu terms, %zu characters in all)", (int)max, text, r->num->n, size);
	free(text);
}
