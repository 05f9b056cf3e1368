/* SPDX-License-Identifier: MIT */
/* gappa -- Gappa scripts of the library's functions (gappa.h)

   The script states what the bound of bound.c rests on, in Gappa's terms:
   each operation of the graph rounded to nearest in its format (Gappa's
   own model of it, subnormals included), sin and cos within their error of
   exact values about which nothing else is assumed, the inputs in a box.
   The exact graph beside the rounded one has the same shape, operation for
   operation, so that Gappa's rules see each error as the rounding of one
   node plus the errors of its operands.

   The domain.  Both are homogeneous in the direction and the positions:
   scaling either by a power of two scales every value that depends on it
   by that power, exactly, as long as nothing overflows or underflows (the
   fast style's scale sigma, a power of two of the direction's, is then the
   same factor: the code computes the same bits for every power of two, so
   it is taken to be 1).  So the direction is taken with its largest
   component in [1, 2], on one of six faces (that component u, v or w, of
   either sign; the others in [-2, 2], a superset of the face; the three
   positive ones where the code is symmetric, symmetric_code), and each
   position in [-2, 2], where the scale of the outputs that depend on them,
   their largest coordinate, is taken in [1, 2): an error of b is then b
   over the ulp of 1, at most, in ulps of the scale.  The exact 3x3 block
   of every function is a rotation (verify proves it equal to Rodrigues'
   form), so its entries are stated in [-1, 1]: Gappa, which knows nothing
   of cos^2 + sin^2 = 1, could not find it; a Jacobian's derivatives in
   the point are R's entries, in P1 those of I - R, in [-1, 2]
   (exact_range).  A derivative in the direction is a length over a
   length, homogeneous of degree -1 in the direction: its goal is its
   error times |<u,v,w>|, in ulps of the positions' scale, as bound.c
   takes it.

   Double-word code (the accurate style in double and long double) has no
   model in Gappa: an inexact helper's result is a variable, stated within
   the helper's own error of the exact operation on its operands
   (gappa-dd.h), with a hint that takes that error apart (dd_hints).

   Hints.  A quotient's error is written relative to its divisor,
   a/b - A/B = (a - A)/b - (A/B)(b - B)/b, which Gappa does not find by
   itself; every direction component is split in pieces. */
#include "gappa.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "bound.h"
#include "deg-bound.h"
#include "fast-trig.h"
#include "fma.h"
#include "gappa-dd.h"
#include "tree.h"
#include "util.h"

/* The graph a script prints: the tree, and where the code is double-word,
   its model (gappa-dd.h) */
typedef struct {
	const tree_t *t;
	const gappa_dd_t *dd;
	const unsigned char *read_rounded;  /* node i's rounding is read in the
					       script: the output, or a plain
					       operation's operand */
	const char *fused;                  /* a product fused into the sums that
					       read it (fma.h), unrounded */
} graph_t;

static int is_dd(const graph_t *g, int i)
{
	return g->dd->on && g->dd->dd[i];
}

void gappa_opts_default(gappa_opts_t *o)
{
	bound_opts_t b;
	bound_opts_default(&b);
	o->unit_tolerance = b.unit_tolerance;
	o->libm_ulps[PREC_FLOAT] = 1;
	o->libm_ulps[PREC_DOUBLE] = 1;
	o->libm_ulps[PREC_LONG_DOUBLE] = 2;
	memcpy(o->hypot_ulps, b.hypot_ulps, sizeof o->hypot_ulps);
	o->split = 8;
	o->derivative_types = 0;
}

static const char *format_of(const prec_t *p)
{
	return p->bits == 24 ? "ieee_32" : p->bits == 53 ? "ieee_64" : p->bits == 64 ? "x86_80" : NULL;
}

/* How far the code's value of the angle's function n can be from the exact
   one, as bound.c takes it: libm's sin and cos (and the fast style's in
   double, fast-trig.c's helper's, libm's beyond 2^19: the larger error,
   absolute, as here for libm's too), or the helpers of degrees
   (deg-bound.h): sinvers_deg's in plain arithmetic (the double-word one
   has no script), sind's and cosd's double-word ones rounded once where
   the type has them (half an ulp of a value at most 1, and theirs); in
   the fast style in double, fast-trig.c's helpers of degrees. */
static double trig_error(const fn_ctx_t *c, const gappa_opts_t *o, const node_t *n)
{
	const prec_t *eval = prec_eval(c->prec, c->style);
	const double ulps = o->libm_ulps[eval - precs], libm = ulps * ldexp(1.0, -eval->bits);
	deg_bound_t deg;
	const char *why;
	if ((strcmp(n->text, "sin") == 0 || strcmp(n->text, "cos") == 0) && c->style == STYLE_FAST
	    && eval == &precs[PREC_DOUBLE])
		return fmax(libm, ldexp(fast_trig_bound(c->fma), -53));
	if (strcmp(n->text, "sin") == 0 || strcmp(n->text, "cos") == 0)
		return libm;
	if ((strcmp(n->text, "sind") == 0 || strcmp(n->text, "cosd") == 0) && c->style == STYLE_FAST
	    && eval == &precs[PREC_DOUBLE])
		return ldexp(fast_trig_deg_bound(c->fma), -53);    /* its helper's, absolute */
	/* no script has sinvers_deg in double-word (gappa_faces) */
	if (!deg_bound_printed(eval->bits, ulps, 0, eval->double_word, &deg, &why))
		fatal("internal: %s", why);    /* gappa_faces' setup took them */
	if (c->style == STYLE_FAST && eval == &precs[PREC_DOUBLE])    /* fast-trig.c's helper, as bound.c */
		deg_bound_fast_sinvers(ldexp(fast_trig_half_deg_bound(c->fma), -53), &deg);
	if (tree_is_degree_pair(n->text))
		return n->text[0] == 's' ? deg.s : deg.v;
	/* sind, cosd: the double-word one rounded, or libm's of an argument off by sc */
	return nextafter((eval->double_word ? ldexp(1.0, -eval->bits - 1) : libm) + deg.sc, INFINITY);
}

/* The nodes the outputs depend on, but through a scale: what a scale is
   computed from (fmax, fabs) is not used, the scale taken as 1 */
