/* SPDX-License-Identifier: MIT */
/* reparse -- the proof of the C printer: the statements printed for a
   tree are read back as C, into a tree of their own, and each assignment
   is proved equal to the node it was printed from */
#include "reparse.h"

#include <ctype.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fast-trig.h"
#include "util.h"

/* What the C the printer writes may contain, read as values:
     constants        decimal, exactly (then the compiler's rounding of
                      them is exact too, or the proof fails)
     parameters       the printed tree's, by name, with their symbols
     temporaries      const TYPE name = expr;
     + - * / unary -  the operations
     (TYPE) e         a conversion: the value of e (widening parameters,
                      rounding the result: rounding is the evaluation's)
     fma(x, y, z)     x*y + z
     sqrt, hypot      a value whose square is the argument's (checked)
     sin, cos         the printed tree's value of sin or cos of the same
                      argument, structurally (and H sincos(x).s, .c: the
                      fast style's helper)
     H scale(a, b, c) the printed tree's scale of the same arguments
     D_add_qd(x, y)   and sub, mul, div, neg, round, sqrt_q/d, sincos(x).s,
                      sincos_deg(x).s:
                      the double-word helpers, as the operations they are */
typedef struct {
	const char *s;            /* the text, at the current position */
	const print_ctx_t *p;     /* what was printed */
	tree_t r;                 /* what is read */
	char **names;             /* the temporaries read: name, and node in ids */
	int *ids, nnames;
	int trig[TREE_MAX_TRIG];  /* the argument of "trig", "trig2", ..., a sincos, or -1 */
	int trig_degrees[TREE_MAX_TRIG];   /* it is a sinvers_deg (fields s, v) */
	int trig_deg_sc[TREE_MAX_TRIG];    /* it is a sincos_deg (of degrees) */
	char *err;
} reader_t;

static int fail(reader_t *rd, const char *fmt, ...) __attribute__((format(printf, 2, 3)));

static int fail(reader_t *rd, const char *fmt, ...)
{
	va_list ap;
	char buf[256];
	size_t n;
	if (rd->err)
		return -1;
	va_start(ap, fmt);
	vsnprintf(buf, sizeof buf, fmt, ap);
	va_end(ap);
	n = strlen(buf) + 40;
	rd->err = xmalloc(n);
	snprintf(rd->err, n, "%s at '%.20s'", buf, rd->s);
	return -1;
}

static void skip_space(reader_t *rd)
{
	while (*rd->s == ' ' || *rd->s == '\t')
		rd->s++;
}

static int accept(reader_t *rd, const char *tok)
{
	size_t n = strlen(tok);
	skip_space(rd);
	if (strncmp(rd->s, tok, n) != 0)
		return 0;
	rd->s += n;
	return 1;
}

static int expect(reader_t *rd, const char *tok)
{
	if (accept(rd, tok))
		return 1;
	fail(rd, "expected '%s'", tok);
	return 0;
}

/* An identifier into buf; 0 if none. */
static int identifier(reader_t *rd, char *buf, size_t size)
{
	size_t n = 0;
	skip_space(rd);
	if (!isalpha((unsigned char)*rd->s) && *rd->s != '_')
		return 0;
	while (isalnum((unsigned char)rd->s[n]) || rd->s[n] == '_')
		n++;
	if (n >= size) {
		fail(rd, "identifier too long");
		return 0;
	}
	memcpy(buf, rd->s, n);
	buf[n] = 0;
	rd->s += n;
	return 1;
}

