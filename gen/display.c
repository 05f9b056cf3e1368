/* SPDX-License-Identifier: MIT */
/* display -- expressions for people, in LaTeX or plain text */
#include "display.h"

#include <stdarg.h>
#include <stdlib.h>
#include <string.h>

#include "util.h"

void text_init(text_t *b)
{
	b->alloc = 256;
	b->s = xmalloc(b->alloc);
	b->s[0] = 0;
	b->n = 0;
}

void text_clear(text_t *b)
{
	free(b->s);
	b->s = NULL;
	b->n = b->alloc = 0;
}

void text_add(text_t *b, const char *fmt, ...)
{
	va_list ap;
	int need;
	va_start(ap, fmt);
	need = vsnprintf(NULL, 0, fmt, ap);
	va_end(ap);
	if (b->n + (size_t)need + 1 > b->alloc) {
		while (b->n + (size_t)need + 1 > b->alloc)
			b->alloc *= 2;
		b->s = xrealloc(b->s, b->alloc);
	}
	va_start(ap, fmt);
	vsnprintf(b->s + b->n, (size_t)need + 1, fmt, ap);
	va_end(ap);
	b->n += (size_t)need;
}

static void add_q(text_t *b, mpq_srcptr q, fmt_t fmt)
{
	/* |q|, as an integer or a fraction */
	char *num = mpz_get_str(NULL, 10, mpq_numref(q));
	char *den = mpz_get_str(NULL, 10, mpq_denref(q));
	const char *n = num[0] == '-' ? num + 1 : num;
	if (mpz_cmp_ui(mpq_denref(q), 1) == 0)
		text_add(b, "%s", n);
	else if (fmt == FMT_LATEX)
		text_add(b, "\\tfrac{%s}{%s}", n, den);
	else
		text_add(b, "%s/%s", n, den);
	free(num);
	free(den);
}

static void add_mono(text_t *b, const mono_t *m, fmt_t fmt, int need_sep)
{
	for (int v = 0; v < NVARS; v++) {
		if (!m->e[v])
			continue;
		if (fmt == FMT_LATEX) {
			const char *tex = var_tex(v);
			int wrap = m->e[v] > 1 && strlen(tex) > 1 && tex[0] == '\\' && strncmp(tex, "\\sqrt", 5) == 0;
			text_add(b, "%s%s%s%s", need_sep ? " " : "", wrap ? "(" : "", tex, wrap ? ")" : "");
			if (m->e[v] > 1)
				text_add(b, "^{%d}", m->e[v]);
		} else {
			text_add(b, "%s%s", need_sep ? "*" : "", var_name(v));
			if (m->e[v] > 1)
				text_add(b, "^%d", m->e[v]);
		}
		need_sep = 1;
	}
}

static void add_poly(text_t *b, poly_srcptr p, fmt_t fmt)
{
	if (poly_is_zero(p)) {
		text_add(b, "0");
		return;
	}
	for (size_t i = 0; i < p->n; i++) {
		const term_t *t = &p->t[i];
		int one = mono_is_one(&t->m);
		int unit_coef = mpz_cmpabs_ui(mpq_numref(t->q), 1) == 0 && mpz_cmp_ui(mpq_denref(t->q), 1) == 0;
		if (mpq_sgn(t->q) < 0)
			text_add(b, i ? " - " : "-");
		else if (i)
			text_add(b, " + ");
		if (one || !unit_coef)
			add_q(b, t->q, fmt);
		add_mono(b, &t->m, fmt, !(one || !unit_coef) ? 0 : 1);
	}
}