static unsigned char *used_nodes(const fn_ctx_t *c)
{
	const tree_t *t = &c->t;
	unsigned char *used = xcalloc((size_t)t->count, 1);
	for (int e = 0; e < c->nout; e++)
		used[c->root[e]] = 1;
	for (int i = t->count - 1; i >= 0; i--) {
		const node_t *n = &t->n[i];
		int ops[3] = {n->a, n->b, n->c};
		if (!used[i] || n->op == N_SCALE)
			continue;
		for (int k = 0; k < 3; k++)
			if (ops[k] >= 0)
				used[ops[k]] = 1;
	}
	return used;
}

/* The direction's nodes in u, v, w order, the parameters or the two
   points' differences, that the outputs use (-1 for one they do not:
   T_xz's w, seen only by a scale): how many. */
static int direction_params(const fn_ctx_t *c, int node[3])
{
	int n = 0;
	static const char *const names[3] = {"u", "v", "w"};
	unsigned char *used = used_nodes(c);
	for (int k = 0; k < 3; k++) {
		node[k] = -1;
		for (int i = 0; i < c->t.count; i++)
			if (((c->t.n[i].op == N_PARAM && strcmp(c->t.n[i].text, names[k]) == 0)
			     || tree_direction_difference(&c->t, i) == k)
			    && used[i])
				node[k] = i;
		n += node[k] >= 0;
	}
	free(used);
	return n;
}

static const char *exact_range(const fn_ctx_t *c, int e);

/* Is the code symmetric under (u, v, w, sin) -> -(u, v, w, sin), every
   node's value then its own or its negative?  Rounding to nearest is odd,
   so each computed output is then the same bits or their negative, as its
   exact value is, and its error the same or its negative: the negative
   faces need no script, as long as what a script states of an odd value
   is symmetric too.  The values sin and its exact value take, the box of
   the other components, each helper's error (gappa-dd.h) and the goal
   are; an exact range is, but for an entry of I - R, [-1, 2], which is
   even.  (An output is odd where it is a derivative in the direction or
   in theta of an even one.) */
static int symmetric_code(const fn_ctx_t *c)
{
	const tree_t *t = &c->t;
	int ok = 1;
	unsigned char *odd = xcalloc((size_t)t->count, 1);
	for (int i = 0; i < t->count && ok; i++) {
		const node_t *n = &t->n[i];
		int a = n->a >= 0 ? odd[n->a] : 0, b = n->b >= 0 ? odd[n->b] : 0;
		switch (n->op) {
		case N_PARAM:
			odd[i] = param_by_name(n->text)->role == ROLE_DIRECTION;
			break;
		case N_CONST: case N_SCALE:
			break;
		case N_ADD: case N_SUB:
			if (tree_direction_difference(t, i) >= 0) {
				odd[i] = 1;    /* the direction: P2 - P1 -> -(P2 - P1) */
				break;
			}
			ok = a == b;
			odd[i] = (unsigned char)a;
			break;
		case N_MUL: case N_DIV:
			odd[i] = (unsigned char)(a ^ b);
			break;
		case N_NEG:
			odd[i] = (unsigned char)a;
			break;
		case N_CALL:
			odd[i] = n->text[0] == 's' && n->text[1] == 'i';    /* sin; sqrt and cos even */
			ok = tree_is_trig(n) || strcmp(n->text, "fabs") == 0 || !a;
			break;
		case N_CALL2:
			/* hypot even; fmax of even values (a scale's) even */
			ok = strcmp(n->text, "hypot") == 0 || (!a && !b);
			break;
		default:
			ok = 0;
		}
	}
	for (int e = 0; e < c->nout && ok; e++)
		ok = !odd[c->root[e]] || !exact_range(c, e) || fn_output_role(c, e) != ROLE_LINE_POINT;
	free(odd);
	return ok;
}

/* The faces (gappa_faces), the double-word model aside */
static int script_faces(const fn_ctx_t *c, const gappa_opts_t *o, const char **why)
{
	int dir[3], ndir;
	unsigned char *used;
	bound_opts_t b;
	bound_opts_default(&b);
	if (!fn_bound_supported(c, &b, why))
		return 0;
	if (fn_is_derivative(c->fn) && o->derivative_types && !(o->derivative_types >> c->prec & 1)) {
		*why = "a derivative in a type --derivative-types leaves out";
		return 0;
	}
	if (!format_of(prec_eval(c->prec, c->style)) || !format_of(&precs[c->prec])) {
		*why = "a type Gappa has no format for";
		return 0;
	}
	used = used_nodes(c);
	for (int i = 0; i < c->t.count; i++) {
		const node_t *n = &c->t.n[i];
		if (!used[i])
			continue;
		if ((n->op == N_CALL && !tree_is_trig(n) && strcmp(n->text, "sqrt"))
		    || (n->op == N_CALL2 && strcmp(n->text, "hypot"))) {
			free(used);
			*why = "a call Gappa does not model";
			return 0;
		}
		/* a constant is the script's exactly: the code's must be too */
		if (n->op == N_CONST && mpz_sgn(mpq_numref(n->q))) {
			mpz_srcptr num = mpq_numref(n->q);
			if ((int)(mpz_sizeinbase(num, 2) - mpz_scan1(num, 0)) > prec_eval(c->prec, c->style)->bits) {
				free(used);
				*why = "a constant its type does not hold";
				return 0;
			}
		}
	}
	free(used);
	ndir = direction_params(c, dir);
	if (ndir == 1 || (ndir == 2 && c->fn->form == FORM_UNIT)) {
		*why = "a direction of one component, or a unit one of two";
		return 0;
	}
	return !ndir || c->fn->form == FORM_UNIT ? 1 : symmetric_code(c) ? ndir : 2 * ndir;
}

/* The face's component (0, 1, 2: the k-th that the outputs use) and sign. */
static int face_axis(const fn_ctx_t *c, int face, int *negative)
{
	int symmetric = symmetric_code(c), dir[3], k = symmetric ? face : face / 2;
	*negative = !symmetric && face % 2;
	direction_params(c, dir);
	for (int axis = 0; axis < 3; axis++)
		if (dir[axis] >= 0 && k-- == 0)
			return axis;
	return 0;    /* no face: a unit direction, or none */
}

const char *gappa_face_name(const fn_ctx_t *c, int face)
{
	static const char *const names[2][6] = {{"u+", "u-", "v+", "v-", "w+", "w-"}, {"u", "v", "w"}};
	int dir[3], negative, axis;
	if (!direction_params(c, dir) || c->fn->form == FORM_UNIT)
		return "";
	axis = face_axis(c, face, &negative);
	return symmetric_code(c) ? names[1][axis] : names[0][2 * axis + negative];
}