/* A decimal constant, exactly: digits, a point, an exponent, a suffix. */
static int constant(reader_t *rd)
{
	mpz_t digits, ten;
	mpq_t q;
	long exp10 = 0, e = 0;
	int id, sign = 1;
	const char *s = rd->s;
	mpz_init(digits);
	mpz_init_set_ui(ten, 10);
	mpq_init(q);
	for (; isdigit((unsigned char)*s); s++)
		mpz_mul_ui(digits, digits, 10), mpz_add_ui(digits, digits, (unsigned long)(*s - '0'));
	if (*s == '.')
		for (s++; isdigit((unsigned char)*s); s++, exp10--)
			mpz_mul_ui(digits, digits, 10), mpz_add_ui(digits, digits, (unsigned long)(*s - '0'));
	if (*s == 'e' || *s == 'E') {
		s++;
		if (*s == '-' || *s == '+')
			sign = *s++ == '-' ? -1 : 1;
		for (; isdigit((unsigned char)*s) && e < 100000; s++)
			e = 10 * e + (*s - '0');
		exp10 += sign * e;
	}
	if (*s == 'f' || *s == 'L')
		s++;
	rd->s = s;
	mpq_set_z(q, digits);
	{
		mpz_t pw;
		mpz_init(pw);
		mpz_pow_ui(pw, ten, (unsigned long)(exp10 < 0 ? -exp10 : exp10));
		if (exp10 < 0) {
			mpz_mul(mpq_denref(q), mpq_denref(q), pw);
			mpq_canonicalize(q);
		} else {
			mpz_mul(mpq_numref(q), mpq_numref(q), pw);
		}
		mpz_clear(pw);
	}
	id = tree_const_q(&rd->r, q);
	mpq_clear(q);
	mpz_clear(digits);
	mpz_clear(ten);
	return id;
}

static int expr(reader_t *rd);
static int unary(reader_t *rd);
static int as_monomial(reader_t *rd, int b);

/* A node of the printed tree: a call of fn whose arguments are the same
   expressions as a and b of the tree read (b < 0: one argument). */
static int printed_call(reader_t *rd, node_op op, const char *fn, int a, int b, int c)
{
	const tree_t *t = rd->p->t;
	for (int i = 0; i < t->count; i++) {
		const node_t *n = &t->n[i];
		if (n->op != op || (fn && (!n->text || strcmp(n->text, fn))))
			continue;
		if (tree_same(t, n->a, &rd->r, a) && (b < 0 || tree_same(t, n->b, &rd->r, b))
		    && (c < 0 || tree_same(t, n->c, &rd->r, c)))
			return i;
	}
	return -1;
}

/* A square root of the tree read's node a (and b: hypot): the printed
   tree's value of a root of an argument of the same value, checked. */
static int root_of(reader_t *rd, const char *fn, int a, int b)
{
	const tree_t *t = rd->p->t;
	rat_srcptr va = tree_value(&rd->r, a), vb = b >= 0 ? tree_value(&rd->r, b) : NULL;
	if (!va || (b >= 0 && !vb))
		return fail(rd, "%s of a value the proof does not know", fn);
	for (int i = 0; i < t->count; i++) {
		const node_t *n = &t->n[i];
		rat_srcptr x, y;
		if ((n->op != N_CALL && n->op != N_CALL2) || strcmp(n->text, fn) || (n->b < 0) != (b < 0))
			continue;
		x = tree_value(t, n->a);
		y = n->b >= 0 ? tree_value(t, n->b) : NULL;
		if (x && rat_equal_mod(x, va, t->rel) && (b < 0 || (y && rat_equal_mod(y, vb, t->rel)))) {
			int failed = rd->r.failed, id = tree_call_valued(&rd->r, fn, a, b, tree_value(t, i));
			if (rd->r.failed && !failed)
				return fail(rd, "%s: its square is not its argument", fn);
			return id;
		}
	}
	return fail(rd, "%s of an argument the printed tree has no root of", fn);
}

/* The printed tree's call fn of the same argument: its value */
static int printed_fn(reader_t *rd, const char *fn, int a)
{
	int i = printed_call(rd, N_CALL, fn, a, -1, -1);
	if (i < 0 || !tree_value(rd->p->t, i))
		return fail(rd, "%s of an argument the printed tree does not have", fn);
	return tree_call_declared(&rd->r, fn, a, tree_value(rd->p->t, i));
}

/* A field of the degree helpers' pair: .s sin_deg, .v vers_deg */
static int degree_pair(reader_t *rd, int a)
{
	if (accept(rd, "s"))
		return printed_fn(rd, "sin_deg", a);
	if (accept(rd, "v"))
		return printed_fn(rd, "vers_deg", a);
	return fail(rd, "expected .s or .v");
}

static int arguments(reader_t *rd, int *args, int count);

/* k for the name of the k-th pair of sin and cos (tree_trig_name), or -1 */
static int trig_pair(const char *name)
{
	char buf[16];
	for (int k = 0; k < TREE_MAX_TRIG; k++)
		if (strcmp(name, tree_trig_name(k, buf)) == 0)
			return k;
	return -1;
}