void display_rat(text_t *b, rat_srcptr r, fmt_t fmt)
{
	if (mono_is_one(&r->den)) {
		add_poly(b, r->num, fmt);
		return;
	}
	if (fmt == FMT_LATEX) {
		text_add(b, "\\frac{");
		add_poly(b, r->num, fmt);
		text_add(b, "}{");
		/* L rather than (sqrt L)^2 */
		if (r->den.e[V_l] >= 2) {
			mono_t d = r->den;
			int k = d.e[V_l] / 2;
			d.e[V_l] = (unsigned char)(d.e[V_l] % 2);
			text_add(b, k > 1 ? "L^{%d}" : "L", k);
			if (!mono_is_one(&d))
				add_mono(b, &d, fmt, 1);
		} else {
			add_mono(b, &r->den, fmt, 0);
		}
		text_add(b, "}");
	} else {
		text_add(b, "(");
		add_poly(b, r->num, fmt);
		text_add(b, ")/(");
		add_mono(b, &r->den, fmt, 0);
		text_add(b, ")");
	}
}

/* --------------------------------------------------------------- trees */

/* Display order of a named value: the article writes the angle last (uvK,
   (v^2 + w^2) cos theta, w l S). */
static int name_key(const char *name)
{
	static const char *const late[] = {"L", "l", "C", "S", "K", "sh", "ch"};
	if (strcmp(name, "sc") == 0 || strcmp(name, "sc2") == 0 || strcmp(name, "sp") == 0)
		return 99;
	for (size_t i = 0; i < sizeof late / sizeof late[0]; i++)
		if (strcmp(late[i], name) == 0)
			return 100 + (int)i;
	if (strlen(name) == 1 && name[0] >= 'U' && name[0] <= 'W')
		return V_u + (name[0] - 'U');
	if (strlen(name) == 1 && name[0] >= 'X' && name[0] <= 'Z')
		return V_X + (name[0] - 'X');
	return 50;
}

/* The key that orders the operands of + and *: the first symbol they use. */
static int key(tree_t *t, int id)
{
	node_t *n = &t->n[id];
	int k = 1000;
	if (n->name)
		return name_key(n->name);
	switch (n->op) {
	case N_CONST:
		return -1;
	case N_PARAM:
		if (tree_value(t, id) && tree_value(t, id)->num->n == 1)
			for (int v = 0; v < NVARS; v++)
				if (tree_value(t, id)->num->t[0].m.e[v])
					return v;
		return 60;
	default:
		if (n->a >= 0 && key(t, n->a) < k) k = key(t, n->a);
		if (n->b >= 0 && key(t, n->b) < k) k = key(t, n->b);
		return k;
	}
}

static int prec_of(const node_t *n)
{
	switch (n->op) {
	case N_ADD: case N_SUB: return 1;
	case N_MUL: return 2;
	case N_NEG: return 3;
	default: return 4;   /* leaves, calls, named nodes, fractions */
	}
}

static void node_rec(text_t *b, tree_t *t, int id, fmt_t fmt, symbol_fn sym, int top);

/* An operand in parentheses if its precedence needs them; in the display,
   + and * are associative (the code's grouping is in the C). */
static void operand(text_t *b, tree_t *t, int id, fmt_t fmt, symbol_fn sym, int parent, int right)
{
	node_t *n = &t->n[id];
	int p = n->name ? 4 : prec_of(n);
	int paren = right ? p <= parent : p < parent;
	if (parent == 1 && n->op == N_ADD && !n->name)
		paren = 0;
	if (parent == 2 && n->op == N_MUL && !n->name)
		paren = 0;
	if (paren)
		text_add(b, fmt == FMT_LATEX ? "\\left(" : "(");
	node_rec(b, t, id, fmt, sym, 0);
	if (paren)
		text_add(b, fmt == FMT_LATEX ? "\\right)" : ")");
}