/* An exact dyadic constant in Gappa's notation: 3b-2. */
static void print_const(FILE *out, const mpq_t q)
{
	mpz_srcptr den = mpq_denref(q);
	long e = (long)mpz_sizeinbase(den, 2) - 1;
	int paren = mpz_sgn(mpq_numref(q)) < 0;
	gmp_fprintf(out, "%s%Zd", paren ? "(" : "", mpq_numref(q));
	if (e)
		fprintf(out, "b-%ld", e);
	if (paren)
		fputc(')', out);
}

/* A double in Gappa's binary notation, exactly: m b e. */
static void print_double(FILE *out, double x)
{
	int e;
	double m = ldexp(frexp(x, &e), 53);
	e -= 53;
	while (m != 0 && fmod(m, 2) == 0)
		m /= 2, e++;
	fprintf(out, "%.0fb%d", m, e);
}

/* libm's hypot (the other two-argument call, fmax, is a scale's: no
   script reads it) */
static int is_hypot(const node_t *n)
{
	return n->op == N_CALL2 && strcmp(n->text, "hypot") == 0;
}

/* Is node i's value in the code its exact value: no rounding in it? */
static int rounding_free(const graph_t *g, int i)
{
	const tree_t *t = g->t;
	const node_t *n = &t->n[i];
	if (is_dd(g, i) && tree_direction_difference(t, i) >= 0)
		return 1;    /* P2 - P1 as a two-sum, exact */
	switch (n->op) {
	case N_PARAM: case N_CONST: case N_SCALE:
		return 1;
	case N_NEG:
		return rounding_free(g, n->a);
	case N_MUL:
		return (tree_is_power_of_two(&t->n[n->a]) || tree_is_power_of_two(&t->n[n->b])) && rounding_free(g, n->a)
		       && rounding_free(g, n->b);
	case N_DIV:
		return tree_is_power_of_two(&t->n[n->b]) && rounding_free(g, n->a) && rounding_free(g, n->b);
	default:
		return 0;
	}
}

/* Node i's name in the rounded graph (r), the exact one (x), or, q, as an
   operand of a double-word helper: a double-word's value before its
   rounding (d), where an output or a plain operation reads it rounded. */
static void ref(FILE *out, const graph_t *g, int i, char side)
{
	const tree_t *t = g->t;
	const node_t *n = &t->n[i];
	if (side == 'q')
		side = is_dd(g, i) && g->dd->rounded[i] ? 'd' : 'r';
	if (n->op == N_PARAM)
		fprintf(out, "p_%s", n->text);
	else if (n->op == N_CONST)
		print_const(out, n->q);
	else if (n->op == N_SCALE)
		fputs("1", out);
	else
		fprintf(out, "%c%d", rounding_free(g, i) ? 'r' : side, i);
}

/* Does node i round (in the code's type)?  A double-word: where it is
   rounded to the type (gappa-dd.h). */
static int rounds(const graph_t *g, int i)
{
	const tree_t *t = g->t;
	const node_t *n = &t->n[i];
	if (is_dd(g, i))
		return g->dd->rounded[i];
	switch (n->op) {
	case N_ADD: case N_SUB: case N_CALL:
		return !tree_is_trig(n);
	case N_MUL:
		return !(tree_is_power_of_two(&t->n[n->a]) || tree_is_power_of_two(&t->n[n->b]) || g->fused[i]);
	case N_DIV:
		return !tree_is_power_of_two(&t->n[n->b]);
	default:
		return 0;
	}
}

/* Node i's operation on its operands of the graph side */
static void print_operation(FILE *out, const graph_t *g, int i, char side)
{
	const node_t *n = &g->t->n[i];
	const char *op = n->op == N_ADD ? " + " : n->op == N_SUB ? " - " : n->op == N_MUL ? " * " : " / ";
	if (n->op == N_NEG) {
		fputc('-', out);
		ref(out, g, n->a, side);
	} else if (n->op == N_CALL) {
		fputs("sqrt(", out);
		ref(out, g, n->a, side);
		fputc(')', out);
	} else if (is_hypot(n)) {
		fputs("sqrt(", out);
		ref(out, g, n->a, side), fputs(" * ", out), ref(out, g, n->a, side);
		fputs(" + ", out);
		ref(out, g, n->b, side), fputs(" * ", out), ref(out, g, n->b, side);
		fputc(')', out);
	} else {
		ref(out, g, n->a, side);
		fputs(op, out);
		ref(out, g, n->b, side);
	}
}

/* A double-word node's value: d where it is then rounded (r = rnd(d)),
   else r */
static char dd_side(const graph_t *g, int i)
{
	return g->dd->rounded[i] ? 'd' : 'r';
}

/* A double-word helper's result: exact (a negation, a scaling), its
   operation on its operands; else a variable, which the hypotheses hold
   within the helper's own error of that operation (dd_hypotheses); then,
   where it is rounded and round says so, its rounding. */
static void define_dd(FILE *out, const graph_t *g, int i, int round)
{
	if (!(g->dd->own[i] > 0)) {
		fprintf(out, "%c%d = ", dd_side(g, i), i);
		print_operation(out, g, i, 'q');
		fputs(";\n", out);
	}
	if (round && g->dd->rounded[i] && g->read_rounded[i])
		fprintf(out, "r%d = rnd(d%d);\n", i, i);
}

/* Node i's definition in the rounded graph (r), the exact one (x), or, y,
   the rounded graph's operands with node i's own operation exact, or, z,
   the exact one's where x is the exact rotation's instead (a unit form's
   Kt and St), or, d, a double-word's value before its rounding. */
static void define(FILE *out, const graph_t *g, int i, char side)
{
	int round = side == 'r' && rounds(g, i);
	char operands = side == 'y' ? 'r' : side == 'z' ? 'x' : side;
	if (side == 'x' && rounding_free(g, i))
		return;    /* the same as the code's */
	if ((side == 'r' || side == 'd') && is_dd(g, i) && !rounding_free(g, i)) {
		define_dd(out, g, i, side == 'r');
		return;
	}
	if (side == 'r' && is_hypot(&g->t->n[i])) {
		/* libm's hypot: r, a variable within its error of y, the exact
		   hypot of the code's operands (the hypotheses) */
		side = 'y';
		operands = 'r';
	}
	fprintf(out, "%c%d = %s", side, i, round ? "rnd(" : "");
	print_operation(out, g, i, operands);
	fputs(round ? ");\n" : ";\n", out);
}