/* A call of sinvers_deg (the double-word helpers' or the plain one),
   after its name: trig's declaration, or one of its fields */
static int sinvers_deg(reader_t *rd)
{
	int arg;
	if (!arguments(rd, &arg, 1))
		return -1;
	if (!accept(rd, "."))    /* const D_sv trig = D_sinvers_deg(x) */
		return tree_call(&rd->r, "sinvers_deg", arg, -1);
	return degree_pair(rd, arg);
}

/* sin or cos (sind or cosd, degrees) of a */
static int sin_cos(reader_t *rd, char which, int a, int degrees)
{
	return printed_fn(rd, which == 's' ? (degrees ? "sind" : "sin") : (degrees ? "cosd" : "cos"), a);
}

/* The arguments of a call: count expressions in parentheses, after the
   opening one. */
static int arguments(reader_t *rd, int *args, int count)
{
	for (int k = 0; k < count; k++) {
		if (k && !expect(rd, ","))
			return 0;
		args[k] = expr(rd);
		if (args[k] < 0)
			return 0;
	}
	return expect(rd, ")");
}

/* A call of a sincos helper, op ("sincos", "sincos_deg": the double-word
   ones, or the fast style's plain one), after its name: the pair's
   declaration (const D_sc trig = D_sincos(x)), or one of its fields */
static int sincos_pair(reader_t *rd, const char *op)
{
	int arg, degrees = strcmp(op, "sincos_deg") == 0;
	if (!arguments(rd, &arg, 1))
		return -1;
	if (!accept(rd, "."))
		return tree_call(&rd->r, op, arg, -1);
	if (accept(rd, "s"))
		return sin_cos(rd, 's', arg, degrees);
	if (accept(rd, "c"))
		return sin_cos(rd, 'c', arg, degrees);
	return fail(rd, "expected .s or .c");
}

/* A double-word helper D_op_xy(...) (prefix already read: op is the rest). */
static int dd_helper(reader_t *rd, const char *op)
{
	static const struct {
		const char *name;
		node_op op;
	} binary[] = {{"add_", N_ADD}, {"sub_", N_SUB}, {"mul_", N_MUL}, {"div_", N_DIV}};
	int args[3];
	for (size_t k = 0; k < sizeof binary / sizeof binary[0]; k++)
		if (strncmp(op, binary[k].name, 4) == 0 && strlen(op) == 6 && strchr("qd", op[4]) && strchr("qd", op[5])) {
			if (!arguments(rd, args, 2))
				return -1;
			switch (binary[k].op) {
			case N_ADD: return tree_add(&rd->r, args[0], args[1]);
			case N_SUB: return tree_sub(&rd->r, args[0], args[1]);
			case N_MUL: return tree_mul(&rd->r, args[0], args[1]);
			default: return tree_div(&rd->r, args[0], as_monomial(rd, args[1]));
			}
		}
	if (strcmp(op, "div2_qd") == 0 || strcmp(op, "round_div2") == 0)
		return arguments(rd, args, 2) ? tree_div(&rd->r, args[0], as_monomial(rd, args[1])) : -1;
	if (strcmp(op, "neg") == 0)
		return arguments(rd, args, 1) ? tree_neg(&rd->r, args[0]) : -1;
	if (strcmp(op, "round") == 0)
		return arguments(rd, args, 1) ? args[0] : -1;
	if (strcmp(op, "sqrt_q") == 0 || strcmp(op, "sqrt_d") == 0)
		return arguments(rd, args, 1) ? root_of(rd, "sqrt", args[0], -1) : -1;
	if (strcmp(op, "sinvers_deg") == 0)
		return sinvers_deg(rd);
	if (strcmp(op, "sincos") == 0 || strcmp(op, "sincos_deg") == 0)
		return sincos_pair(rd, op);
	return fail(rd, "unknown double-word helper %s", op);
}

