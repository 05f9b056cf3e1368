/* SPDX-License-Identifier: MIT */
/* tree -- the code the generator emits, as a hash-consed expression DAG in
   which every node also carries its exact symbolic value, so that what is
   printed is what is proved */
#include "tree.h"

#include <stdlib.h>
#include <string.h>

#include "fast-trig.h"
#include "fma.h"
#include "util.h"

static unsigned long hash_node(node_op op, int a, int b, int c, const char *text, const mpq_t q)
{
	unsigned long h = 14695981039346656037UL;
	const int parts[4] = {(int)op, a, b, c};
	for (int i = 0; i < 4; i++)
		h = (h ^ (unsigned long)(unsigned)parts[i]) * 1099511628211UL;
	for (const char *s = text; s && *s; s++)
		h = (h ^ (unsigned char)*s) * 1099511628211UL;
	if (op == N_CONST)
		h = (h ^ mpz_get_ui(mpq_numref(q)) ^ (mpz_get_ui(mpq_denref(q)) << 7)
		     ^ (unsigned long)(mpq_sgn(q) + 1)) * 1099511628211UL;
	return h;
}

static int same_text(const char *a, const char *b)
{
	return (!a && !b) || (a && b && strcmp(a, b) == 0);
}

static int node_is(const node_t *n, node_op op, int a, int b, int c, const char *text, const mpq_t q)
{
	return n->op == op && n->a == a && n->b == b && n->c == c && same_text(n->text, text)
	       && (op != N_CONST || mpq_equal(n->q, q));
}

static void rehash(tree_t *t)
{
	size_t size = t->nslots ? 2 * t->nslots : 256;
	free(t->slot);
	t->slot = xmalloc(size * sizeof *t->slot);
	for (size_t i = 0; i < size; i++)
		t->slot[i] = -1;
	t->nslots = size;
	for (int id = 0; id < t->count; id++) {
		node_t *n = &t->n[id];
		size_t k = hash_node(n->op, n->a, n->b, n->c, n->text, n->q) & (size - 1);
		while (t->slot[k] >= 0)
			k = (k + 1) & (size - 1);
		t->slot[k] = id;
	}
}

void tree_init(tree_t *t, const rel_t *rel)
{
	memset(t, 0, sizeof *t);
	t->rel = rel;
}

void tree_clear(tree_t *t)
{
	for (int i = 0; i < t->count; i++) {
		free(t->n[i].text);
		free(t->n[i].name);
		mpq_clear(t->n[i].q);
		rat_clear(t->v[i].value);
	}
	free(t->n);
	free(t->v);
	free(t->slot);
	memset(t, 0, sizeof *t);
}

/* The node (op, a, b, c, text, q) if it exists, else a new one. */
static int intern(tree_t *t, node_op op, int a, int b, int c, const char *text, const mpq_t q)
{
	node_t *n;
	size_t k;
	if (2 * (size_t)(t->count + 1) > t->nslots)
		rehash(t);
	k = hash_node(op, a, b, c, text, q) & (t->nslots - 1);
	for (; t->slot[k] >= 0; k = (k + 1) & (t->nslots - 1))
		if (node_is(&t->n[t->slot[k]], op, a, b, c, text, q))
			return t->slot[k];
	if (t->count == t->alloc) {
		t->alloc = t->alloc ? 2 * t->alloc : 64;
		t->n = xrealloc(t->n, (size_t)t->alloc * sizeof *t->n);
		t->v = xrealloc(t->v, (size_t)t->alloc * sizeof *t->v);
	}
	n = &t->n[t->count];
	memset(n, 0, sizeof *n);
	n->op = op;
	n->a = a;
	n->b = b;
	n->c = c;
	n->text = text ? xstrdup(text) : NULL;
	mpq_init(n->q);
	if (q)
		mpq_set(n->q, q);
	t->v[t->count].known = 0;
	rat_init(t->v[t->count].value);
	t->slot[k] = t->count;
	return t->count++;
}

rat_srcptr tree_value(const tree_t *t, int node)
{
	return t->v[node].known ? t->v[node].value : NULL;
}

int tree_same(const tree_t *s, int x, const tree_t *t, int y)
{
	const node_t *m = &s->n[x], *n = &t->n[y];
	if (m->op != n->op || !same_text(m->text, n->text) || (m->op == N_CONST && !mpq_equal(m->q, n->q)))
		return 0;
	if ((m->a < 0) != (n->a < 0) || (m->b < 0) != (n->b < 0) || (m->c < 0) != (n->c < 0))
		return 0;
	return (m->a < 0 || tree_same(s, m->a, t, n->a)) && (m->b < 0 || tree_same(s, m->b, t, n->b))
	       && (m->c < 0 || tree_same(s, m->c, t, n->c));
}

