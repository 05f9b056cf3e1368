/* SPDX-License-Identifier: MIT */
/* parse -- expressions of the data files: rationals, symbols, + - * / ^ */
#include "parse.h"

#include <ctype.h>
#include <stdlib.h>
#include <stdio.h>
#include <string.h>

#include "util.h"

#define MAX_DEFINES 16
static struct {
	char name[32];
	rat_t value;
} defines[MAX_DEFINES];
static int ndefines;

void parse_define(const char *name, rat_srcptr value)
{
	if (ndefines == MAX_DEFINES || strlen(name) >= sizeof defines[0].name)
		fatal("internal: too many defines, or a name too long");
	snprintf(defines[ndefines].name, sizeof defines[ndefines].name, "%s", name);
	rat_init(defines[ndefines].value);
	rat_set(defines[ndefines].value, value);
	ndefines++;
}

void parse_clear_defines(void)
{
	while (ndefines > 0)
		rat_clear(defines[--ndefines].value);
}

typedef struct {
	const char *p, *file, *text;
	int line, failed, depth;
} parser_t;

/* Parentheses and signs nest at most this deep. */
#define MAX_DEPTH 200
/* A symbol's exponent, in any monomial, is at most this. */
#define MAX_EXPONENT 255

static void fail(parser_t *ps, const char *msg)
{
	if (!ps->failed)
		error_at(ps->file, ps->line, "%s in '%.40s%s'%s%.20s%s", msg, ps->text, strlen(ps->text) > 40 ? "..." : "",
			 *ps->p ? ", at '" : " (at its end)", ps->p, *ps->p ? (strlen(ps->p) > 20 ? "...'" : "'") : "");
	ps->failed = 1;
}

static void skip_space(parser_t *ps)
{
	while (*ps->p == ' ' || *ps->p == '\t')
		ps->p++;
}

static void sum(parser_t *ps, rat_ptr r);

static void atom(parser_t *ps, rat_ptr r)
{
	skip_space(ps);
	if (*ps->p == '(') {
		if (++ps->depth > MAX_DEPTH) {
			fail(ps, "parentheses nested more than 200 deep");
			return;
		}
		ps->p++;
		sum(ps, r);
		ps->depth--;
		skip_space(ps);
		if (*ps->p != ')')
			fail(ps, "expected ')'");
		else
			ps->p++;
	} else if (isdigit((unsigned char)*ps->p)) {
		/* an integer, exactly, however long */
		size_t n = strspn(ps->p, "0123456789");
		char *digits = xmalloc(n + 1);
		mpq_t q;
		poly_t p;
		memcpy(digits, ps->p, n);
		digits[n] = 0;
		mpq_init(q);
		poly_init(p);
		mpz_set_str(mpq_numref(q), digits, 10);
		poly_set_q(p, q);
		rat_set_poly(r, p);
		poly_clear(p);
		mpq_clear(q);
		free(digits);
		ps->p += n;
	} else if (isalpha((unsigned char)*ps->p)) {
		size_t n = 0;
		int v;
		char *name;
		while (isalnum((unsigned char)ps->p[n]) || ps->p[n] == '_')
			n++;
		name = xmalloc(n + 1);
		memcpy(name, ps->p, n);
		name[n] = 0;
		for (int d = 0; d < ndefines; d++)
			if (strcmp(defines[d].name, name) == 0) {
				ps->p += n;
				rat_set(r, defines[d].value);
				free(name);
				return;
			}
		v = var_lookup(name);
		free(name);
		if (v < 0) {
			fail(ps, "unknown symbol");
			return;
		}
		ps->p += n;
		rat_set_var(r, v);
	} else {
		fail(ps, "expected a number, a symbol or '('");
	}
}

static void power(parser_t *ps, rat_ptr r)
{
	atom(ps, r);
	skip_space(ps);
	if (*ps->p == '^') {
		char *end;
		long k;
		ps->p++;
		skip_space(ps);
		k = strtol(ps->p, &end, 10);
		if (end == ps->p || k < 0 || k > 64) {
			fail(ps, "expected an exponent from 0 to 64");
			return;
		}
		ps->p = end;
		/* the exponents it makes must fit */
		for (int i = 0; i < NVARS; i++) {
			long most = r->den.e[i];
			for (size_t t = 0; t < r->num->n; t++)
				most = r->num->t[t].m.e[i] > most ? r->num->t[t].m.e[i] : most;
			if (most * k > MAX_EXPONENT) {
				fail(ps, "exponent too large: a symbol's exponent is at most 255");
				return;
			}
		}
		poly_pow_ui(r->num, r->num, (unsigned long)k);
		for (int i = 0; i < NVARS; i++)
			r->den.e[i] = (unsigned char)(r->den.e[i] * k);
	}
}

static void unary(parser_t *ps, rat_ptr r)
{
	skip_space(ps);
	if (*ps->p == '-') {
		if (++ps->depth > MAX_DEPTH) {
			fail(ps, "signs nested more than 200 deep");
			return;
		}
		ps->p++;
		unary(ps, r);
		ps->depth--;
		rat_neg(r, r);
	} else {
		power(ps, r);
	}
}

/* Do the exponents of a * b (sign 1) or a / b (-1) stay within the limit? */
static int exponents_fit(rat_srcptr a, rat_srcptr b, int sign)
{
	for (int i = 0; i < NVARS; i++) {
		int ma = a->den.e[i], mb = b->den.e[i];
		for (size_t t = 0; t < a->num->n; t++)
			ma = a->num->t[t].m.e[i] > ma ? a->num->t[t].m.e[i] : ma;
		for (size_t t = 0; t < b->num->n; t++)
			mb = b->num->t[t].m.e[i] > mb ? b->num->t[t].m.e[i] : mb;
		(void)sign;
		if (ma + mb > MAX_EXPONENT)
			return 0;
	}
	return 1;
}

static void product(parser_t *ps, rat_ptr r)
{
	rat_t t;
	rat_init(t);
	unary(ps, r);
	for (;;) {
		char op;
		skip_space(ps);
		op = *ps->p;
		if (op != '*' && op != '/')
			break;
		ps->p++;
		unary(ps, t);
		if (ps->failed)
			break;
		if (!exponents_fit(r, t, op == '*' ? 1 : -1)) {
			fail(ps, "exponent too large: a symbol's exponent is at most 255");
			break;
		}
		if (op == '*')
			rat_mul(r, r, t);
		else if (poly_is_zero(t->num))
			fail(ps, "division by zero");
		else if (!rat_div(r, r, t))
			fail(ps, "divisor is not a single term");
	}
	rat_clear(t);
}

static void sum(parser_t *ps, rat_ptr r)
{
	rat_t t;
	rat_init(t);
	product(ps, r);
	for (;;) {
		char op;
		skip_space(ps);
		op = *ps->p;
		if (op != '+' && op != '-')
			break;
		ps->p++;
		product(ps, t);
		if (op == '+')
			rat_add(r, r, t);
		else
			rat_sub(r, r, t);
	}
	rat_clear(t);
}

int parse_expr(rat_ptr r, const char *text, const char *file, int line)
{
	parser_t ps = {text, file, text, line, 0, 0};
	sum(&ps, r);
	skip_space(&ps);
	if (*ps.p && !ps.failed)
		fail(&ps, "unexpected text");
	return !ps.failed;
}
