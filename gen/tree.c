/* tree -- the code the generator emits, as a hash-consed expression DAG in
   which every node also carries its exact symbolic value, so that what is
   printed is what is proved */
#include "tree.h"

#include <stdlib.h>
#include <string.h>

#include "util.h"

void tree_init(tree_t *t, const rel_t *rel, const char *ftype)
{
	memset(t, 0, sizeof *t);
	t->sincos_of = -1;
	t->rel = rel;
	t->ftype = ftype;
	t->helper = "axisrot__";
	if (strcmp(ftype, "long double") == 0)
		t->fsuffix = "l", t->csuffix = "L";
	else if (strcmp(ftype, "float") == 0)
		t->fsuffix = "f", t->csuffix = "f";
	else
		t->fsuffix = t->csuffix = "";
}

void tree_clear(tree_t *t)
{
	for (int i = 0; i < t->count; i++) {
		free(t->n[i].text);
		free(t->n[i].name);
		mpq_clear(t->n[i].q);
		rat_clear(t->n[i].value);
	}
	free(t->n);
	t->n = NULL;
	t->count = t->alloc = 0;
}

static int same_text(const char *a, const char *b)
{
	return (!a && !b) || (a && b && strcmp(a, b) == 0);
}

/* The node (op, a, b, c, text, q) if it exists, else a new one. */
static int intern(tree_t *t, node_op op, int a, int b, int c, const char *text, const mpq_t q)
{
	node_t *n;
	for (int i = 0; i < t->count; i++) {
		n = &t->n[i];
		if (n->op == op && n->a == a && n->b == b && n->c == c && same_text(n->text, text)
		    && (op != N_CONST || mpq_equal(n->q, q)))
			return i;
	}
	if (t->count == t->alloc) {
		t->alloc = t->alloc ? 2 * t->alloc : 64;
		t->n = xrealloc(t->n, (size_t)t->alloc * sizeof *t->n);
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
	rat_init(n->value);
	return t->count++;
}

/* Compute the value of a binary node from its operands. */
static void value_binary(tree_t *t, int id)
{
	node_t *n = &t->n[id];
	node_t *x = &t->n[n->a], *y = &t->n[n->b];
	if (!x->has_value || !y->has_value)
		return;
	switch (n->op) {
	case N_ADD: rat_add(n->value, x->value, y->value); break;
	case N_SUB: rat_sub(n->value, x->value, y->value); break;
	case N_MUL: rat_mul(n->value, x->value, y->value); break;
	case N_DIV:
		if (!rat_div(n->value, x->value, y->value)) {
			fprintf(stderr, "axisrot-gen: internal: divisor without a monomial value\n");
			t->failed = 1;
			return;
		}
		break;
	default: return;
	}
	rat_normalize(n->value, t->rel);
	n->has_value = 1;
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
	if (!t->n[id].has_value)
		value_binary(t, id);
	return id;
}

int tree_param(tree_t *t, const char *cname, int var)
{
	int id = intern(t, N_PARAM, -1, -1, -1, cname, NULL);
	if (var >= 0 && !t->n[id].has_value) {
		rat_set_var(t->n[id].value, var);
		t->n[id].has_value = 1;
	}
	return id;
}

int tree_const_q(tree_t *t, const mpq_t q)
{
	int id = intern(t, N_CONST, -1, -1, -1, NULL, q);
	if (!t->n[id].has_value) {
		poly_set_q(t->n[id].value->num, q);
		t->n[id].has_value = 1;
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
	if (!t->n[id].has_value && t->n[a].has_value) {
		rat_neg(t->n[id].value, t->n[a].value);
		t->n[id].has_value = 1;
	}
	return id;
}

static void declare_checked(tree_t *t, int id, rat_srcptr value, int square_of_args)
{
	node_t *n = &t->n[id];
	if (n->has_value)
		return;
	rat_set(n->value, value);
	rat_normalize(n->value, t->rel);
	n->has_value = 1;
	if (square_of_args) {
		/* value^2 must equal a (sqrt) or a^2 + b^2 (hypot) */
		rat_t sq, arg, t2;
		rat_init(sq);
		rat_init(arg);
		rat_init(t2);
		rat_mul(sq, n->value, n->value);
		if (n->b < 0) {
			rat_set(arg, t->n[n->a].value);
		} else {
			rat_mul(arg, t->n[n->a].value, t->n[n->a].value);
			rat_mul(t2, t->n[n->b].value, t->n[n->b].value);
			rat_add(arg, arg, t2);
		}
		if (!t->n[n->a].has_value || (n->b >= 0 && !t->n[n->b].has_value)
		    || !rat_equal_mod(sq, arg, t->rel)) {
			fprintf(stderr, "axisrot-gen: cannot prove %s(...) = ", n->text);
			rat_fprint(stderr, value);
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
	if (var >= 0 && !t->n[id].has_value) {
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

int tree_scale(tree_t *t, int a, int b, int c)
{
	int id = intern(t, N_SCALE, a, b, c, NULL, NULL);
	if (!t->n[id].has_value) {
		rat_set_var(t->n[id].value, V_sigma);
		t->n[id].has_value = 1;
	}
	return id;
}

int tree_declare(tree_t *t, int node, rat_srcptr value)
{
	node_t *n = &t->n[node];
	if (!n->has_value || !rat_equal_mod(n->value, value, t->rel)) {
		fprintf(stderr, "axisrot-gen: cannot prove a node equal to ");
		rat_fprint(stderr, value);
		fputc('\n', stderr);
		t->failed = 1;
		return node;
	}
	rat_set(n->value, value);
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

static int prec(const node_t *n)
{
	switch (n->op) {
	case N_ADD: case N_SUB: return 1;
	case N_MUL: case N_DIV: return 2;
	case N_NEG: return 3;
	default: return 4;
	}
}

static void count_uses(tree_t *t, int id)
{
	node_t *n = &t->n[id];
	if (n->uses++ > 0)
		return;
	if (n->a >= 0) count_uses(t, n->a);
	if (n->b >= 0) count_uses(t, n->b);
	if (n->c >= 0) count_uses(t, n->c);
}

static int is_temp(const node_t *n)
{
	if (n->op == N_PARAM || n->op == N_CONST)
		return 0;
	return n->name != NULL || n->uses > 1 || n->op == N_SCALE;
}

static void print_const(FILE *out, tree_t *t, const mpq_t q)
{
	/* constants are dyadic and small: print them exactly */
	mpz_srcptr den = mpq_denref(q);
	if (mpz_popcount(den) != 1 || mpz_sizeinbase(den, 2) > 60 || mpz_sizeinbase(mpq_numref(q), 2) > 53)
		fatal("constant is not a short dyadic rational");
	fprintf(out, "%.17g%s%s", mpq_get_d(q), mpz_cmp_ui(den, 1) == 0 ? ".0" : "", t->csuffix);
}

static void print_node(FILE *out, tree_t *t, int id, int top);
static int print_fma(FILE *out, tree_t *t, const node_t *n);

/* A product by a power of two (a constant or N_SCALE) of a plain value:
   exact, so it stays plain in the compensated evaluation. */
static int is_dd(const tree_t *t, int id);

static int is_power_of_two(const node_t *n)
{
	mpz_srcptr num = mpq_numref(n->q);
	if (n->op == N_SCALE)
		return 1;
	/* +-2^k: its lowest set bit is its highest (the denominator of a
	   dyadic constant is a power of two) */
	return n->op == N_CONST && mpz_sgn(num) != 0 && mpz_scan1(num, 0) == mpz_sizeinbase(num, 2) - 1;
}

/* In the compensated evaluation, is node id a double-word value?  Plain
   are the parameters, constants, exact scalings, and, in a loop over
   points, everything per point. */
static int is_dd(const tree_t *t, int id)
{
	const node_t *n = &t->n[id];
	if (!t->dd || (t->variant && t->variant[id]))
		return 0;
	switch (n->op) {
	case N_PARAM: case N_CONST: case N_SCALE: case N_CALL2:
		return 0;
	case N_CALL:    /* sqrt, sin and cos have double-word forms */
		return strcmp(n->text, "fabs") != 0;
	case N_NEG:
		return is_dd(t, n->a);
	case N_MUL:
		return is_dd(t, n->a) || is_dd(t, n->b)
		       || !(is_power_of_two(&t->n[n->a]) || is_power_of_two(&t->n[n->b]));
	default:
		return 1;
	}
}

static void print_operand(FILE *out, tree_t *t, int id, int parent_prec, int right)
{
	node_t *n = &t->n[id];
	int p = is_temp(n) || is_dd(t, id) ? 4 : prec(n);
	int paren = right ? p <= parent_prec : p < parent_prec;
	if (is_dd(t, id)) {    /* a plain use of a double-word value */
		fprintf(out, "%s_round(", t->dd);
		print_node(out, t, id, 0);
		fputc(')', out);
		return;
	}
	if (paren && p < 4)
		fputc('(', out);
	print_node(out, t, id, 0);
	if (paren && p < 4)
		fputc(')', out);
}

/* Node id as the double-word helpers take it: in its own kind. */
static void print_dd_operand(FILE *out, tree_t *t, int id)
{
	node_t *n = &t->n[id];
	if (!is_dd(t, id) && !is_temp(n) && n->op != N_PARAM && n->op != N_CONST && prec(n) < 4) {
		fputc('(', out);
		print_node(out, t, id, 0);
		fputc(')', out);
	} else {
		print_node(out, t, id, 0);
	}
}

/* A double-word node: its helper, named by the kinds of its operands (q a
   double-word, d a plain value), e.g. axisrot__dd_mul_qd(x, y). */
static void print_dd_node(FILE *out, tree_t *t, const node_t *n)
{
	static const char *const names[] = {[N_ADD] = "add", [N_SUB] = "sub", [N_MUL] = "mul", [N_DIV] = "div"};
	int a = n->a, b = n->b;
	switch (n->op) {
	case N_NEG:
		fprintf(out, "%s_neg(", t->dd);
		print_dd_operand(out, t, a);
		fputc(')', out);
		return;
	case N_CALL:
		if (strcmp(n->text, "sqrt") == 0) {
			fprintf(out, "%s_sqrt_%c(", t->dd, is_dd(t, a) ? 'q' : 'd');
			print_dd_operand(out, t, a);
			fputc(')', out);
		} else if (t->sincos_of == a) {    /* sin, cos: of a plain argument */
			fprintf(out, "trig.%c", n->text[0]);
		} else {
			fprintf(out, "%s_sincos(", t->dd);
			print_operand(out, t, a, 0, 0);
			fprintf(out, ").%c", n->text[0]);
		}
		return;
	case N_ADD: case N_SUB: case N_MUL: case N_DIV:
		/* plain first is written second where the operation commutes */
		if ((n->op == N_ADD || n->op == N_MUL) && !is_dd(t, a) && is_dd(t, b)) {
			int s = a;
			a = b;
			b = s;
		}
		fprintf(out, "%s_%s_%c%c(", t->dd, names[n->op], is_dd(t, a) ? 'q' : 'd', is_dd(t, b) ? 'q' : 'd');
		print_dd_operand(out, t, a);
		fputs(", ", out);
		print_dd_operand(out, t, b);
		fputc(')', out);
		return;
	default:
		fatal("internal: no double-word form of this node");
	}
}

/* x*y + z, x*y - z, z - x*y as one fma, when the product is printed inline
   (not a temporary): fma(x, y, z) is x*y + z exactly, so the value proved
   for the sum is the value of the call. */
static int print_fma(FILE *out, tree_t *t, const node_t *n)
{
	const node_t *a = &t->n[n->a], *b = &t->n[n->b];
	int mul_left = a->op == N_MUL && !is_temp(a), mul_right = b->op == N_MUL && !is_temp(b);
	const node_t *m;
	int z, negate_product = 0, negate_z = 0;
	if (mul_left) {
		m = a;
		z = n->b;
		negate_z = n->op == N_SUB;
	} else if (mul_right) {
		m = b;
		z = n->a;
		negate_product = n->op == N_SUB;
	} else {
		return 0;
	}
	fprintf(out, "fma%s(", t->fsuffix);
	if (negate_product)
		fputc('-', out);
	print_operand(out, t, m->a, negate_product ? 3 : 0, 1);
	fputs(", ", out);
	print_node(out, t, m->b, 0);
	fputs(", ", out);
	if (negate_z)
		fputc('-', out);
	print_operand(out, t, z, negate_z ? 3 : 0, 1);
	fputc(')', out);
	return 1;
}

static void print_node(FILE *out, tree_t *t, int id, int top)
{
	node_t *n = &t->n[id];
	if (!top && is_temp(n)) {
		fputs(n->name, out);
		return;
	}
	if (is_dd(t, id)) {
		print_dd_node(out, t, n);
		return;
	}
	switch (n->op) {
	case N_PARAM:
		if (t->cast)
			fprintf(out, "(%s)%s", t->cast, n->text);
		else
			fputs(n->text, out);
		break;
	case N_CONST:
		if (mpq_sgn(n->q) < 0)
			fputc('(', out);
		print_const(out, t, n->q);
		if (mpq_sgn(n->q) < 0)
			fputc(')', out);
		break;
	case N_ADD: case N_SUB:
		if (t->fma && !t->dd && print_fma(out, t, n))
			break;
		/* fall through */
	case N_MUL: case N_DIV: {
		static const char ops[] = {[N_ADD] = '+', [N_SUB] = '-', [N_MUL] = '*', [N_DIV] = '/'};
		print_operand(out, t, n->a, prec(n), 0);
		fprintf(out, " %c ", ops[n->op]);
		print_operand(out, t, n->b, prec(n), 1);
		break;
	}
	case N_NEG:
		fputc('-', out);
		print_operand(out, t, n->a, 3, 1);
		break;
	case N_CALL:
		fprintf(out, "%s%s(", n->text, t->fsuffix);
		print_operand(out, t, n->a, 0, 0);
		fputc(')', out);
		break;
	case N_CALL2:
		fprintf(out, "%s%s(", n->text, t->fsuffix);
		print_operand(out, t, n->a, 0, 0);
		fputs(", ", out);
		print_operand(out, t, n->b, 0, 0);
		fputc(')', out);
		break;
	case N_SCALE:
		fprintf(out, "%sscale%s(", t->helper, t->fsuffix);
		print_operand(out, t, n->a, 0, 0);
		fputs(", ", out);
		print_operand(out, t, n->b, 0, 0);
		fputs(", ", out);
		print_operand(out, t, n->c, 0, 0);
		fputc(')', out);
		break;
	}
}

static void print_assignments(FILE *out, tree_t *t, const int *roots, char *const *lhs,
			      int nroots, const char *indent, const char *cast_out)
{
	for (int k = 0; k < nroots; k++) {
		fprintf(out, "%s%s = ", indent, lhs[k]);
		if (cast_out)
			fprintf(out, "(%s)", cast_out);
		print_operand(out, t, roots[k], cast_out ? 3 : 0, 0);
		fputs(";\n", out);
	}
}

/* Count the uses of every node from the roots, and mark (in the array
   returned) the nodes that depend on the loop's parameters; the invariant
   operands of per-point nodes get 2 uses, to be computed once, before. */
static char *mark_variant(tree_t *t, const int *roots, int nroots, const char *const *loop)
{
	char *variant = xcalloc((size_t)t->count, 1);
	for (int i = 0; i < t->count; i++)
		t->n[i].uses = 0;
	for (int k = 0; k < nroots; k++)
		count_uses(t, roots[k]);
	/* operands come before the nodes that use them */
	for (int i = 0; i < t->count; i++) {
		node_t *n = &t->n[i];
		if (n->op == N_PARAM)
			for (const char *const *l = loop; *l; l++)
				variant[i] |= strcmp(*l, n->text) == 0;
		if (n->a >= 0) variant[i] |= variant[n->a];
		if (n->b >= 0) variant[i] |= variant[n->b];
		if (n->c >= 0) variant[i] |= variant[n->c];
	}
	for (int i = 0; i < t->count; i++) {
		node_t *n = &t->n[i];
		int ops[3] = {n->a, n->b, n->c};
		if (!n->uses || !variant[i])
			continue;
		for (int k = 0; k < 3; k++) {
			node_t *o = ops[k] >= 0 ? &t->n[ops[k]] : NULL;
			if (o && !variant[ops[k]] && o->op != N_PARAM && o->op != N_CONST && o->uses < 2)
				o->uses = 2;
		}
	}
	return variant;
}

void tree_print_part(FILE *out, tree_t *t, const int *roots, char *const *lhs, int nroots,
		     const char *indent, const char *cast_out, const char *const *loop, print_part_t part)
{
	char *variant = mark_variant(t, roots, nroots, loop), buf[32];
	int temps = 0;
	t->variant = variant;
	if (part == PRINT_INVARIANT)
		t->sincos_of = -1;
	for (int i = 0; i < t->count; i++) {
		node_t *n = &t->n[i];
		if (!n->uses || !is_temp(n))
			continue;
		if (!n->name) {
			snprintf(buf, sizeof buf, "t%d", temps++);
			n->name = xstrdup(buf);
		}
		if ((part == PRINT_INVARIANT) == !variant[i]) {
			/* sin and cos of one angle, from one double-word sincos */
			if (is_dd(t, i) && n->op == N_CALL && strcmp(n->text, "sqrt") != 0
			    && t->sincos_of < 0) {
				fprintf(out, "%sconst %s_sc trig = %s_sincos(", indent, t->dd, t->dd);
				print_operand(out, t, n->a, 0, 0);
				fputs(");\n", out);
				t->sincos_of = n->a;
			}
			fprintf(out, "%sconst %s %s = ", indent, is_dd(t, i) ? t->ddtype : t->ftype, n->name);
			print_node(out, t, i, 1);
			fputs(";\n", out);
		}
	}
	if (part == PRINT_VARIANT)
		print_assignments(out, t, roots, lhs, nroots, indent, cast_out);
	t->variant = NULL;
	free(variant);
}

void tree_print(FILE *out, tree_t *t, const int *roots, char *const *lhs, int nroots,
		const char *indent, const char *cast_out)
{
	static const char *const none[] = {NULL};
	tree_print_part(out, t, roots, lhs, nroots, indent, cast_out, none, PRINT_INVARIANT);
	tree_print_part(out, t, roots, lhs, nroots, indent, cast_out, none, PRINT_VARIANT);
}