/* Compute the value of a binary node from its operands. */
static void value_binary(tree_t *t, int id)
{
	node_t *n = &t->n[id];
	value_t *r = &t->v[id], *x = &t->v[n->a], *y = &t->v[n->b];
	if (!x->known || !y->known)
		return;
	switch (n->op) {
	case N_ADD: rat_add(r->value, x->value, y->value); break;
	case N_SUB: rat_sub(r->value, x->value, y->value); break;
	case N_MUL: rat_mul(r->value, x->value, y->value); break;
	case N_DIV:
		if (!rat_div(r->value, x->value, y->value)) {
			fprintf(stderr, "axisrot-gen: internal: divisor without a monomial value\n");
			t->failed = 1;
			return;
		}
		break;
	default: return;
	}
	rat_normalize(r->value, t->rel);
	r->known = 1;
}

static int binary(tree_t *t, node_op op, int a, int b)
{
	int id;
	if ((op == N_ADD || op == N_MUL) && a > b) {
		int s = a;
		a = b;
		b = s;
	}
	id = intern(t, op, a, b, -1, NULL, NULL);
	if (!t->v[id].known)
		value_binary(t, id);
	return id;
}

int tree_param(tree_t *t, const char *cname, int var)
{
	int id = intern(t, N_PARAM, -1, -1, -1, cname, NULL);
	if (var >= 0 && !t->v[id].known) {
		rat_set_var(t->v[id].value, var);
		t->v[id].known = 1;
	}
	return id;
}

int tree_const_q(tree_t *t, const mpq_t q)
{
	int id = intern(t, N_CONST, -1, -1, -1, NULL, q);
	if (!t->v[id].known) {
		poly_set_q(t->v[id].value->num, q);
		t->v[id].known = 1;
	}
	return id;
}

int tree_const_si(tree_t *t, long n)
{
	mpq_t q;
	int id;
	mpq_init(q);
	mpq_set_si(q, n, 1);
	id = tree_const_q(t, q);
	mpq_clear(q);
	return id;
}

int tree_add(tree_t *t, int a, int b) { return binary(t, N_ADD, a, b); }
int tree_sub(tree_t *t, int a, int b) { return binary(t, N_SUB, a, b); }
int tree_mul(tree_t *t, int a, int b) { return binary(t, N_MUL, a, b); }
int tree_div(tree_t *t, int a, int b) { return binary(t, N_DIV, a, b); }

int tree_neg(tree_t *t, int a)
{
	int id = intern(t, N_NEG, a, -1, -1, NULL, NULL);
	if (!t->v[id].known && t->v[a].known) {
		rat_neg(t->v[id].value, t->v[a].value);
		t->v[id].known = 1;
	}
	return id;
}

static void declare_checked(tree_t *t, int id, rat_srcptr value, int square_of_args)
{
	node_t *n = &t->n[id];
	value_t *r = &t->v[id];
	if (r->known)
		return;
	rat_set(r->value, value);
	rat_normalize(r->value, t->rel);
	r->known = 1;
	if (square_of_args) {
		/* value^2 must equal a (sqrt) or a^2 + b^2 (hypot) */
		rat_t sq, arg, t2;
		int args_known = t->v[n->a].known && (n->b < 0 || t->v[n->b].known);
		rat_init(sq);
		rat_init(arg);
		rat_init(t2);
		rat_mul(sq, r->value, r->value);
		if (args_known && n->b < 0) {
			rat_set(arg, t->v[n->a].value);
		} else if (args_known) {
			rat_mul(arg, t->v[n->a].value, t->v[n->a].value);
			rat_mul(t2, t->v[n->b].value, t->v[n->b].value);
			rat_add(arg, arg, t2);
		}
		if (!args_known || !rat_equal_mod(sq, arg, t->rel)) {
			fprintf(stderr, "axisrot-gen: cannot prove %s(...) = ", n->text);
			rat_fprint_short(stderr, value, 240);
			fputc('\n', stderr);
			t->failed = 1;
		}
		rat_clear(sq);
		rat_clear(arg);
		rat_clear(t2);
	}
}

int tree_call(tree_t *t, const char *fn, int a, int var)
{
	int id = intern(t, N_CALL, a, -1, -1, fn, NULL);
	if (var >= 0 && !t->v[id].known) {
		rat_t v;
		rat_init(v);
		rat_set_var(v, var);
		declare_checked(t, id, v, strcmp(fn, "sqrt") == 0);
		rat_clear(v);
	}
	return id;
}