/* Is it the paper style's unit form: the article's formula, which takes
   the direction as unit, with no correction for |<u,v,w>| != 1?  Its
   script's exact graph is the code's own (the formula's exact value at the
   direction as given), as its bound's is (bound.c, unit_setup); its 3x3
   block is not a rotation where |<u,v,w>| is not 1. */
static int formula_unit(const fn_ctx_t *c)
{
	return c->fn->form == FORM_UNIT && c->style == STYLE_PAPER;
}

/* The exact output's range the script states, as bound.c takes it for
   its last rounding: an entry of a rotation's 3x3 block, or a Jacobian's
   derivative in x, y or z (an entry of R) or in P1 (of I - R: 1 - R_ii
   in [0, 2], -R_ij in [-1, 1]); NULL where none is (a derivative in
   theta, the paper style's unit formula, which is not a rotation where
   |<u,v,w>| != 1). */
static const char *exact_range(const fn_ctx_t *c, int e)
{
	int role = fn_output_role(c, e);
	if (role == ROLE_POINT)
		return "[-1, 1]   # an entry of the rotation R";
	if (role == ROLE_LINE_POINT)
		return "[-1, 2]   # an entry of I - R";
	if (c->cols && !c->fn->derivative && e / c->cols < 3 && e % c->cols < 3 && !formula_unit(c))
		return "[-1, 1]   # an entry of a rotation";
	return NULL;
}

/* Is output e a Jacobian's derivative in the direction?  Its metric is
   ulps of the positions' scale over |<u,v,w>| (bound.c, jacobian_setup):
   its goal is its error times that length. */
static int direction_output(const fn_ctx_t *c, int e)
{
	return fn_output_role(c, e) == ROLE_DIRECTION;
}

/* The direction's exact squared length, u * u + v * v + w * w */
static void print_length2(FILE *out, const graph_t *g, const int dir[3])
{
	for (int k = 0, first = 1; k < 3; k++) {
		if (dir[k] < 0)
			continue;
		fputs(first ? "" : " + ", out);
		first = 0;
		ref(out, g, dir[k], 'x');
		fputs(" * ", out);
		ref(out, g, dir[k], 'x');
	}
}

/* Is output e's last rounding left out of its script's goal, as bound.c
   counts it apart (bound_last_rounding): where it depends on the
   positions, the cast to the output type or the root's own rounding. */
static int depends_on_positions(const tree_t *t, int i)
{
	const node_t *n = &t->n[i];
	const param_t *p;
	if (n->op == N_PARAM)
		return (p = param_by_name(n->text)) && p->role != ROLE_DIRECTION && p->role != ROLE_ANGLE;
	if (tree_direction_difference(t, i) >= 0)
		return 0;    /* P2 - P1: the direction, as bound.c takes it */
	return (n->a >= 0 && depends_on_positions(t, n->a)) || (n->b >= 0 && depends_on_positions(t, n->b))
	       || (n->c >= 0 && depends_on_positions(t, n->c));
}

static int last_rounding_apart(const fn_ctx_t *c, const graph_t *g, int e, int cast)
{
	return depends_on_positions(&c->t, c->root[e]) && (cast || rounds(g, c->root[e]));
}

static int defined(const node_t *n)
{
	return n->op != N_PARAM && n->op != N_CONST && n->op != N_SCALE && !tree_is_trig(n);
}

static void print_hint(FILE *out, const graph_t *g, int i)
{
	const node_t *n = &g->t->n[i];
	const char r = is_dd(g, i) ? 'q' : 'r';    /* the code's operands */
	fputc('(', out), ref(out, g, n->a, r), fputs(") / ", out), ref(out, g, n->b, r), fputs(" - (", out);
	ref(out, g, n->a, 'x'), fputs(") / ", out), ref(out, g, n->b, 'x'), fputs("\n  -> ((", out);
	ref(out, g, n->a, r), fputs(") - (", out), ref(out, g, n->a, 'x'), fputs(")) / ", out);
	ref(out, g, n->b, r), fputs(" - ((", out), ref(out, g, n->a, 'x'), fputs(") / ", out);
	ref(out, g, n->b, 'x'), fputs(") * ((", out), ref(out, g, n->b, r), fputs(" - ", out);
	ref(out, g, n->b, 'x'), fputs(") / ", out), ref(out, g, n->b, r), fputs(")\n  { ", out);
	ref(out, g, n->b, r), fputs(" <> 0, ", out), ref(out, g, n->b, 'x'), fputs(" <> 0 };\n", out);
}

/* ---- the unit forms

   A unit form's code takes its direction d to be of length 1 and corrects
   for L = |d|^2 near 1 (build.c, direction_accurate): Kt = K P(e) and
   St = S Q(e), e = L - 1, polynomials where the general forms have K/L
   and S/sqrt(L).  Its script's exact graph is the rotation about d/|d|
   itself, as the bound's is (bound.c, unit_setup): Kt's exact value is
   K/(1 + e) and St's S r, with e (the code's Lm1 without its roundings)
   in [-delta, delta] and r a variable of which r^2 (1 + e) = 1 is all
   that is stated.  The code's exact Kt and St (z) differ from these by
   what the polynomials leave out, which two hints write as polynomials
   in e whose low terms cancel exactly, for Gappa to bound in intervals:
     K P - K/(1 + e) = K (P (1 + e) - 1) / (1 + e),
     S Q - S r = S (Q^2 (1 + e) - 1 + (1 - r^2 (1 + e))) / ((Q + r) (1 + e)).
   Gappa checks that each hint is an identity (gappa-run.sh fails a
   script where it says one is not).  The direction's box is the cube
   [-(1 + delta/2), 1 + delta/2]^3 about the shell, split in pieces:
   Gappa drops a piece where e cannot be in [-delta, delta].  Each
   component is cut in half as many pieces as a face's other components,
   as wide as theirs (in 4: the bound 8% looser than in 8, five times
   faster).  Where the code is symmetric in the direction
   (symmetric_code), u is taken in [0, 1 + delta/2] only, in half as many
   pieces: -d is then every other direction, and gives the same bits or
   their negative. */
#define UNIT_DEGREE 32