/* A call of libm (with the evaluation type's suffix) or of a helper. */
static int call(reader_t *rd, const char *name)
{
	const print_ctx_t *p = rd->p;
	const char *sfx = p->eval->suffix;
	size_t nh = strlen(p->helper), nd = p->dd ? strlen(p->dd) : 0;
	int args[3];
	char base[64];
	if (p->dd && strncmp(name, p->dd, nd) == 0 && name[nd] == '_')
		return dd_helper(rd, name + nd + 1);
	snprintf(base, sizeof base, "%s", name);
	if (*sfx && strlen(base) > strlen(sfx) && strcmp(base + strlen(base) - strlen(sfx), sfx) == 0)
		base[strlen(base) - strlen(sfx)] = 0;
	else if (*sfx)
		return fail(rd, "%s without the type's suffix %s", name, sfx);
	if (strcmp(base, "fma") == 0)
		return arguments(rd, args, 3) ? tree_add(&rd->r, tree_mul(&rd->r, args[0], args[1]), args[2]) : -1;
	if (strcmp(base, "sqrt") == 0)
		return arguments(rd, args, 1) ? root_of(rd, "sqrt", args[0], -1) : -1;
	if (strcmp(base, "hypot") == 0)
		return arguments(rd, args, 2) ? root_of(rd, "hypot", args[0], args[1]) : -1;
	if (strcmp(base, "sin") == 0 || strcmp(base, "cos") == 0)
		return arguments(rd, args, 1) ? sin_cos(rd, base[0], args[0], 0) : -1;
	if (strncmp(base, p->helper, nh) == 0 && (strcmp(base + nh, "sind") == 0 || strcmp(base + nh, "cosd") == 0))
		return arguments(rd, args, 1) ? printed_fn(rd, base + nh, args[0]) : -1;
	if (strncmp(base, p->helper, nh) == 0 && strcmp(base + nh, "sinvers_deg") == 0)
		return sinvers_deg(rd);
	if (p->fast_trig && strncmp(base, p->helper, nh) == 0
	    && strcmp(base + nh, fast_trig_sinvers_name(p->fast_trig_fma)) == 0)
		return sinvers_deg(rd);    /* the fast style's */
	if (p->fast_trig && strncmp(base, p->helper, nh) == 0 && strcmp(base + nh, fast_trig_name(p->fast_trig_fma)) == 0)
		return sincos_pair(rd, "sincos");    /* the fast style's plain one */
	if (p->fast_trig && strncmp(base, p->helper, nh) == 0 && strcmp(base + nh, fast_trig_deg_name(p->fast_trig_fma)) == 0)
		return sincos_pair(rd, "sincos_deg");    /* of degrees, the fast style's */
	if (strcmp(base, "fabs") == 0)
		return arguments(rd, args, 1) ? tree_call(&rd->r, "fabs", args[0], -1) : -1;
	if (strcmp(base, "fmax") == 0)
		return arguments(rd, args, 2) ? tree_call2(&rd->r, "fmax", args[0], args[1]) : -1;
	if (strncmp(base, p->helper, nh) == 0 && (strcmp(base + nh, "scale") == 0 || strcmp(base + nh, "scale_up") == 0)) {
		int i, up = strcmp(base + nh, "scale_up") == 0;
		if (!arguments(rd, args, 3))
			return -1;
		i = printed_call(rd, N_SCALE, up ? "up" : NULL, args[0], args[1], args[2]);
		if (i >= 0 && !up && rd->p->t->n[i].text)
			return fail(rd, "scale printed for scale_up");
		if (i < 0)
			return fail(rd, "a scale of arguments the printed tree does not scale");
		{
			rat_srcptr v = tree_value(rd->p->t, i);
			int var = V_sigma;
			for (int x = 0; v && v->num->n == 1 && x < NVARS; x++)
				if (v->num->t[0].m.e[x])
					var = x;
			return up ? tree_scale_up(&rd->r, args[0], args[1], args[2], var)
				  : tree_scale(&rd->r, args[0], args[1], args[2], var);
		}
	}
	return fail(rd, "unknown function %s", name);
}

/* A type in a conversion, after its '(' */
static int type_name(reader_t *rd)
{
	static const char *const types[] = {"long double", "double", "float"};
	for (size_t k = 0; k < sizeof types / sizeof types[0]; k++) {
		const char *save = rd->s;
		if (accept(rd, types[k]) && accept(rd, ")"))
			return 1;
		rd->s = save;
	}
	return 0;
}

