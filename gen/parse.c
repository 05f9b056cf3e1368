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
	if (ndefines == MAX_DEFINES)
		fatal("too many defines");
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
	const char *p, *file;
	int line, failed;
} parser_t;

static void fail(parser_t *ps, const char *msg)
{
	if (!ps->failed)
		error_at(ps->file, ps->line, "%s at '%s'", msg, *ps->p ? ps->p : "end of expression");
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
		ps->p++;
		sum(ps, r);
		skip_space(ps);
		if (*ps->p != ')')
			fail(ps, "expected ')'");
		else
			ps->p++;
	} else if (isdigit((unsigned char)*ps->p)) {
		char *end;
		long n = strtol(ps->p, &end, 10);
		ps->p = end;
		rat_set_si(r, n);
	} else if (isalpha((unsigned char)*ps->p)) {
		char name[32];
		size_t n = 0;
		int v;
		while (isalnum((unsigned char)ps->p[n]) && n < sizeof name - 1) {
			name[n] = ps->p[n];
			n++;
		}
		name[n] = 0;
		for (int d = 0; d < ndefines; d++)
			if (strcmp(defines[d].name, name) == 0) {
				ps->p += n;
				rat_set(r, defines[d].value);
				return;
			}
		v = var_lookup(name);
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
		poly_pow_ui(r->num, r->num, (unsigned long)k);
		for (int i = 0; i < NVARS; i++)
			r->den.e[i] = (unsigned char)(r->den.e[i] * k);
	}
}

static void unary(parser_t *ps, rat_ptr r)
{
	skip_space(ps);
	if (*ps->p == '-') {
		ps->p++;
		unary(ps, r);
		rat_neg(r, r);
	} else {
		power(ps, r);
	}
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
		if (op == '*')
			rat_mul(r, r, t);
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
	parser_t ps = {text, file, line, 0};
	sum(&ps, r);
	skip_space(&ps);
	if (*ps.p && !ps.failed)
		fail(&ps, "unexpected text");
	return !ps.failed;
}