typedef struct {
	int lm1, kt, st, k, s;          /* the nodes of e, Kt, St, K and S */
	mpq_t p[UNIT_DEGREE];           /* Kt = K p(e) */
	mpq_t q[UNIT_DEGREE];           /* St = S q(e) */
} unit_t;

static int node_named(const tree_t *t, const char *name)
{
	for (int i = 0; i < t->count; i++)
		if (t->n[i].name && strcmp(t->n[i].name, name) == 0)
			return i;
	return -1;
}

/* r = a b: 0 if it is past the degree */
static int series_mul(mpq_t *r, mpq_t *const a, mpq_t *const b)
{
	mpq_t m;
	int ok = 1;
	mpq_init(m);
	for (int j = 0; j < UNIT_DEGREE; j++)
		mpq_set_ui(r[j], 0, 1);
	for (int i = 0; i < UNIT_DEGREE; i++)
		for (int j = 0; j < UNIT_DEGREE; j++) {
			if (!mpq_sgn(a[i]) || !mpq_sgn(b[j]))
				continue;
			if (i + j >= UNIT_DEGREE) {
				ok = 0;
				continue;
			}
			mpq_mul(m, a[i], b[j]);
			mpq_add(r[i + j], r[i + j], m);
		}
	mpq_clear(m);
	return ok;
}

/* Node's exact value as a polynomial in node e, node leaf taken as 1,
   into c; 0 if it is not one (of degree below UNIT_DEGREE). */
static int poly_in(const tree_t *t, int node, int leaf, int e, mpq_t *c)
{
	const node_t *n = &t->n[node];
	mpq_t a[UNIT_DEGREE], b[UNIT_DEGREE];
	int ok;
	for (int j = 0; j < UNIT_DEGREE; j++)
		mpq_set_ui(c[j], 0, 1);
	if (node == leaf || node == e) {
		mpq_set_ui(c[node == e], 1, 1);
		return 1;
	}
	if (n->op == N_CONST) {
		mpq_set(c[0], n->q);
		return 1;
	}
	if (n->op != N_ADD && n->op != N_SUB && n->op != N_MUL && n->op != N_NEG)
		return 0;
	for (int j = 0; j < UNIT_DEGREE; j++)
		mpq_init(a[j]), mpq_init(b[j]);
	ok = poly_in(t, n->a, leaf, e, a) && (n->op == N_NEG || poly_in(t, n->b, leaf, e, b));
	if (ok && n->op == N_MUL)
		ok = series_mul(c, a, b);
	for (int j = 0; ok && n->op != N_MUL && j < UNIT_DEGREE; j++)
		if (n->op == N_ADD)
			mpq_add(c[j], a[j], b[j]);
		else if (n->op == N_SUB)
			mpq_sub(c[j], a[j], b[j]);
		else
			mpq_neg(c[j], a[j]);
	for (int j = 0; j < UNIT_DEGREE; j++)
		mpq_clear(a[j]), mpq_clear(b[j]);
	return ok;
}

static int unit_init(const fn_ctx_t *c, unit_t *u)
{
	const tree_t *t = &c->t;
	u->lm1 = node_named(t, "Lm1");
	u->kt = node_named(t, "Kt");
	u->st = node_named(t, "St");
	u->k = c->raw_K;
	u->s = c->raw_S;
	for (int j = 0; j < UNIT_DEGREE; j++)
		mpq_init(u->p[j]), mpq_init(u->q[j]);
	return u->lm1 >= 0 && u->kt >= 0 && u->st >= 0 && u->k >= 0 && u->s >= 0
	       && poly_in(t, u->kt, u->k, u->lm1, u->p) && poly_in(t, u->st, u->s, u->lm1, u->q);
}

static void unit_clear(unit_t *u)
{
	for (int j = 0; j < UNIT_DEGREE; j++)
		mpq_clear(u->p[j]), mpq_clear(u->q[j]);
}

/* A rational constant: dyadic in Gappa's notation, else a quotient. */
static void print_rational(FILE *out, const mpq_t q)
{
	mpz_srcptr den = mpq_denref(q);
	if (mpz_popcount(den) == 1)
		print_const(out, q);
	else
		gmp_fprintf(out, "(%Zd/%Zd)", mpq_numref(q), den);
}

/* c(e) in Horner's form, e the exact graph's node */
static void print_poly(FILE *out, const graph_t *g, int e, mpq_t *const c)
{
	int deg = 0, open = 0;
	for (int j = 0; j < UNIT_DEGREE; j++)
		if (mpq_sgn(c[j]))
			deg = j;
	for (int j = 0; j < deg; j++) {
		if (mpq_sgn(c[j])) {
			print_rational(out, c[j]);
			fputs(" + ", out);
		}
		ref(out, g, e, 'x');
		fputs(" * (", out);
		open++;
	}
	print_rational(out, c[deg]);
	while (open--)
		fputc(')', out);
}

/* p (1 + e) - 1, or, square, p^2 (1 + e) - 1 */
static int unit_residue(mpq_t *r, mpq_t *const p, int square)
{
	mpq_t a[UNIT_DEGREE], l[UNIT_DEGREE];
	int ok;
	for (int j = 0; j < UNIT_DEGREE; j++)
		mpq_init(a[j]), mpq_init(l[j]);
	mpq_set_ui(l[0], 1, 1);
	mpq_set_ui(l[1], 1, 1);
	ok = 1;
	if (square)
		ok = series_mul(a, p, p);
	else
		for (int j = 0; j < UNIT_DEGREE; j++)
			mpq_set(a[j], p[j]);
	ok = ok && series_mul(r, a, l);
	mpq_sub(r[0], r[0], l[0]);
	for (int j = 0; j < UNIT_DEGREE; j++)
		mpq_clear(a[j]), mpq_clear(l[j]);
	return ok;
}

/* The exact rotation's Kt and St, the code's beside them (z) */
static void unit_define(FILE *out, const graph_t *g, const unit_t *u, int i)
{
	define(out, g, i, 'z');
	fprintf(out, "x%d = ", i);
	ref(out, g, i == u->kt ? u->k : u->s, 'x');
	if (i == u->kt) {
		fputs(" / (1 + ", out);
		ref(out, g, u->lm1, 'x');
		fputs(");\n", out);
	} else {
		fputs(" * inv_len;\n", out);
	}
}