int tree_call_valued(tree_t *t, const char *fn, int a, int b, rat_srcptr value)
{
	int id = intern(t, b < 0 ? N_CALL : N_CALL2, a, b, -1, fn, NULL);
	declare_checked(t, id, value, 1);
	return id;
}

int tree_call2(tree_t *t, const char *fn, int a, int b)
{
	return intern(t, N_CALL2, a, b, -1, fn, NULL);
}

int tree_call_declared(tree_t *t, const char *fn, int a, rat_srcptr value)
{
	int id = intern(t, N_CALL, a, -1, -1, fn, NULL);
	declare_checked(t, id, value, 0);
	return id;
}

int tree_scale_up(tree_t *t, int a, int b, int c, int var)
{
	int id = intern(t, N_SCALE, a, b, c, "up", NULL);
	if (!t->v[id].known) {
		rat_set_var(t->v[id].value, var);
		t->v[id].known = 1;
	}
	return id;
}

int tree_scale(tree_t *t, int a, int b, int c, int var)
{
	int id = intern(t, N_SCALE, a, b, c, NULL, NULL);
	if (!t->v[id].known) {
		rat_set_var(t->v[id].value, var);
		t->v[id].known = 1;
	}
	return id;
}

int tree_declare(tree_t *t, int node, rat_srcptr value)
{
	value_t *r = &t->v[node];
	if (!r->known || !rat_equal_mod(r->value, value, t->rel)) {
		fprintf(stderr, "axisrot-gen: cannot prove a node equal to ");
		rat_fprint_short(stderr, value, 240);
		fputc('\n', stderr);
		t->failed = 1;
		return node;
	}
	rat_set(r->value, value);
	return node;
}

void tree_name(tree_t *t, int node, const char *name)
{
	if (t->n[node].op == N_PARAM || t->n[node].op == N_CONST)
		return;
	free(t->n[node].name);
	t->n[node].name = xstrdup(name);
}

/* ---------------------------------------------------------------- printing */

void print_ctx_init(print_ctx_t *p, const tree_t *t, const prec_t *eval)
{
	memset(p, 0, sizeof *p);
	p->t = t;
	p->eval = eval;
	p->helper = "axisrot__";
}

const char *tree_trig_name(int k, char *buf)
{
	if (k == 0)
		return "trig";
	snprintf(buf, 16, "trig%d", k + 1);
	return buf;
}

/* The pair printed for angle a, or -1. */
static int trig_index(const print_ctx_t *p, int a)
{
	for (int k = 0; k < p->ntrig; k++)
		if (p->trig_of[k] == a)
			return k;
	return -1;
}

/* The double-word helper of a sine or cosine call: of radians, of
   degrees, or the pair sin and 1 - cos of degrees */
static const char *dd_trig_helper(const char *fn)
{
	if (tree_is_degree_pair(fn))
		return "sinvers_deg";
	return strcmp(fn, "sind") == 0 || strcmp(fn, "cosd") == 0 ? "sincos_deg" : "sincos";
}

/* the field of a's pair: trig.c, trig2.s, ... */
static void print_trig_field(FILE *out, const print_ctx_t *p, int a, char field)
{
	char buf[16];
	fprintf(out, "%s.%c", tree_trig_name(trig_index(p, a), buf), field);
}

/* Is n a sine or cosine, of radians or of degrees, that the fast style's
   helper HELPERsincos or HELPERfast_sincosd gives? */
static int fast_trig_call(const print_ctx_t *p, const node_t *n)
{
	return p->fast_trig && n->op == N_CALL
	       && (strcmp(n->text, "sin") == 0 || strcmp(n->text, "cos") == 0 || strcmp(n->text, "sind") == 0
		   || strcmp(n->text, "cosd") == 0);
}

/* That helper's name, after HELPER */
static const char *fast_trig_helper(const print_ctx_t *p, const node_t *n)
{
	return n->text[3] == 'd' ? fast_trig_deg_name(p->fast_trig_fma) : fast_trig_name(p->fast_trig_fma);
}

/* A pair of sin and cos of a to declare: its name, or NULL. */
static const char *new_trig(print_ctx_t *p, int a, char *buf)
{
	if (trig_index(p, a) >= 0 || p->ntrig == TREE_MAX_TRIG)
		return NULL;
	p->trig_of[p->ntrig] = a;
	return tree_trig_name(p->ntrig++, buf);
}

void print_ctx_clear(print_ctx_t *p)
{
	if (p->names)
		for (int i = 0; i < p->t->count; i++)
			free(p->names[i]);
	if (p->reuse)
		for (int i = 0; i < p->t->count; i++)
			free(p->reuse[i]);
	free(p->reuse);
	p->reuse = NULL;
	free(p->names);
	free(p->uses);
	free(p->side);
	free(p->fused);
	p->names = NULL;
	p->uses = NULL;
	p->side = NULL;
	p->fused = NULL;
}