static void node_rec(text_t *b, tree_t *t, int id, fmt_t fmt, symbol_fn sym, int top)
{
	node_t *n = &t->n[id];
	if (n->name && !top) {
		text_add(b, "%s", sym(n->name, fmt));
		return;
	}
	switch (n->op) {
	case N_PARAM:
		if (fmt == FMT_LATEX && strcmp(n->text, "theta") == 0)
			text_add(b, "\\theta");
		else if (fmt == FMT_LATEX && (!strcmp(n->text, "alpha") || !strcmp(n->text, "beta")
					      || !strcmp(n->text, "gamma")))
			text_add(b, "\\%s", n->text);
		else
			text_add(b, "%s", n->text);
		break;
	case N_CONST:
		if (mpq_sgn(n->q) < 0)
			text_add(b, "-");
		add_q(b, n->q, fmt);
		break;
	case N_ADD: case N_SUB: {
		int x = n->a, y = n->b;
		if (n->op == N_ADD && (t->n[y].op == N_ADD && !t->n[y].name
				       ? !(t->n[x].op == N_ADD && !t->n[x].name) || key(t, y) < key(t, x)
				       : !(t->n[x].op == N_ADD && !t->n[x].name) && key(t, y) < key(t, x))) {
			x = n->b;
			y = n->a;
		}
		operand(b, t, x, fmt, sym, 1, 0);
		text_add(b, n->op == N_ADD ? " + " : " - ");
		operand(b, t, y, fmt, sym, 1, 1);
		break;
	}
	case N_MUL: {
		int x = n->a, y = n->b;
		if (x == y) {   /* a square */
			node_t *m = &t->n[x];
			int leaf = m->name || m->op == N_PARAM;
			if (!leaf)
				text_add(b, fmt == FMT_LATEX ? "\\left(" : "(");
			node_rec(b, t, x, fmt, sym, 0);
			text_add(b, fmt == FMT_LATEX ? "%s^{2}" : "%s^2", leaf ? "" : fmt == FMT_LATEX ? "\\right)" : ")");
			break;
		}
		if (key(t, y) < key(t, x)) {
			x = n->b;
			y = n->a;
		}
		operand(b, t, x, fmt, sym, 2, 0);
		text_add(b, fmt == FMT_LATEX ? " " : " * ");
		operand(b, t, y, fmt, sym, 2, 1);
		break;
	}
	case N_DIV:
		if (fmt == FMT_LATEX) {
			text_add(b, "\\frac{");
			node_rec(b, t, n->a, fmt, sym, 0);
			text_add(b, "}{");
			node_rec(b, t, n->b, fmt, sym, 0);
			text_add(b, "}");
		} else {
			operand(b, t, n->a, fmt, sym, 2, 0);
			text_add(b, " / ");
			operand(b, t, n->b, fmt, sym, 2, 1);
		}
		break;
	case N_NEG:
		text_add(b, "-");
		operand(b, t, n->a, fmt, sym, 3, 1);
		break;
	case N_CALL:
		if (strcmp(n->text, "fabs") == 0) {
			text_add(b, "|");
			node_rec(b, t, n->a, fmt, sym, 0);
			text_add(b, "|");
		} else if (fmt == FMT_LATEX && strcmp(n->text, "sqrt") == 0) {
			text_add(b, "\\sqrt{");
			node_rec(b, t, n->a, fmt, sym, 0);
			text_add(b, "}");
		} else {
			text_add(b, fmt == FMT_LATEX ? "\\%s\\left(" : "%s(", n->text);
			node_rec(b, t, n->a, fmt, sym, 0);
			text_add(b, fmt == FMT_LATEX ? "\\right)" : ")");
		}
		break;
	case N_CALL2:
		if (strcmp(n->text, "fmax") == 0) {
			text_add(b, fmt == FMT_LATEX ? "\\max(" : "max(");
			node_rec(b, t, n->a, fmt, sym, 0);
			text_add(b, ", ");
			node_rec(b, t, n->b, fmt, sym, 0);
			text_add(b, ")");
		} else if (fmt == FMT_LATEX && strcmp(n->text, "hypot") == 0) {
			text_add(b, "\\sqrt{");
			operand(b, t, n->a, fmt, sym, 2, 0);
			text_add(b, "^2 + ");
			operand(b, t, n->b, fmt, sym, 2, 0);
			text_add(b, "^2}");
		} else {
			text_add(b, "%s(", n->text);
			node_rec(b, t, n->a, fmt, sym, 0);
			text_add(b, ", ");
			node_rec(b, t, n->b, fmt, sym, 0);
			text_add(b, ")");
		}
		break;
	case N_SCALE: {
		/* 2^-e, e the exponent of the largest of its operands (for
		   kappa, never below 1) */
		const int ops[3] = {n->a, n->b, n->c};
		text_add(b, "%s", n->text ? (fmt == FMT_LATEX ? "\\max\\bigl(1, " : "max(1, ") : "");
		text_add(b, fmt == FMT_LATEX ? "2^{-E(\\max(" : "2^-exponent(max(");
		for (int k = 0, first = 1; k < 3; k++) {
			const node_t *o = &t->n[ops[k]];
			/* max(max(|x|, |a|), ...) flattened: max(|x|, |a|, ...) */
			int flat = o->op == N_CALL2 && o->text && !strcmp(o->text, "fmax");
			for (int h = 0; h < (flat ? 2 : 1); h++) {
				int id = flat ? (h ? o->b : o->a) : ops[k];
				const node_t *q = &t->n[id];
				int bars = !(q->op == N_CALL2 || (q->op == N_CALL && !strcmp(q->text, "fabs")));
				text_add(b, "%s%s", first ? "" : ", ", bars ? "|" : "");
				node_rec(b, t, id, fmt, sym, 0);
				text_add(b, "%s", bars ? "|" : "");
				first = 0;
			}
		}
		text_add(b, fmt == FMT_LATEX ? "))}" : "))");
		text_add(b, "%s", n->text ? (fmt == FMT_LATEX ? "\\bigr)" : ")") : "");
		break;
	}
	}
}