static void unit_hypotheses(FILE *out, const graph_t *g, const unit_t *u, double delta)
{
	fputs("  /\\ ", out);
	ref(out, g, u->lm1, 'x');
	fputs(" in [-", out);
	print_double(out, delta);
	fputs(", ", out);
	print_double(out, delta);
	fputs("]   # |u^2 + v^2 + w^2 - 1| at most that\n  /\\ inv_len in [", out);
	print_double(out, 1 - delta);
	fputs(", ", out);
	print_double(out, 1 + delta);
	fputs("] /\\ inv_len * inv_len * (1 + ", out);
	ref(out, g, u->lm1, 'x');
	fputs(") in [1, 1]   # 1/sqrt(u^2 + v^2 + w^2)\n", out);
}

static void unit_hints(FILE *out, const graph_t *g, unit_t *u, const unsigned char *in)
{
	mpq_t r[UNIT_DEGREE];
	for (int j = 0; j < UNIT_DEGREE; j++)
		mpq_init(r[j]);
	fputs("\n# the unit direction's correction: the code's exact value (z) and the rotation's (x)\n", out);
	for (int pass = 0; pass < 2; pass++) {
		int i = pass ? u->st : u->kt;
		if (!in[i])
			continue;
		if (!unit_residue(r, pass ? u->q : u->p, pass))
			fatal("internal: a unit form's correction of too high a degree");
		fprintf(out, "r%d - x%d -> (r%d - z%d) + (z%d - x%d);\n", i, i, i, i, i, i);
		fprintf(out, "z%d - x%d -> ", i, i);
		ref(out, g, pass ? u->s : u->k, 'x');
		fputs(" * (", out);
		print_poly(out, g, u->lm1, r);
		if (pass) {
			fputs(" + (1 - inv_len * inv_len * (1 + ", out);
			ref(out, g, u->lm1, 'x');
			fputs("))) / ((", out);
			print_poly(out, g, u->lm1, u->q);
			fputs(" + inv_len) * (1 + ", out);
		} else {
			fputs(") / ((1 + ", out);
		}
		ref(out, g, u->lm1, 'x');
		fputs("))\n  { 1 + ", out);
		ref(out, g, u->lm1, 'x');
		if (pass) {
			fputs(" <> 0, ", out);
			print_poly(out, g, u->lm1, u->q);
			fputs(" + inv_len", out);
		}
		fputs(" <> 0 };\n", out);
	}
	for (int j = 0; j < UNIT_DEGREE; j++)
		mpq_clear(r[j]);
}

int gappa_entry_exact(const fn_ctx_t *c, int e)
{
	node_op op = c->t.n[c->root[e]].op;
	return op == N_CONST || op == N_PARAM || op == N_SCALE;
}

void gappa_entry_name(const fn_ctx_t *c, int e, char *buf, size_t size)
{
	if (c->cols)
		snprintf(buf, size, "m%d%d", e / c->cols, e % c->cols);
	else
		snprintf(buf, size, "p%d", e);
}

/* The script's box: node i's interval, where it is an input (a parameter
   of the direction or the positions, or the direction P2 - P1); 0 if it is
   not one. */
static int input_interval(const fn_ctx_t *c, const gappa_opts_t *o, int face, int i, double *lo, double *hi)
{
	const tree_t *t = &c->t;
	const node_t *n = &t->n[i];
	const param_t *p = NULL;
	int k = tree_direction_difference(t, i), dir[3], negative, axis = face_axis(c, face, &negative);
	int direction, unit = c->fn->form == FORM_UNIT;
	double rim = 1 + o->unit_tolerance / 2;
	direction_params(c, dir);
	if (n->op != N_PARAM && k < 0)
		return 0;
	if (k < 0 && (!(p = param_by_name(n->text)) || p->role == ROLE_ANGLE || p->role == ROLE_SECOND_POINT))
		return 0;
	direction = k >= 0 || p->role == ROLE_DIRECTION;
	if (unit && direction) {
		/* symmetric code: u >= 0 is every direction, up to its sign */
		*lo = symmetric_code(c) && i == dir[0] ? 0 : -rim;
		*hi = rim;
	} else if (direction && i == dir[axis]) {
		*lo = negative ? -2 : 1;
		*hi = negative ? -1 : 2;
	} else {
		*lo = -2;
		*hi = 2;
	}
	return 1;
}

/* A bound of the box: an integer as one, else exactly in binary */
static void print_end(FILE *out, double x)
{
	if (x == floor(x) && fabs(x) < 0x1p53)
		fprintf(out, "%.0f", x);
	else
		print_double(out, x);
}

/* The double-word model of the code on the face's box (gappa-dd.h) */
static int dd_model(gappa_dd_t *m, const fn_ctx_t *c, const gappa_opts_t *o, int face, const char **why)
{
	const tree_t *t = &c->t;
	double *lo = xmalloc((size_t)t->count * sizeof *lo), *hi = xmalloc((size_t)t->count * sizeof *hi);
	int lm1 = c->fn->form == FORM_UNIT ? node_named(t, "Lm1") : -1, ok;
	for (int i = 0; i < t->count; i++)
		if (!input_interval(c, o, face, i, &lo[i], &hi[i]))
			lo[i] = hi[i] = NAN;
	ok = gappa_dd_init(m, c, lo, hi, lm1, o->unit_tolerance, why);
	free(lo);
	free(hi);
	return ok;
}

int gappa_faces(const fn_ctx_t *c, const gappa_opts_t *o, const char **why)
{
	int faces = script_faces(c, o, why);
	gappa_dd_t m;
	for (int f = 0; f < faces; f++) {
		int ok = dd_model(&m, c, o, f, why);
		gappa_dd_clear(&m);
		if (!ok)
			return 0;
	}
	return faces;
}

/* Each double-word helper's result within its own error of the exact
   operation on its operands (a hypothesis), and the hint that takes that
   error apart from the operands' */
static void dd_hypotheses(FILE *out, const graph_t *g, const unsigned char *in)
{
	for (int i = 0; i < g->t->count; i++)
		if (in[i] && is_dd(g, i) && defined(&g->t->n[i]) && g->dd->relative[i]) {
			/* within its error, relative, of the exact value */
			fprintf(out, "  /\\ %c%d -/ x%d in [-", dd_side(g, i), i, i);
			print_double(out, g->dd->own[i]);
			fputs(", ", out);
			print_double(out, g->dd->own[i]);
			fputs("]   # the square root of a sum of exact squares\n", out);
		} else if (in[i] && is_dd(g, i) && defined(&g->t->n[i]) && g->dd->own[i] > 0) {
			fprintf(out, "  /\\ %c%d - (", dd_side(g, i), i);
			print_operation(out, g, i, 'q');
			fputs(") in [-", out);
			print_double(out, g->dd->own[i]);
			fputs(", ", out);
			print_double(out, g->dd->own[i]);
			fputs("]\n", out);
		}
}