static int prec(const node_t *n)
{
	switch (n->op) {
	case N_ADD: case N_SUB: return 1;
	case N_MUL: case N_DIV: return 2;
	case N_NEG: return 3;
	default: return 4;
	}
}

static void count_uses(print_ctx_t *p, int id)
{
	const node_t *n = &p->t->n[id];
	/* what an earlier printing computed is read, not computed again */
	if (p->uses[id]++ > 0 || (p->reuse && p->reuse[id]))
		return;
	if (n->a >= 0) count_uses(p, n->a);
	if (n->b >= 0) count_uses(p, n->b);
	if (n->c >= 0) count_uses(p, n->c);
}

static int is_temp(const print_ctx_t *p, int id)
{
	const node_t *n = &p->t->n[id];
	if (n->op == N_PARAM || n->op == N_CONST || (p->fused && p->fused[id]))
		return 0;
	return n->name != NULL || p->uses[id] > 1 || n->op == N_SCALE || (p->reuse && p->reuse[id]);
}

static void print_const(FILE *out, const print_ctx_t *p, const mpq_t q)
{
	/* constants are dyadic and small: print them exactly */
	mpz_srcptr den = mpq_denref(q);
	if (mpz_popcount(den) != 1 || mpz_sizeinbase(den, 2) > 60 || mpz_sizeinbase(mpq_numref(q), 2) > 53)
		fatal("the constant %s is not a dyadic rational of at most 53 bits, which the C printer writes exactly",
		      mpq_get_str(NULL, 10, q));
	fprintf(out, "%.17g%s%s", mpq_get_d(q), mpz_cmp_ui(den, 1) == 0 ? ".0" : "", p->eval->csuffix);
}

static void print_node(FILE *out, print_ctx_t *p, int id, int top);
static void print_dd_operand(FILE *out, print_ctx_t *p, int id);
static int print_fma(FILE *out, print_ctx_t *p, int id);

int tree_is_power_of_two(const node_t *n)
{
	mpz_srcptr num = mpq_numref(n->q);
	if (n->op == N_SCALE)
		return 1;
	/* +-2^k: its lowest set bit is its highest (the denominator of a
	   dyadic constant is a power of two) */
	return n->op == N_CONST && mpz_sgn(num) != 0 && mpz_scan1(num, 0) == mpz_sizeinbase(num, 2) - 1;
}

/* In the compensated evaluation, is node id a double-word value?  Plain
   are the parameters, constants, exact scalings (products by a power of
   two of plain values), with plain_trig sin and cos, and what an earlier
   printing declared; in a loop over points, what depends on the point is
   a double-word as the rest is. */
static int dd_of(const tree_t *t, int id, char *const *reuse, int plain_trig)
{
	const node_t *n = &t->n[id];
	if (reuse && reuse[id])
		return 0;
	switch (n->op) {
	case N_PARAM: case N_CONST: case N_SCALE: case N_CALL2:
		return 0;
	case N_CALL:    /* sqrt, sin and cos have double-word forms */
		if (plain_trig && (strcmp(n->text, "sin") == 0 || strcmp(n->text, "cos") == 0))
			return 0;
		return strcmp(n->text, "fabs") != 0;
	case N_NEG:
		return dd_of(t, n->a, reuse, plain_trig);
	case N_MUL:
		return dd_of(t, n->a, reuse, plain_trig) || dd_of(t, n->b, reuse, plain_trig)
		       || !(tree_is_power_of_two(&t->n[n->a]) || tree_is_power_of_two(&t->n[n->b]));
	default:
		return 1;
	}
}

static int is_dd(const print_ctx_t *p, int id)
{
	return p->dd && dd_of(p->t, id, p->reuse, p->plain_trig);
}

int tree_dd_node(const tree_t *t, int id)
{
	return dd_of(t, id, NULL, 0);
}

int tree_dd_node_plain_trig(const tree_t *t, int id)
{
	return dd_of(t, id, NULL, 1);
}

char **tree_reused_names(const print_ctx_t *from, const print_ctx_t *to)
{
	char **reuse = xcalloc((size_t)to->t->count, sizeof *reuse);
	for (int i = 0; i < to->t->count && from->names; i++)
		if (from->names[i] && !is_dd(to, i))
			reuse[i] = xstrdup(from->names[i]);
	return reuse;
}