void display_node(text_t *b, tree_t *t, int node, fmt_t fmt, symbol_fn sym)
{
	node_rec(b, t, node, fmt, sym, 1);
}

static void mark(tree_t *t, int id, char *seen)
{
	node_t *n = &t->n[id];
	if (seen[id])
		return;
	seen[id] = 1;
	if (n->a >= 0) mark(t, n->a, seen);
	if (n->b >= 0) mark(t, n->b, seen);
	if (n->c >= 0) mark(t, n->c, seen);
}

int *display_named_deps(tree_t *t, const int *roots, int nroots, int *count)
{
	char *seen = xcalloc((size_t)t->count, 1);
	int *out = xcalloc((size_t)t->count, sizeof *out), k = 0;
	for (int r = 0; r < nroots; r++)
		mark(t, roots[r], seen);
	for (int i = 0; i < t->count; i++)
		if (seen[i] && t->n[i].name && t->n[i].op != N_PARAM && t->n[i].op != N_CONST)
			out[k++] = i;
	free(seen);
	*count = k;
	return out;
}

/* Top-level split points of s: positions of " + " and " - " outside any
   brace or parenthesis. */
/* The end of the brace group that opens at s[0] == '{', or 0. */
static size_t group_end(const char *s, size_t len)
{
	int depth = 0;
	for (size_t i = 0; i < len; i++) {
		depth += s[i] == '{';
		depth -= s[i] == '}';
		if (depth == 0)
			return i;
	}
	return 0;
}

/* rhs, broken into lines of about width characters (the first line has
   col0 of them already) at a + or - outside every brace group: at the last
   such place that fits, or the first after it where none does.  \left(
   and \right) become \bigl( and \bigr), which TeX lets a line break
   separate. */