static int primary(reader_t *rd)
{
	char name[64];
	skip_space(rd);
	if (isdigit((unsigned char)*rd->s))
		return constant(rd);
	if (accept(rd, "(")) {
		int e;
		if (type_name(rd))    /* a conversion: it binds as a unary operator */
			return unary(rd);
		e = expr(rd);
		return e >= 0 && expect(rd, ")") ? e : -1;
	}
	if (!identifier(rd, name, sizeof name))
		return fail(rd, "expected an operand");
	if (accept(rd, "("))
		return call(rd, name);
	{
		int k = trig_pair(name);
		if (k >= 0 && rd->trig[k] >= 0 && rd->trig_degrees[k]) {
			if (!accept(rd, "."))
				return fail(rd, "expected %s.s or %s.v", name, name);
			return degree_pair(rd, rd->trig[k]);
		}
		if (k >= 0 && rd->trig[k] >= 0) {
			if (!expect(rd, "."))
				return -1;
			if (accept(rd, "s"))
				return sin_cos(rd, 's', rd->trig[k], rd->trig_deg_sc[k]);
			if (accept(rd, "c"))
				return sin_cos(rd, 'c', rd->trig[k], rd->trig_deg_sc[k]);
			return fail(rd, "expected %s.s or %s.c", name, name);
		}
	}
	for (int k = rd->nnames - 1; k >= 0; k--)
		if (strcmp(rd->names[k], name) == 0)
			return rd->ids[k];
	/* a parameter of the printed tree, with its symbol */
	for (int i = 0; i < rd->p->t->count; i++) {
		const node_t *n = &rd->p->t->n[i];
		rat_srcptr v = tree_value(rd->p->t, i);
		if (n->op == N_PARAM && strcmp(n->text, name) == 0) {
			int var = -1;
			if (v && v->num->n == 1)
				for (int x = 0; x < NVARS; x++)
					if (v->num->t[0].m.e[x])
						var = x;
			return tree_param(&rd->r, name, var);
		}
	}
	return fail(rd, "unknown name %s", name);
}

static int unary(reader_t *rd)
{
	if (accept(rd, "-")) {
		int a = unary(rd);
		return a < 0 ? -1 : tree_neg(&rd->r, a);
	}
	return primary(rd);
}

/* A divisor's value as a monomial, as the printed tree declared it (L as
   l^2): the declaration is checked against the value read. */
static int as_monomial(reader_t *rd, int b)
{
	const tree_t *t = rd->p->t;
	rat_srcptr vb = tree_value(&rd->r, b);
	if (!vb || vb->num->n == 1)
		return b;
	for (int i = 0; i < t->count; i++) {
		rat_srcptr v = tree_value(t, i);
		if (v && v->num->n == 1 && rat_equal_mod(v, vb, t->rel))
			return tree_declare(&rd->r, b, v);
	}
	return b;
}

static int term(reader_t *rd)
{
	int a = unary(rd);
	while (a >= 0) {
		int mul;
		skip_space(rd);
		if (*rd->s != '*' && *rd->s != '/')
			break;
		mul = *rd->s++ == '*';
		{
			int b = unary(rd);
			if (b < 0)
				return -1;
			a = mul ? tree_mul(&rd->r, a, b) : tree_div(&rd->r, a, as_monomial(rd, b));
		}
	}
	return a;
}

static int expr(reader_t *rd)
{
	int a = term(rd);
	while (a >= 0) {
		int add;
		skip_space(rd);
		if (*rd->s != '+' && *rd->s != '-')
			break;
		add = *rd->s++ == '+';
		{
			int b = term(rd);
			if (b < 0)
				return -1;
			a = add ? tree_add(&rd->r, a, b) : tree_sub(&rd->r, a, b);
		}
	}
	return a;
}

/* One statement: a temporary, the sincos of the double-word helpers, or an
   assignment (lhs is set to its text). */