static void print_operand(FILE *out, print_ctx_t *p, int id, int parent_prec, int right)
{
	const node_t *n = &p->t->n[id];
	int pr = is_temp(p, id) || is_dd(p, id) ? 4 : prec(n);
	int paren = right ? pr <= parent_prec : pr < parent_prec;
	if (is_dd(p, id) && !is_temp(p, id) && n->op == N_DIV && p->t->n[n->b].op == N_SCALE && is_dd(p, n->a)) {
		/* rounded, then scaled back: rounded once where that underflows */
		fprintf(out, "%s_round_div2(", p->dd);
		print_dd_operand(out, p, n->a);
		fputs(", ", out);
		print_dd_operand(out, p, n->b);
		fputc(')', out);
		return;
	}
	if (is_dd(p, id)) {    /* a plain use of a double-word value */
		fprintf(out, "%s_round(", p->dd);
		print_node(out, p, id, 0);
		fputc(')', out);
		return;
	}
	if (paren && pr < 4)
		fputc('(', out);
	print_node(out, p, id, 0);
	if (paren && pr < 4)
		fputc(')', out);
}

/* sin and 1 - cos of an angle in degrees, from one call of the helpers'
   sinvers_deg (its fields s and v): the names' first letters are the
   fields' */
unsigned char *tree_cone(const tree_t *t, int root, int trig_args)
{
	unsigned char *in = xcalloc((size_t)t->count, 1);
	in[root] = 1;
	for (int i = root; i >= 0; i--) {
		const node_t *n = &t->n[i];
		if (!in[i] || (!trig_args && n->op == N_CALL && (!strcmp(n->text, "sin") || !strcmp(n->text, "cos"))))
			continue;
		if (n->a >= 0)
			in[n->a] = 1;
		if (n->b >= 0)
			in[n->b] = 1;
		if (n->c >= 0)
			in[n->c] = 1;
	}
	return in;
}

int tree_is_trig(const node_t *n)
{
	static const char *const names[] = {"sin", "cos", "sind", "cosd", "sin_deg", "vers_deg"};
	if (n->op != N_CALL)
		return 0;
	for (size_t k = 0; k < sizeof names / sizeof names[0]; k++)
		if (strcmp(n->text, names[k]) == 0)
			return 1;
	return 0;
}

int tree_direction_difference(const tree_t *t, int i)
{
	static const char *const pairs[3][2] = {{"d", "a"}, {"e", "b"}, {"f", "c"}};
	const node_t *n = &t->n[i];
	if (n->op != N_SUB || t->n[n->a].op != N_PARAM || t->n[n->b].op != N_PARAM)
		return -1;
	for (int k = 0; k < 3; k++)
		if (strcmp(t->n[n->a].text, pairs[k][0]) == 0 && strcmp(t->n[n->b].text, pairs[k][1]) == 0)
			return k;
	return -1;
}

int tree_reads(const tree_t *t, int i, const char *flag)
{
	const node_t *n = &t->n[i];
	int ops[3] = {n->a, n->b, n->c};
	for (int k = 0; k < 3; k++)
		if (ops[k] >= 0 && flag[ops[k]])
			return 1;
	return 0;
}

/* a parameter, or a product of one by powers of two */
static int scaled_param(const tree_t *t, int i)
{
	const node_t *n = &t->n[i];
	if (n->op == N_PARAM)
		return 1;
	if (n->op != N_MUL)
		return 0;
	return (tree_is_power_of_two(&t->n[n->a]) && scaled_param(t, n->b))
	       || (tree_is_power_of_two(&t->n[n->b]) && scaled_param(t, n->a));
}

int tree_sum_of_squares(const tree_t *t, int i, int *a, int *b)
{
	const node_t *n = &t->n[i];
	if (n->op != N_ADD || t->n[n->a].op != N_MUL || t->n[n->b].op != N_MUL)
		return 0;
	*a = t->n[n->a].a;
	*b = t->n[n->b].a;
	return t->n[n->a].b == *a && t->n[n->b].b == *b && scaled_param(t, *a) && scaled_param(t, *b);
}

const char *const tree_batch_loop[] = {"px", "py", "pz", NULL};

char *tree_loop_variant(const tree_t *t, const char *const *loop)
{
	char *variant = xcalloc((size_t)t->count, 1);
	/* operands come before the nodes that use them */
	for (int i = 0; i < t->count; i++) {
		const node_t *n = &t->n[i];
		if (n->op == N_PARAM)
			for (const char *const *l = loop; *l; l++)
				variant[i] |= strcmp(*l, n->text) == 0;
		if (n->a >= 0) variant[i] |= variant[n->a];
		if (n->b >= 0) variant[i] |= variant[n->b];
		if (n->c >= 0) variant[i] |= variant[n->c];
	}
	return variant;
}

int tree_is_degree_pair(const char *fn)
{
	return strcmp(fn, "sin_deg") == 0 || strcmp(fn, "vers_deg") == 0;
}