static void dd_hints(FILE *out, const graph_t *g, const unsigned char *in, const unit_t *u)
{
	const char *sep = "\n# each double-word helper: its own error, and the exact operation's on its operands\n";
	for (int i = 0; i < g->t->count; i++) {
		char exact = u && (i == u->kt || i == u->st) ? 'z' : 'x', side = dd_side(g, i);
		if (!in[i] || !is_dd(g, i) || !defined(&g->t->n[i]) || !(g->dd->own[i] > 0) || g->dd->relative[i])
			continue;
		fputs(sep, out);
		sep = "";
		fprintf(out, "%c%d - %c%d -> (%c%d - (", side, i, exact, i, side, i);
		print_operation(out, g, i, 'q');
		fputs(")) + ((", out);
		print_operation(out, g, i, 'q');
		fprintf(out, ") - %c%d);\n", exact, i);
	}
}

void gappa_script(FILE *out, const fn_ctx_t *c, const gappa_opts_t *o, int face, int e, double bound,
		  const char *banner)
{
	const tree_t *t = &c->t;
	const prec_t *eval = prec_eval(c->prec, c->style), *res = &precs[c->prec];
	int cast = eval != res, dir[3], ndir = direction_params(c, dir), negative, axis = face_axis(c, face, &negative);
	double eps = ldexp(1.0, 1 - res->bits), lo, hi;
	unsigned char *in = tree_cone(&c->t, c->root[e], 0);
	const char *sep = "", *why;
	char entry[16];
	gappa_dd_t dd;
	unsigned char *read_rounded = xcalloc((size_t)t->count, 1);
	char *fused = xcalloc((size_t)t->count, 1);
	graph_t graph = {t, &dd, read_rounded, fused}, *g = &graph;
	int apart, root = c->root[e], split, dd_root;
	int unit = c->fn->form == FORM_UNIT, corrected, half = unit && symmetric_code(c), model = unit && !formula_unit(c);
	unit_t u;
	if (!dd_model(&dd, c, o, face, &why))
		fatal("internal: %s: %s", c->name, why);    /* gappa_faces took it */
	fma_fused_output(c, e, fused);    /* as emit.c prints it */
	/* a double-word that a double-word helper reads and an output or a
	   plain operation reads rounded: its rounding only where the latter
	   is in the script */
	read_rounded[root] = 1;
	for (int i = 0; i < t->count; i++) {
		const node_t *n = &t->n[i];
		int ops[3] = {n->a, n->b, n->c};
		for (int k = 0; k < 3; k++)
			if (in[i] && !is_dd(g, i) && ops[k] >= 0)
				read_rounded[ops[k]] = 1;
	}
	apart = last_rounding_apart(c, g, e, cast);
	dd_root = is_dd(g, root);
	if (model && !unit_init(c, &u))
		fatal("internal: %s: a unit form whose correction is not K and S times polynomials in L - 1", c->name);
	corrected = model && (in[u.kt] || in[u.st]);
	gappa_entry_name(c, e, entry, sizeof entry);
	fprintf(out, "# Written by `%s`.\n", banner);
	fprintf(out, "# %s (%s, %s style), output %s%s%s: the error of its code%s.\n", c->name, res->type,
		style_name(c->style), entry, ndir && !unit ? ", direction face " : unit ? ", unit direction" : "",
		ndir && !unit ? gappa_face_name(c, face) : "", apart ? " before its last rounding" : "");
	fputs("# The domain, the model and the hints: docs/bounds.md, \"Gappa certificates\".\n", out);
	if (apart) {
		/* the marker build-aux/gappa-table.awk reads */
		fputs("# goal: before the last rounding, which docs/bounds.md adds apart.\n", out);
		bound = bound_before_last(bound, res->bits);
	}
	if (eval->bits > 53 || res->bits > 53)
		/* else its intervals, at 60 bits, bound the rounding of a value
		   within [-1, 1] by half an ulp of [1, 2), not of [1/2, 1) */
		fputs("\n# Gappa's own precision, 60 bits unless told, above the format's 64\n#@-Eprecision=100\n", out);
	fprintf(out, "\n@rnd = float<%s, ne>;\n", format_of(eval));
	if (cast && !apart)
		fprintf(out, "@out = float<%s, ne>;\n", format_of(res));
	fputs(dd.on ? "\n# the code, each operation rounded; each inexact double-word helper's result a variable\n"
		    : "\n# the code, each operation rounded\n", out);
	for (int i = 0; i < t->count; i++)
		if (in[i] && defined(&t->n[i]) && !(apart && !cast && i == root))
			define(out, g, i, 'r');
		else if (in[i] && is_dd(g, i) && tree_is_trig(&t->n[i]) && rounds(g, i) && read_rounded[i])
			fprintf(out, "r%d = rnd(d%d);\n", i, i);
	if (apart && !cast)
		define(out, g, root, dd_root ? 'd' : 'y');
	if (cast && !apart) {
		fputs("o = out(", out);
		ref(out, g, c->root[e], 'r');
		fputs(");\n", out);
	}
	fputs("\n# the same in exact arithmetic\n", out);
	for (int i = 0; i < t->count; i++)
		if (in[i] && defined(&t->n[i]) && corrected && (i == u.kt || i == u.st))
			unit_define(out, g, &u, i);
		else if (in[i] && defined(&t->n[i]))
			define(out, g, i, 'x');
	if (direction_output(c, e)) {
		fputs("\n# the direction's length: a derivative in it in ulps of the positions' scale over it\nlength = sqrt(", out);
		print_length2(out, g, dir);
		fputs(");\n", out);
	}
	fputs("\n{\n", out);
	/* the inputs */
	for (int i = 0; i < t->count; i++) {
		if (!in[i] || !input_interval(c, o, face, i, &lo, &hi))
			continue;
		/* a difference P2 - P1, exact: the direction (the code rounds it
		   once); the second point is seen only in it */
		fprintf(out, "  %s", sep);
		ref(out, g, i, 'x');
		fputs(" in [", out);
		print_end(out, lo);
		fputs(", ", out);
		print_end(out, hi);
		fputs("]\n", out);
		sep = "/\\ ";
	}
	/* libm's sin and cos, the degrees' helpers: within their error of
	   exact values in [-1, 1] (1 - cos: in [0, 2]); the double-word ones
	   within theirs, hi + lo left to Gappa's reckoning */
	for (int i = 0; i < t->count; i++) {
		const char *range;
		double err;
		if (!in[i] || !tree_is_trig(&t->n[i]))
			continue;
		range = strcmp(t->n[i].text, "vers_deg") == 0 ? "[0, 2]" : "[-1, 1]";
		err = is_dd(g, i) ? dd.own[i] : trig_error(c, o, &t->n[i]);
		if (is_dd(g, i))
			fprintf(out, "  %sx%d in %s /\\ %c%d - x%d in [-", sep, i, range, dd_side(g, i), i, i);
		else
			fprintf(out, "  %sr%d in %s /\\ x%d in %s /\\ r%d - x%d in [-", sep, i, range, i, range, i, i);
		print_double(out, err);
		fputs(", ", out);
		print_double(out, err);
		fprintf(out, "]   # %s\n", t->n[i].text);
		sep = "/\\ ";
	}
	/* libm's hypot: within its error, relative, of the exact hypot of its
	   operands (y) */
	for (int i = 0; i < t->count; i++) {
		const double rel = o->hypot_ulps[eval - precs] * ldexp(1.0, 1 - eval->bits);
		if (!in[i] || !is_hypot(&t->n[i]))
			continue;
		fprintf(out, "  %sr%d -/ y%d in [-", sep, i, i);
		print_double(out, rel);
		fputs(", ", out);
		print_double(out, rel);
		fputs("]   # hypot\n", out);
		sep = "/\\ ";
	}
	if (dd.on)
		dd_hypotheses(out, g, in);
	if (corrected)
		unit_hypotheses(out, g, &u, o->unit_tolerance);
	if (formula_unit(c)) {
		/* the direction about the unit sphere's shell: the code does not
		   compute its length, so the script states it */
		fputs("  /\\ (", out);
		print_length2(out, g, dir);
		fputs(" - 1) in [-", out);
		print_double(out, o->unit_tolerance);
		fputs(", ", out);
		print_double(out, o->unit_tolerance);
		fputs("]   # |u^2 + v^2 + w^2 - 1| at most that\n", out);
	}
	if (exact_range(c, e)) {
		fprintf(out, "  %s", sep);
		ref(out, g, c->root[e], 'x');
		fprintf(out, " in %s\n", exact_range(c, e));
	}
	fputs("  ->\n  ", out);
	if (direction_output(c, e))
		fputc('(', out);
	if (cast && !apart)
		fputs("o", out);
	else if (apart && !cast)
		fprintf(out, "%c%d", dd_root ? 'd' : 'y', root);
	else
		ref(out, g, root, 'r');
	fputs(" - ", out);
	ref(out, g, c->root[e], 'x');
	if (direction_output(c, e))
		fputs(") * length", out);
	if (bound > 0) {
		fputs(" in [-", out);
		print_double(out, bound * eps);
		fputs(", ", out);
		print_double(out, bound * eps);
		fputs("]\n}\n", out);
	} else {
		fputs(" in ?\n}\n", out);
	}
	sep = "\n# a quotient's error, relative to its divisor\n";
	for (int i = 0; i < t->count; i++) {
		const node_t *n = &t->n[i];
		if (!in[i] || n->op != N_DIV || tree_is_power_of_two(&t->n[n->b]))
			continue;
		fputs(sep, out);
		sep = "";
		print_hint(out, g, i);
	}
	sep = "\n# a hypot's error: its own, and its operands'\n";
	for (int i = 0; i < t->count; i++) {
		const node_t *n = &t->n[i];
		if (!in[i] || !is_hypot(n) || (rounding_free(g, n->a) && rounding_free(g, n->b)))
			continue;
		fputs(sep, out);
		sep = "";
		fprintf(out, "r%d - x%d -> (r%d - y%d) + (y%d - x%d);\n", i, i, i, i, i, i);
	}
	if (dd.on)
		dd_hints(out, g, in, corrected ? &u : NULL);
	if (corrected)
		unit_hints(out, g, &u, in);
	/* the line through two points in half as many pieces: its scripts
	   are the heaviest (each component of the direction a rounded
	   difference), eight times faster so; double-word code in none: the
	   errors it propagates are of the order of u^2, which the pieces
	   shrink by no ulp that matters (line_matrix: 0.524 ulps in 4 and 2
	   pieces, 0.557 in one, twice as fast); a batch in half as many, its
	   points' errors bounded over the positions' whole box in every
	   piece (line_points, fast style, double: 538 ulps found in 15 s of
	   Gappa's time, 310 in 8 and 4 pieces in 75 s), and a double-word
	   one too, its points double-words (line_points, double: 0.547 ulps
	   in 8 and 4 pieces, 0.613 in one); the derivatives in half as
	   many, nine times faster (dM/dtheta, fast style, double: 240 ulps
	   found in 46 s, 127 in 8 pieces in 420 s) */
	split = fn_has_role(c->fn, ROLE_SECOND_POINT) || fn_is_derivative(c->fn)
		|| (c->fn->batch != BATCH_NONE && !unit) ? (o->split + 1) / 2 : o->split;
	if (dd.on)
		split = c->fn->batch == BATCH_NONE ? 1 : (o->split + 1) / 2;
	if (ndir && split > 1) {
		fputs("\n# the direction in pieces\n$ ", out);
		for (int k = 0, first = 1; k < 3; k++) {
			if (dir[k] < 0)
				continue;    /* a component the outputs do not use */
			fputs(first ? "" : ", ", out);
			first = 0;
			ref(out, g, dir[k], 'x');
			if (half && k == 0)
				fprintf(out, " in %d", split > 2 ? (split + 1) / 4 : 1);
			else
				fprintf(out, " in %d", k == axis || unit ? (split + 1) / 2 : split);
		}
		fputs(";\n", out);
	}
	if (model)
		unit_clear(&u);
	gappa_dd_clear(&dd);
	free(read_rounded);
	free(fused);
	free(in);
}