static void print_broken(FILE *out, const char *rhs, int width, int col0)
{
	text_t t;
	int depth = 0;
	size_t len, start = 0, cand = 0, col_at_cand = 0, col = (size_t)col0;
	int fits = col0 + (int)strlen(rhs) <= width;
	text_init(&t);
	for (size_t i = 0; rhs[i]; i++) {
		if (fits) {     /* one line: \left and \right as they are */
			char c[2] = {rhs[i], 0};
			text_add(&t, c);
		} else if (!strncmp(rhs + i, "\\left(", 6)) {
			text_add(&t, "\\bigl(");
			i += 5;
		} else if (!strncmp(rhs + i, "\\right)", 7)) {
			text_add(&t, "\\bigr)");
			i += 6;
		} else {
			char c[2] = {rhs[i], 0};
			text_add(&t, c);
		}
	}
	len = strlen(t.s);
	for (size_t i = 0; i < len; i++) {
		char ch = t.s[i];
		if (ch == '{')
			depth++;
		else if (ch == '}')
			depth--;
		if (depth == 0 && i > start && (!strncmp(t.s + i, " + ", 3) || !strncmp(t.s + i, " - ", 3))) {
			if (col > (size_t)width && (cand > start || col_at_cand == 0)) {
				size_t at = cand > start ? cand : i;
				fwrite(t.s + start, 1, at - start, out);
				fprintf(out, " \\\\\n  &\\qquad %c ", t.s[at + 1]);
				start = at + 3;
				col = i >= start ? i - start : 0;
				cand = 0;
				col_at_cand = 0;
				if (at == i) {
					i += 2;
					continue;
				}
			}
			cand = i;
			col_at_cand = col;
		}
		col++;
	}
	fputs(t.s + start, out);
	text_clear(&t);
}

void print_aligned_latex(FILE *out, const char *lhs, const char *rhs, int width)
{
	size_t len = strlen(rhs);
	fprintf(out, "%s &= ", lhs);
	if ((int)len > width && !strncmp(rhs, "\\frac{", 6)) {
		/* \frac{N}{D}, N long: \frac{1}{D} [N], so that N can break */
		size_t n_end = group_end(rhs + 5, len - 5) + 5, d_end;
		if (n_end > 5 && rhs[n_end + 1] == '{' && (d_end = group_end(rhs + n_end + 1, len - n_end - 1))
		    && n_end + 1 + d_end == len - 1) {
			char *num = xmalloc(n_end - 5);
			memcpy(num, rhs + 6, n_end - 6);
			num[n_end - 6] = 0;
			int col0 = fprintf(out, "\\frac{1}{%.*s} \\bigl[ ", (int)(d_end - 1), rhs + n_end + 2);
			print_broken(out, num, width, (int)strlen(lhs) + 4 + col0);
			fputs(" \\bigr]", out);
			free(num);
			return;
		}
	}
	print_broken(out, rhs, width, (int)strlen(lhs) + 4);
}

const char *display_symbol(const char *name, fmt_t fmt)
{
	static const struct {
		const char *name, *tex;
	} map[] = {
		{"L", "L"}, {"l", "\\ell"}, {"C", "C"}, {"S", "S"}, {"K", "K"},
		{"sh", "s_h"}, {"ch", "c_h"}, {"U", "\\hat u"}, {"V", "\\hat v"}, {"W", "\\hat w"},
		{"X", "X"}, {"Y", "Y"}, {"Z", "Z"}, {"sc", "\\sigma"}, {"sc2", "\\tau"}, {"sp", "\\kappa"}, {"r", "r"},
		{"ca", "\\cos\\alpha"}, {"sa", "\\sin\\alpha"}, {"cb", "\\cos\\beta"},
		{"sb", "\\sin\\beta"}, {"cg", "\\cos\\gamma"}, {"sg", "\\sin\\gamma"},
		{"u", "u"}, {"v", "v"}, {"w", "w"}, {"Lm1", "\\delta"}, {"rl", "\\rho"},
		{"Kt", "\\tilde K"}, {"St", "\\tilde S"},
	};
	if (fmt != FMT_LATEX)
		return name;
	for (size_t i = 0; i < sizeof map / sizeof map[0]; i++)
		if (strcmp(map[i].name, name) == 0)
			return map[i].tex;
	return name;
}