/* Node id as the double-word helpers take it: in its own kind. */
static void print_dd_operand(FILE *out, print_ctx_t *p, int id)
{
	const node_t *n = &p->t->n[id];
	if (!is_dd(p, id) && !is_temp(p, id) && n->op != N_PARAM && n->op != N_CONST && prec(n) < 4) {
		fputc('(', out);
		print_node(out, p, id, 0);
		fputc(')', out);
	} else {
		print_node(out, p, id, 0);
	}
}

/* A double-word node: its helper, named by the kinds of its operands (q a
   double-word, d a plain value), e.g. axisrot__dd_mul_qd(x, y). */
static void print_dd_node(FILE *out, print_ctx_t *p, const node_t *n)
{
	static const char *const names[] = {[N_ADD] = "add", [N_SUB] = "sub", [N_MUL] = "mul", [N_DIV] = "div"};
	int a = n->a, b = n->b;
	switch (n->op) {
	case N_NEG:
		fprintf(out, "%s_neg(", p->dd);
		print_dd_operand(out, p, a);
		fputc(')', out);
		return;
	case N_CALL:
		if (strcmp(n->text, "sqrt") == 0) {
			fprintf(out, "%s_sqrt_%c(", p->dd, is_dd(p, a) ? 'q' : 'd');
			print_dd_operand(out, p, a);
			fputc(')', out);
		} else if (trig_index(p, a) >= 0) {    /* sin, cos: of a plain argument */
			print_trig_field(out, p, a, n->text[0]);
		} else {
			fprintf(out, "%s_%s(", p->dd, dd_trig_helper(n->text));
			print_operand(out, p, a, 0, 0);
			fprintf(out, ").%c", n->text[0]);
		}
		return;
	case N_ADD: case N_SUB: case N_MUL: case N_DIV:
		if (n->op == N_DIV && p->t->n[b].op == N_SCALE && is_dd(p, a)) {
			/* by a power of two: exact, part by part */
			fprintf(out, "%s_div2_qd(", p->dd);
			print_dd_operand(out, p, a);
			fputs(", ", out);
			print_dd_operand(out, p, b);
			fputc(')', out);
			return;
		}
		/* plain first is written second where the operation commutes */
		if ((n->op == N_ADD || n->op == N_MUL) && !is_dd(p, a) && is_dd(p, b)) {
			int s = a;
			a = b;
			b = s;
		}
		fprintf(out, "%s_%s_%c%c(", p->dd, names[n->op], is_dd(p, a) ? 'q' : 'd', is_dd(p, b) ? 'q' : 'd');
		print_dd_operand(out, p, a);
		fputs(", ", out);
		print_dd_operand(out, p, b);
		fputc(')', out);
		return;
	default:
		fatal("internal: no double-word form of this node");
	}
}

/* x*y + z, x*y - z, z - x*y as one fma, where the plan (fma.h) fuses the
   product: fma(x, y, z) is x*y + z exactly, so the value proved for the
   sum is the value of the call. */
static int print_fma(FILE *out, print_ctx_t *p, int id)
{
	const node_t *n = &p->t->n[id];
	const node_t *m;
	int z, negate_product = 0, negate_z = 0;
	if (!p->side || !p->side[id])
		return 0;
	if (p->side[id] == 1) {
		m = &p->t->n[n->a];
		z = n->b;
		negate_z = n->op == N_SUB;
	} else {
		m = &p->t->n[n->b];
		z = n->a;
		negate_product = n->op == N_SUB;
	}
	fprintf(out, "fma%s(", p->eval->suffix);
	if (negate_product)
		fputc('-', out);
	print_operand(out, p, m->a, negate_product ? 3 : 0, 1);
	fputs(", ", out);
	print_node(out, p, m->b, 0);
	fputs(", ", out);
	if (negate_z)
		fputc('-', out);
	print_operand(out, p, z, negate_z ? 3 : 0, 1);
	fputc(')', out);
	return 1;
}