static int statement(reader_t *rd, char *lhs, size_t size, int *value)
{
	const char *start;
	*lhs = 0;
	if (accept(rd, "const ")) {
		char type[64], name[64];
		int e;
		if (accept(rd, "long double")) {
			snprintf(type, sizeof type, "long double");
		} else if (!identifier(rd, type, sizeof type)) {
			return fail(rd, "expected a type"), 0;
		}
		if (!identifier(rd, name, sizeof name) || !expect(rd, "="))
			return fail(rd, "expected a temporary"), 0;
		e = expr(rd);
		if (e < 0 || !expect(rd, ";"))
			return 0;
		if (trig_pair(name) >= 0) {
			/* const D_sc trig = D_sincos(arg): trig.s, trig.c are of arg;
			   const D_sv trig = D_sinvers_deg(arg): trig.s, trig.v */
			const node_t *n = &rd->r.n[e];
			int k = trig_pair(name);
			rd->trig_degrees[k] = n->op == N_CALL && strcmp(n->text, "sinvers_deg") == 0;
			rd->trig_deg_sc[k] = n->op == N_CALL && strcmp(n->text, "sincos_deg") == 0;
			rd->trig[k] = n->op == N_CALL && (rd->trig_degrees[k] || rd->trig_deg_sc[k] || strcmp(n->text, "sincos") == 0)
					      ? n->a : -1;
			if (rd->trig[k] < 0)
				return fail(rd, "%s is not a sincos", name), 0;
			return 1;
		}
		rd->names = xrealloc(rd->names, (size_t)(rd->nnames + 1) * sizeof *rd->names);
		rd->ids = xrealloc(rd->ids, (size_t)(rd->nnames + 1) * sizeof *rd->ids);
		rd->names[rd->nnames] = xstrdup(name);
		rd->ids[rd->nnames++] = e;
		return 1;
	}
	skip_space(rd);
	start = rd->s;
	while (*rd->s && *rd->s != '=' && *rd->s != '\n')
		rd->s++;
	if (*rd->s != '=')
		return fail(rd, "expected a statement"), 0;
	{
		size_t n = (size_t)(rd->s - start);
		while (n && start[n - 1] == ' ')
			n--;
		if (n >= size)
			return fail(rd, "left side too long"), 0;
		memcpy(lhs, start, n);
		lhs[n] = 0;
	}
	rd->s++;
	*value = expr(rd);
	return *value >= 0 && expect(rd, ";");
}

int reparse_prove(const char *text, const print_ctx_t *p, const int *roots, char *const *lhs,
		  int nroots, char **why)
{
	reader_t rd;
	int *assigned = xcalloc((size_t)nroots, sizeof *assigned), ok = 1;
	rat_t diff;
	memset(&rd, 0, sizeof rd);
	rd.s = text;
	rd.p = p;
	for (int k = 0; k < TREE_MAX_TRIG; k++)
		rd.trig[k] = -1;
	tree_init(&rd.r, p->t->rel);
	rat_init(diff);
	*why = NULL;
	while (ok) {
		char left[64];
		int value = -1, k;
		while (*rd.s == '\n' || *rd.s == ' ' || *rd.s == '\t')
			rd.s++;
		if (!*rd.s)
			break;
		if (!statement(&rd, left, sizeof left, &value)) {
			ok = 0;
			break;
		}
		if (!*left)
			continue;
		for (k = 0; k < nroots && strcmp(lhs[k], left); k++)
			;
		if (k == nroots || assigned[k]++) {
			fail(&rd, "%s is %s", left, k == nroots ? "no output" : "assigned twice");
			ok = 0;
			break;
		}
		if (!tree_value(&rd.r, value) || !tree_value(p->t, roots[k])) {
			fail(&rd, "%s has no value", left);
			ok = 0;
			break;
		}
		rat_sub(diff, tree_value(&rd.r, value), tree_value(p->t, roots[k]));
		rat_normalize(diff, p->t->rel);
		if (!poly_is_zero(diff->num)) {
			fail(&rd, "%s as printed is not its tree", left);
			ok = 0;
		}
	}
	for (int k = 0; k < nroots && ok; k++)
		if (!assigned[k]) {
			fail(&rd, "%s is not assigned", lhs[k]);
			ok = 0;
		}
	if (rd.r.failed && ok) {
		fail(&rd, "a declared value does not hold");
		ok = 0;
	}
	*why = rd.err;
	rat_clear(diff);
	tree_clear(&rd.r);
	for (int k = 0; k < rd.nnames; k++)
		free(rd.names[k]);
	free(rd.names);
	free(rd.ids);
	free(assigned);
	return ok;
}