static void print_node(FILE *out, print_ctx_t *p, int id, int top)
{
	const node_t *n = &p->t->n[id];
	const char *sfx = p->eval->suffix;
	if (!top && is_temp(p, id)) {
		fputs(p->names[id], out);
		return;
	}
	if (is_dd(p, id)) {
		print_dd_node(out, p, n);
		return;
	}
	switch (n->op) {
	case N_PARAM:
		if (p->cast)
			fprintf(out, "(%s)%s", p->cast, n->text);
		else
			fputs(n->text, out);
		break;
	case N_CONST:
		if (mpq_sgn(n->q) < 0)
			fputc('(', out);
		print_const(out, p, n->q);
		if (mpq_sgn(n->q) < 0)
			fputc(')', out);
		break;
	case N_ADD: case N_SUB:
		if (print_fma(out, p, id))
			break;
		/* fall through */
	case N_MUL: case N_DIV: {
		static const char ops[] = {[N_ADD] = '+', [N_SUB] = '-', [N_MUL] = '*', [N_DIV] = '/'};
		print_operand(out, p, n->a, prec(n), 0);
		fprintf(out, " %c ", ops[n->op]);
		print_operand(out, p, n->b, prec(n), 1);
		break;
	}
	case N_NEG:
		fputc('-', out);
		print_operand(out, p, n->a, 3, 1);
		break;
	case N_CALL:
		if (tree_is_degree_pair(n->text)) {
			if (trig_index(p, n->a) >= 0) {
				print_trig_field(out, p, n->a, n->text[0]);
				break;
			}
			if (p->fast_trig)
				fprintf(out, "%s%s(", p->helper, fast_trig_sinvers_name(p->fast_trig_fma));
			else
				fprintf(out, "%ssinvers_deg%s(", p->helper, sfx);
			print_operand(out, p, n->a, 0, 0);
			fprintf(out, ").%c", n->text[0]);
			break;
		}
		if (fast_trig_call(p, n)) {
			if (trig_index(p, n->a) >= 0) {
				print_trig_field(out, p, n->a, n->text[0]);
				break;
			}
			fprintf(out, "%s%s(", p->helper, fast_trig_helper(p, n));
			print_operand(out, p, n->a, 0, 0);
			fprintf(out, ").%c", n->text[0]);
			break;
		}
		/* sind and cosd are the helpers' */
		fprintf(out, "%s%s%s(", strcmp(n->text, "sind") && strcmp(n->text, "cosd") ? "" : p->helper,
			n->text, sfx);
		print_operand(out, p, n->a, 0, 0);
		fputc(')', out);
		break;
	case N_CALL2:
		fprintf(out, "%s%s(", n->text, sfx);
		print_operand(out, p, n->a, 0, 0);
		fputs(", ", out);
		print_operand(out, p, n->b, 0, 0);
		fputc(')', out);
		break;
	case N_SCALE:
		fprintf(out, "%sscale%s%s(", p->helper, n->text ? "_up" : "", sfx);
		print_operand(out, p, n->a, 0, 0);
		fputs(", ", out);
		print_operand(out, p, n->b, 0, 0);
		fputs(", ", out);
		print_operand(out, p, n->c, 0, 0);
		fputc(')', out);
		break;
	}
}

static void print_assignments(FILE *out, print_ctx_t *p, const int *roots, char *const *lhs,
			      int nroots, const char *indent, const char *cast_out)
{
	for (int k = 0; k < nroots; k++) {
		fprintf(out, "%s%s = ", indent, lhs[k]);
		if (cast_out)
			fprintf(out, "(%s)", cast_out);
		print_operand(out, p, roots[k], cast_out ? 3 : 0, 0);
		fputs(";\n", out);
	}
}

/* Count the uses of every node from the roots, and mark (in the array
   returned) the nodes that depend on the loop's parameters; the invariant
   operands of per-point nodes get 2 uses, to be computed once, before. */
static char *mark_variant(print_ctx_t *p, const int *roots, int nroots, const char *const *loop)
{
	const tree_t *t = p->t;
	char *variant = tree_loop_variant(t, loop);
	for (int i = 0; i < t->count; i++)
		p->uses[i] = 0;
	for (int k = 0; k < nroots; k++)
		count_uses(p, roots[k]);
	for (int i = 0; i < t->count; i++) {
		const node_t *n = &t->n[i];
		int ops[3] = {n->a, n->b, n->c};
		if (!p->uses[i] || !variant[i])
			continue;
		for (int k = 0; k < 3; k++) {
			int o = ops[k];
			if (o >= 0 && !variant[o] && t->n[o].op != N_PARAM && t->n[o].op != N_CONST && p->uses[o] < 2)
				p->uses[o] = 2;
		}
	}
	return variant;
}

/* The products fused into the sums that read them (fma.h); one that more
   than one sum computes again makes its operands temporaries, computed
   once. */
static void plan_fma(print_ctx_t *p, const char *variant)
{
	const tree_t *t = p->t;
	if (!p->side) {
		p->side = xcalloc((size_t)t->count, sizeof *p->side);
		p->fused = xcalloc((size_t)t->count, 1);
	}
	fma_plan(t, p->uses, variant, p->side, p->fused);
	for (int m = 0; m < t->count; m++) {
		const node_t *n = &t->n[m];
		if (!p->fused[m] || p->uses[m] < 2)
			continue;
		if (t->n[n->a].op != N_PARAM && t->n[n->a].op != N_CONST && p->uses[n->a] < 2)
			p->uses[n->a] = 2;
		if (t->n[n->b].op != N_PARAM && t->n[n->b].op != N_CONST && p->uses[n->b] < 2)
			p->uses[n->b] = 2;
	}
}

void tree_fma_plan(const tree_t *t, const int *roots, int nroots, const char *const *loop, signed char *side,
		   char *fused)
{
	print_ctx_t p;
	char *variant;
	print_ctx_init(&p, t, &precs[PREC_DOUBLE]);
	p.names = xcalloc((size_t)t->count, sizeof *p.names);
	p.uses = xcalloc((size_t)t->count, sizeof *p.uses);
	variant = mark_variant(&p, roots, nroots, loop);
	fma_plan(t, p.uses, variant, side, fused);
	free(variant);
	print_ctx_clear(&p);
}

void tree_print_part(FILE *out, print_ctx_t *p, const int *roots, char *const *lhs, int nroots,
		     const char *indent, const char *cast_out, const char *const *loop, print_part_t part)
{
	const tree_t *t = p->t;
	char *variant;
	if (!p->names) {
		p->names = xcalloc((size_t)t->count, sizeof *p->names);
		p->uses = xcalloc((size_t)t->count, sizeof *p->uses);
	}
	variant = mark_variant(p, roots, nroots, loop);
	if (p->fma && !p->dd)
		plan_fma(p, variant);
	if (part == PRINT_INVARIANT)
		p->ntrig = 0;
	for (int i = 0; i < t->count; i++) {
		const node_t *n = &t->n[i];
		if (!p->uses[i] || !is_temp(p, i))
			continue;
		if (p->reuse && p->reuse[i]) {    /* declared by the earlier printing */
			if (!p->names[i])
				p->names[i] = xstrdup(p->reuse[i]);
			continue;
		}
		if (!p->names[i]) {
			char buf[64];
			if (n->name)
				snprintf(buf, sizeof buf, "%s%s", n->name, p->suffix ? p->suffix : "");
			else
				snprintf(buf, sizeof buf, "t%d", p->temps++);
			p->names[i] = xstrdup(buf);
		}
		if ((part == PRINT_INVARIANT) == !variant[i]) {
			/* sin and cos of each angle, from one double-word sincos */
			char buf[16];
			const char *pair;
			if (is_dd(p, i) && n->op == N_CALL && strcmp(n->text, "sqrt") != 0
			    && (pair = new_trig(p, n->a, buf))) {
				fprintf(out, "%sconst %s_%s %s = %s_%s(", indent, p->dd,
					tree_is_degree_pair(n->text) ? "sv" : "sc", pair, p->dd, dd_trig_helper(n->text));
				print_operand(out, p, n->a, 0, 0);
				fputs(");\n", out);
			} else if (!is_dd(p, i) && n->op == N_CALL && fast_trig_call(p, n)
				   && (pair = new_trig(p, n->a, buf))) {
				fprintf(out, "%sconst %ssc %s = %s%s(", indent, p->helper, pair, p->helper,
					fast_trig_helper(p, n));
				print_operand(out, p, n->a, 0, 0);
				fputs(");\n", out);
			} else if (!is_dd(p, i) && n->op == N_CALL && tree_is_degree_pair(n->text)
				   && (pair = new_trig(p, n->a, buf))) {
				/* the plain helpers' pair, of the evaluation type (the
				   fast style's own in double) */
				if (p->fast_trig)
					fprintf(out, "%sconst %ssv %s = %s%s(", indent, p->helper, pair, p->helper,
						fast_trig_sinvers_name(p->fast_trig_fma));
				else
					fprintf(out, "%sconst %ssv%s %s = %ssinvers_deg%s(", indent, p->helper,
						p->eval->suffix, pair, p->helper, p->eval->suffix);
				print_operand(out, p, n->a, 0, 0);
				fputs(");\n", out);
			}
			fprintf(out, "%sconst %s %s = ", indent, is_dd(p, i) ? p->dd : p->eval->type, p->names[i]);
			print_node(out, p, i, 1);
			fputs(";\n", out);
		}
	}
	if (part == PRINT_VARIANT)
		print_assignments(out, p, roots, lhs, nroots, indent, cast_out);
	free(variant);
}

void tree_print(FILE *out, print_ctx_t *p, const int *roots, char *const *lhs, int nroots,
		const char *indent, const char *cast_out)
{
	static const char *const none[] = {NULL};
	tree_print_part(out, p, roots, lhs, nroots, indent, cast_out, none, PRINT_INVARIANT);
	tree_print_part(out, p, roots, lhs, nroots, indent, cast_out, none, PRINT_VARIANT);
}
