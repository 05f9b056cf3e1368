/* SPDX-License-Identifier: MIT */
/* bound -- the rounding-error bound of a function's code (bound.h).

   Every node's computed value is X + E: X the exact value of the node's
   expression at the exact inputs, an affine form over the box, and E its
   error, written E = sum_k c_k e_k + R with one e_k in [-1, 1] per
   rounding (node k's, an output's last rounding, a libm call's error),
   c_k affine forms over the box (affine.h) and R >= 0 what is of second
   order.  The output's error is at most sum_k |c_k| + R.  The forms
   enclose every rounding of their own arithmetic (affine.c).

   The inputs are scaled first, which changes no rounding (barring
   underflow, which is assumed away): the direction so that its largest
   component is 1 exactly, every other one in [-1, 1] (the faces of a
   cube; the code's own scaling leaves it so), which holds every direction
   but for a factor rho in [1, 2) that setup() shows the bound does not
   depend on; the positions so that the largest of them is in [1, 2).
   The angles enter only through sin and cos of their exact multiples by
   a power of two, so the argument of the calls is taken anywhere in
   [-pi, pi].

   The positions (the point, the line's points) enter every output
   linearly, and are no variables of the boxes: each output's first-order
   error is sum_k |c_k|, each c_k affine in them (the rounding of a value
   that depends on them is taken as half an ulp of the binade of its
   largest magnitude over the positions' box, a constant, round_node), so
   its largest over the positions' box is at a vertex; every vertex is
   evaluated, what depends on no position once (evaluate's reuse).  The
   second-order part, and those magnitudes, come from one evaluation with
   the positions as variables of the affine forms.  The code's symmetries
   (symmetry_setup) spare the boxes their images.  A box is bounded by its
   worst vertex;
   the branch and bound splits the box with the largest bound, at the
   middle of its widest variable (relative to the domain), until that
   bound is within the tolerance of the largest first-order error found
   at a box's centre, or the budget of boxes is spent (thirty times where
   the outputs depend on no position, NO_POSITION_BUDGET_FACTOR).  In double-word
   (the accurate style in double and long double) the bound is half an ulp
   and a few hundredths: there the tolerance is a tenth of the option's,
   and the budget four times (DD_TOLERANCE_DIVISOR, DD_BUDGET_FACTOR).
   No function's boxes cost more than WORK_BUDGET in all: the Jacobians'
   budget is smaller.

   A Jacobian's columns are in the audit's units (jacobian_setup): a
   derivative in the direction is bounded in ulps of the positions'
   scale, then times the direction's length.

   An output that depends on the positions has its last rounding counted
   apart, in ulps of its own magnitude (last_rounding_apart); an entry of a
   rotation's 3x3 block, at most 1 in magnitude, rounds within half an ulp
   of [1/2, 1) unless it reaches 1 (block_rounding).  The accurate style in
   double and long double evaluates in double-word: see dd_evaluate.  The line
   through two points takes its direction P2 - P1, rounded once, as a
   direction variable (tree_direction_difference); a unit form takes its
   direction on a shell about the unit sphere (unit_setup). */
#include "bound.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include <gmp.h>
#include <mpfr.h>

#include "affine.h"
#include "dd.h"
#include "dd-bound.h"
#include "deg-bound.h"
#include "fast-trig.h"
#include "fma.h"
#include "tree.h"
#include "util.h"

/* the branch and bound in double-word: a tighter tolerance, a larger budget */
#define DD_TOLERANCE_DIVISOR 10
#define DD_BUDGET_FACTOR 4
/* Where the outputs depend on no position (a 3x3 block: axis_matrix, the
   compositions), a box costs one evaluation of the code, not one per
   vertex of the positions' box and one more (nine for a point function's
   three positions), and the bound converges only after tens of thousands
   of boxes (axis_matrix, paper style, double: 4.25, within the
   tolerance, after 10626, 84992 without the symmetries of
   symmetry_setup): there the budget is thirty times. */
#define NO_POSITION_BUDGET_FACTOR 30
/* A box costs its evaluations (one per vertex of the positions' box)
   times the nodes they evaluate times the noises (one a node): at most
   about 750000 for a point or a matrix (line_points: 2^6 x 107 x 110),
   ten times that for the Jacobian about a line (2^6 x 371 x 404 in
   double-word), which converges after 4062 boxes in 18 s (accurate
   style, double: 0.5124 ulps).  No function's boxes cost more
   than WORK_BUDGET in all (30000 boxes of 4e6), which only the
   Jacobians' reach. */
#define WORK_BUDGET 1.2e11

double bound_dd_tolerance(const bound_opts_t *o)
{
	return 1 + (o->tolerance - 1) / DD_TOLERANCE_DIVISOR;
}

long bound_dd_budget(const bound_opts_t *o)
{
	return DD_BUDGET_FACTOR * (long)o->max_boxes;
}

long bound_no_position_budget(const bound_opts_t *o)
{
	return NO_POSITION_BUDGET_FACTOR * (long)o->max_boxes;
}

double bound_work_budget(void)
{
	return WORK_BUDGET;
}

void bound_opts_default(bound_opts_t *o)
{
	/* glibc's sysdeps/x86_64/fpu/libm-test-ulps: sin and cos, 1 ulp in
	   float and double, 2 in long double (the "ldouble" lines) */
	o->libm_ulps[PREC_DOUBLE] = 1;
	o->libm_ulps[PREC_FLOAT] = 1;
	o->libm_ulps[PREC_LONG_DOUBLE] = 2;
	/* and hypot: 1 ulp in double and long double (the "ldouble" line);
	   float evaluates it in double */
	o->hypot_ulps[PREC_DOUBLE] = 1;
	o->hypot_ulps[PREC_FLOAT] = 1;
	o->hypot_ulps[PREC_LONG_DOUBLE] = 1;
	o->max_boxes = 3000;
	o->tolerance = 1.05;
	o->unit_tolerance = 0x1p-20;
}

/* Half an ulp of the binade of m, in a format of p bits: the largest error
   of rounding to nearest a value of magnitude at most m (no underflow). */
static double half_ulp(double m, int p)
{
	int e;
	if (m == 0)
		return 0;
	(void)frexp(m, &e);
	return ldexp(1.0, e - 1 - p);
}

/* ---- error forms */

typedef struct {
	af_t *c;       /* c[k] for k in [first, last) */
	int first, last;
	double R;
} err_t;

typedef enum { VAR_DIRECTION, VAR_ANGLE, VAR_LENGTH } var_kind_t;

#define MAX_POSITIONS 9

typedef struct {
	const fn_ctx_t *c;
	const bound_opts_t *o;
	int nnodes, nnoise;
	int p_eval, p_out;             /* significand bits */
	int cast_out;                  /* outputs rounded again to the output type */
	double libm;                   /* sin, cos: error in ulps of the eval type */
	double fast_trig;              /* 0, or the fast style's sine and cosine
					  helper's error (fast-trig.c), absolute */
	double fast_trig_deg;          /* the same of its helper of degrees */
	double hypot;                  /* hypot's */
	int nvars;                     /* the boxes' variables: direction, angles */
	var_kind_t kind[AF_MAX];
	double lo[AF_MAX], hi[AF_MAX]; /* the domain */
	int npos;                      /* positions: the vertices' coordinates */
	int *var_of;                   /* node -> box variable, or -1 */
	int *pos_of;                   /* node -> position, or -1 */
	char *posdep;                  /* node depends on a position */
	char *relative;                /* its roundings taken relative (see setup) */
	af_t *X;
	err_t *E;
	af_t *pool;                    /* the coefficients, nnoise per node */
	/* a unit form (see unit_setup): its direction on the sphere's shell */
	int unit;
	int length;                    /* the box variable L = u^2 + v^2 + w^2 */
	int lm1, kt, st, raw_k, raw_s; /* the nodes L - 1, Kt, St, K, S */
	int noise_k, noise_s;          /* the noises of Kt's and St's model error */
	double model_k, model_s;       /* |P(L - 1) - L^-1|, |Q(L - 1) - L^-1/2| */
	/* the accurate style in double-word (see dd_evaluate) */
	int dd;
	char *isdd;                    /* node is a double-word: the pass's */
	/* a fast derivative (fast_derived): two passes over the graph, the
	   plain outputs' in plain arithmetic, the others' in double-word with
	   plain sin and cos, as emit.c prints them; one pass elsewhere */
	int fast_derived;
	char *isdd_pass[2];
	char *out_pass;                /* the pass of each output */
	char *skip_pass[2], *skip;     /* what a pass does not evaluate (unused_by) */
	char *fused_pass[2], *fused;   /* a product fused into the sums that read it
					  (fma.h): the plain printing's, with fma */
	char *unused;                  /* node is only a scale's operand */
	double *dlo;                   /* a double-word's |lo| */
	double kernel_err, kernel_lo;  /* the sine and cosine helpers' */
	/* angles in degrees: the helpers' errors (deg-bound.h), as the code
	   evaluates them: sinvers_deg in double-word or plain, sind and cosd
	   the double-word ones where the type has them */
	deg_bound_t deg;
	int deg_sc_dd;
	double *second;                /* each output's second-order part (box_bound) */
	int reflections, mirror;       /* the code's symmetries: symmetry_setup */
	double *mag_pos;               /* a node that depends on the positions:
					  its largest magnitude over the box and
					  the positions' (box_bound), or -1 */
	/* a Jacobian: the role of each output's parameter (see jacobian_setup) */
	char *out_role;                /* -1 for the point itself */
} engine_t;

static double err_total(const err_t *e, int n)
{
	double s = e->R;
	for (int k = e->first; k < e->last; k++)
		s = up_add(s, af_mag(&e->c[k], n));
	return s;
}

/* The first-order part, tighter: each c_k is affine in the box's
   variables x, so sum_k |c_k(x)| is convex in x and largest at a vertex of
   the box; every vertex is tried (a Gray code: one variable flips from
   each to the next).  R is left out. */
static double err_first_order(const err_t *e, int n)
{
	int m = e->last - e->first;
	double best = 0, *v, rest = 0, size = 0;
	if (m == 0)
		return 0;
	v = xmalloc((size_t)m * sizeof *v);
	for (int k = 0; k < m; k++) {
		const af_t *c = &e->c[e->first + k];
		v[k] = c->c;
		size = up_add(size, fabs(c->c));
		for (int j = 0; j < n; j++) {
			v[k] -= c->l[j];    /* the vertex x = (-1, ..., -1) */
			size = up_add(size, 2 * fabs(c->l[j]));
		}
		rest = up_add(rest, c->r);
	}
	for (unsigned long g = 0;; g++) {
		double s = 0;
		int j;
		for (int k = 0; k < m; k++)
			s += fabs(v[k]);
		best = fmax(best, s);
		if (g + 1 == 1ul << n)
			break;
		/* the bit that flips from g's Gray code to g + 1's */
		j = __builtin_ctzl(g + 1);
		{
			int to_plus = !(((g + 1) ^ ((g + 1) >> 1)) >> j & 1) ? 0 : 1;
			for (int k = 0; k < m; k++) {
				double d = 2 * e->c[e->first + k].l[j];
				v[k] += to_plus ? d : -d;
			}
		}
	}
	free(v);
	/* what the sums above rounded: each vertex's terms reached through
	   at most n + 2^n additions of magnitude at most size (the sum of
	   every |c| and 2|l|), then m of them summed */
	best = up_mul(best, 1 + (double)(m + 2) * 0x1p-52);
	best = up_add(best, up_mul(size, (double)(n + (1L << n) + 2) * 0x1p-52));
	return up_add(best, rest);
}

static void err_zero(err_t *e)
{
	e->first = e->last = 0;
	e->R = 0;
}

/* r = x a + y b (b may be NULL) */
static void err_lin(err_t *r, const af_t *x, const err_t *a, const af_t *y, const err_t *b, int n)
{
	int first = a->first, last = a->last;
	if (b && b->last > b->first) {
		if (a->last == a->first) {
			first = b->first, last = b->last;
		} else {
			first = first < b->first ? first : b->first;
			last = last > b->last ? last : b->last;
		}
	}
	for (int k = first; k < last; k++) {
		int in_a = k >= a->first && k < a->last, in_b = b && k >= b->first && k < b->last;
		if (in_a && in_b)
			af_mul_add(&r->c[k], x, &a->c[k], y, &b->c[k], n);
		else if (in_a)
			af_mul_add(&r->c[k], x, &a->c[k], NULL, NULL, n);
		else if (in_b)
			af_mul_add(&r->c[k], y, &b->c[k], NULL, NULL, n);
		else {
			af_const(&r->c[k], 0, n);
		}
	}
	r->first = first;
	r->last = last;
	r->R = up_mul(af_mag(x, n), a->R);
	if (b)
		r->R = up_add(r->R, up_mul(af_mag(y, n), b->R));
}

/* Variable k (the last) as the error's newest, its coefficient 0 (set by
   the caller), those between 0 too */
static void err_open(err_t *r, int k, int n)
{
	if (r->last == r->first)
		r->first = k;
	for (int j = r->last; j <= k; j++)
		af_const(&r->c[j], 0, n);
	r->last = k + 1;
}

/* A new error, variable k (the last): at most ulps half-ulps of the
   value, which is X plus an error of at most e (so within X's range
   widened by e).  Within one binade that is a constant; across binades
   ulps u |x| (u = 2^-p), an affine form in the box's variables that
   follows x where the constant would take the top binade's everywhere;
   and always where x depends on the positions (relative: linear in them). */
static void err_round(err_t *r, int k, const af_t *X, double e, double ulps, int p, int relative, int n)
{
	double lo = fabs(X->lo) < fabs(X->hi) ? fabs(X->lo) : fabs(X->hi);
	double hi = af_mag(X, n), m = up_add(hi, e), h;
	int e_lo, e_hi;
	if (m == 0)
		return;
	err_open(r, k, n);
	lo = X->lo <= 0 && X->hi >= 0 ? 0 : nextafter(lo - e, 0);
	(void)frexp(m, &e_hi);
	(void)frexp(lo, &e_lo);
	h = up_mul(ulps, half_ulp(m, p));
	if (lo > 0 && e_lo == e_hi && !relative) {
		/* h e_k: the coefficient of e_k, signed (not a radius), so that
		   the same error reaching an output by two paths cancels as it does */
		af_const(&r->c[k], h, n);
	} else {
		/* ulps 2^-p (X + error): X's part affine, the error's in r */
		af_t t, s;
		af_const(&s, ulps * ldexp(1.0, -p), n);
		af_mul_add(&t, &s, X, NULL, NULL, n);
		t.r = up_add(t.r, up_mul(ulps * ldexp(1.0, -p), e));
		r->c[k] = t;
	}
}

/* An angle's function, the exact one, on the box: of its variable, the
   angle in radians (a multiple of the one in degrees, reduced exactly to
   [-pi, pi]) */
static void trig_value(af_t *X, const node_t *n, const af_t *angle, int nv)
{
	if (strcmp(n->text, "vers_deg") == 0) {
		af_t c, one;
		af_cos(&c, angle, nv);
		af_const(&one, 1, nv);
		af_sub(X, &one, &c, nv);
	} else if (n->text[0] == 's') {
		af_sin(X, angle, nv);
	} else {
		af_cos(X, angle, nv);
	}
}

/* A new error, variable k (the last): at most h, whatever the value */
static void err_fixed(err_t *r, int k, double h, int n)
{
	if (h == 0)
		return;
	err_open(r, k, n);
	af_const(&r->c[k], h, n);
}

/* A sine's or cosine's error, variable k: at most ulps half-ulps of its
   exact value, within e of X.  That value is at most 1 in magnitude, and
   is 1 only where the code's is exact (cos 0 = 1, sind 90 = 1: no
   floating-point argument has another), so that its ulp is at most
   [1/2, 1)'s: a constant where the value reaches 1/2, else as
   err_round. */
static void err_trig(err_t *r, int k, const af_t *X, double e, double ulps, int p, int n)
{
	if (up_add(af_mag(X, n), e) >= 0.5)
		err_fixed(r, k, up_mul(ulps, half_ulp(0.75, p)), n);
	else
		err_round(r, k, X, e, ulps, p, 0, n);
}

/* The fast style's sine or cosine, the helper's (fast-trig.c): within its
   bound of the exact value, absolutely, where it computes them, and libm's
   (err_trig's model) beyond 2^19, where the reduced angle can be any. */
static void err_fast_trig(err_t *r, int k, const af_t *X, double kernel, double ulps, int p, int n)
{
	double m = af_mag(X, n);
	double lib = m >= 0.5 ? up_mul(ulps, half_ulp(0.75, p)) : up_mul(up_mul(ulps, ldexp(1.0, -p)), m);
	err_fixed(r, k, fmax(kernel, lib), n);
}

static int is_pow2_const(const node_t *n)
{
	mpz_srcptr num = mpq_numref(n->q);
	return n->op == N_CONST && mpz_sgn(num) != 0 && mpz_scan1(num, 0) == mpz_sizeinbase(num, 2) - 1;
}

static int exact_factor(const node_t *n)
{
	return n->op == N_SCALE || is_pow2_const(n);
}

/* ---- the unit forms

   A unit form takes its direction to be of length 1, and corrects for
   L = u^2 + v^2 + w^2 near 1 (build.c, direction_accurate): Kt = K P(L-1)
   and St = S Q(L-1), polynomials where the general forms have K/L and
   S/sqrt(L).  The bound is against the rotation about the direction
   normalized exactly, for |L - 1| <= delta (the option unit_tolerance):
   the direction is the face's point p (one component +-1, as for the
   general forms) times sqrt(L/|p|^2), L a variable of every box (never
   split); Kt's and St's values are taken to be K/L and S/sqrt(L), and
   what the code's exact ones differ by, K (P - 1/L) and S (Q - L^-1/2),
   is an error of its own (one noise each, the index of a parameter's
   node, which rounds nothing), at most |K| model_k and |S| model_s,
   bounded from the polynomials' coefficients (unit_factor). */

static int add_var(engine_t *g, var_kind_t kind, double lo, double hi, const char **why);

/* A polynomial c[i][j] k^i e^j of a node's exact value in the leaves k
   (K or S) and e (L - 1), from its subtree; 0 if it is not one. */
#define KDEG 3
#define EDEG 10
typedef struct {
	mpq_t c[KDEG][EDEG];
} kpoly_t;

static void kpoly_init(kpoly_t *p)
{
	for (int i = 0; i < KDEG; i++)
		for (int j = 0; j < EDEG; j++)
			mpq_init(p->c[i][j]);
}

static void kpoly_clear(kpoly_t *p)
{
	for (int i = 0; i < KDEG; i++)
		for (int j = 0; j < EDEG; j++)
			mpq_clear(p->c[i][j]);
}

static int kpoly_of(const tree_t *t, int node, int k, int e, kpoly_t *r)
{
	const node_t *n = &t->n[node];
	kpoly_t a, b;
	int ok = 1;
	if (node == k || node == e) {
		mpq_set_ui(r->c[node == k][node == e], 1, 1);
		return 1;
	}
	if (n->op == N_CONST) {
		mpq_set(r->c[0][0], n->q);
		return 1;
	}
	if (n->op != N_ADD && n->op != N_SUB && n->op != N_MUL && n->op != N_NEG)
		return 0;
	kpoly_init(&a);
	kpoly_init(&b);
	ok = kpoly_of(t, n->a, k, e, &a) && (n->op == N_NEG || kpoly_of(t, n->b, k, e, &b));
	for (int i = 0; ok && i < KDEG; i++)
		for (int j = 0; ok && j < EDEG; j++) {
			if (n->op == N_ADD)
				mpq_add(r->c[i][j], a.c[i][j], b.c[i][j]);
			else if (n->op == N_SUB)
				mpq_sub(r->c[i][j], a.c[i][j], b.c[i][j]);
			else if (n->op == N_NEG)
				mpq_neg(r->c[i][j], a.c[i][j]);
			else if (mpq_sgn(a.c[i][j]))
				for (int i2 = 0; ok && i2 < KDEG; i2++)
					for (int j2 = 0; ok && j2 < EDEG; j2++) {
						mpq_t m;
						if (!mpq_sgn(b.c[i2][j2]))
							continue;
						if (i + i2 >= KDEG || j + j2 >= EDEG) {
							ok = 0;
							break;
						}
						mpq_init(m);
						mpq_mul(m, a.c[i][j], b.c[i2][j2]);
						mpq_add(r->c[i + i2][j + j2], r->c[i + i2][j + j2], m);
						mpq_clear(m);
					}
		}
	kpoly_clear(&a);
	kpoly_clear(&b);
	return ok;
}

/* Node f's value is leaf k times P(e): an upper bound of |P(e) - (1 +
   e)^power| over |e| <= delta, power -1 or -1/2, into *bound: the
   coefficients' differences from the binomial series, and past P's degree
   the series' tail, each |b_j| <= 1, at most delta^(D+1)/(1 - delta). */
static int unit_factor(const tree_t *t, int f, int k, int e, int half, double delta, double *bound)
{
	kpoly_t p;
	mpq_t b, d, dj, sum, m;
	mpfr_t r;
	int ok, deg = 0;
	kpoly_init(&p);
	ok = kpoly_of(t, f, k, e, &p);
	for (int i = 0; ok && i < KDEG; i++)
		for (int j = 0; ok && j < EDEG; j++)
			if (i != 1 && mpq_sgn(p.c[i][j]))
				ok = 0;    /* not K times a polynomial in L - 1 */
	if (!ok) {
		kpoly_clear(&p);
		return 0;
	}
	mpq_inits(b, d, dj, sum, m, NULL);
	mpq_set_d(d, delta);
	mpq_set_ui(dj, 1, 1);
	mpq_set_ui(b, 1, 1);
	for (int j = 0; j < EDEG; j++)
		if (mpq_sgn(p.c[1][j]))
			deg = j;
	for (int j = 0; j <= deg; j++) {
		/* |p_j - b_j| delta^j; b_(j+1) = b_j (power - j)/(j + 1) */
		mpq_sub(m, p.c[1][j], b);
		mpq_abs(m, m);
		mpq_mul(m, m, dj);
		mpq_add(sum, sum, m);
		mpq_mul(dj, dj, d);
		mpq_set_si(m, half ? -(2 * j + 1) : -(j + 1), half ? 2u * (unsigned)(j + 1) : (unsigned)(j + 1));
		mpq_canonicalize(m);
		mpq_mul(b, b, m);
	}
	/* the tail: delta^(deg+1) / (1 - delta) */
	mpq_set_ui(m, 1, 1);
	mpq_sub(m, m, d);
	mpq_div(m, dj, m);
	mpq_add(sum, sum, m);
	mpfr_init2(r, 53);
	mpfr_set_q(r, sum, MPFR_RNDU);
	*bound = mpfr_get_d(r, MPFR_RNDU);
	mpfr_clear(r);
	mpq_clears(b, d, dj, sum, m, NULL);
	kpoly_clear(&p);
	return 1;
}

static int named(const tree_t *t, const char *name)
{
	for (int i = 0; i < t->count; i++)
		if (t->n[i].name && strcmp(t->n[i].name, name) == 0)
			return i;
	return -1;
}

static int unit_setup(engine_t *g, const fn_ctx_t *c, const char **why)
{
	const tree_t *t = &c->t;
	int params = 0;
	g->unit = 1;
	if (c->style == STYLE_PAPER) {
		/* the article's unit formula, with no correction: bounded
		   against its own exact value at the direction as given, which
		   is off the rotation by what |L - 1| makes (not a rounding) */
		g->lm1 = g->kt = g->st = g->raw_k = g->raw_s = g->noise_k = g->noise_s = -1;
		g->length = add_var(g, VAR_LENGTH, 1 - g->o->unit_tolerance, 1 + g->o->unit_tolerance, why);
		return g->length >= 0;
	}
	g->lm1 = named(t, "Lm1");
	g->kt = named(t, "Kt");
	g->st = named(t, "St");
	g->raw_k = c->raw_K;
	g->raw_s = c->raw_S;
	g->noise_k = g->noise_s = -1;
	for (int i = 0; i < t->count; i++)
		if (t->n[i].op == N_PARAM && params++ < 2)
			*(params == 1 ? &g->noise_k : &g->noise_s) = i;
	if (g->lm1 < 0 || g->kt < 0 || g->st < 0 || g->raw_k < 0 || g->raw_s < 0 || g->noise_s < 0
	    || !unit_factor(t, g->kt, g->raw_k, g->lm1, 0, g->o->unit_tolerance, &g->model_k)
	    || !unit_factor(t, g->st, g->raw_s, g->lm1, 1, g->o->unit_tolerance, &g->model_s)) {
		*why = "a unit form's correction for |<u,v,w>| != 1 the bound does not model";
		return 0;
	}
	g->length = add_var(g, VAR_LENGTH, 1 - g->o->unit_tolerance, 1 + g->o->unit_tolerance, why);
	return g->length >= 0;
}

/* The direction on the box: the face's point p times sqrt(L/|p|^2). */
static int unit_direction(const engine_t *g, const af_t *box, int nv, af_t *dir)
{
	af_t n2, sq, r;
	int first = 1;
	for (int k = 0; k < g->nvars; k++) {
		if (g->kind[k] != VAR_DIRECTION)
			continue;
		af_mul(&sq, &box[k], &box[k], nv);
		if (first)
			n2 = sq, first = 0;
		else
			af_add(&n2, &n2, &sq, nv);
	}
	if (!af_recip(&r, &n2, nv))
		return 0;
	af_mul(&r, &r, &box[g->length], nv);
	if (!af_sqrt(&r, &r, nv))
		return 0;
	for (int k = 0; k < g->nvars; k++)
		if (g->kind[k] == VAR_DIRECTION)
			af_mul(&dir[k], &box[k], &r, nv);
	return 1;
}

/* At Kt or St: its value taken to be K/L or S/sqrt(L), and the code's
   exact value's difference from it an error: at most |K| model_k. */
static int unit_model(engine_t *g, int i, int nv, const char **why)
{
	int kt = i == g->kt, j = kt ? g->noise_k : g->noise_s, leaf = kt ? g->raw_k : g->raw_s;
	err_t *E = &g->E[i];
	af_t L, f, m, one;
	af_const(&one, 1, nv);
	af_add(&L, &g->X[g->lm1], &one, nv);
	if (!kt && !af_sqrt(&L, &L, nv)) {
		*why = "the direction's length is not away from zero";
		return 0;
	}
	if (!af_recip(&f, &L, nv)) {
		*why = "the direction's length is not away from zero";
		return 0;
	}
	af_mul(&g->X[i], &g->X[leaf], &f, nv);
	af_const(&m, kt ? g->model_k : g->model_s, nv);
	if (E->last == E->first) {
		E->first = j;
		E->last = j + 1;
		af_const(&E->c[j], 0, nv);
	} else if (j < E->first) {
		for (int k = j; k < E->first; k++)
			af_const(&E->c[k], 0, nv);
		E->first = j;
	}
	{
		af_t sum;
		af_mul_add(&sum, &g->X[leaf], &m, &one, &E->c[j], nv);
		E->c[j] = sum;
	}
	return 1;
}

/* ---- the operations whose propagation both evaluations share */

/* Node i = a + b or a - b: its range, and its error, its operands' */
static void propagate_addsub(engine_t *g, int i, int nv)
{
	const node_t *n = &g->c->t.n[i];
	af_t one, sign;
	af_const(&one, 1, nv);
	af_const(&sign, n->op == N_ADD ? 1 : -1, nv);
	if (n->op == N_ADD)
		af_add(&g->X[i], &g->X[n->a], &g->X[n->b], nv);
	else
		af_sub(&g->X[i], &g->X[n->a], &g->X[n->b], nv);
	err_lin(&g->E[i], &one, &g->E[n->a], &sign, &g->E[n->b], nv);
}

/* Node i = a b: its range, and its error from its operands': B Ea + A Eb,
   and Ea Eb in R */
static void propagate_mul(engine_t *g, int i, int nv)
{
	const node_t *n = &g->c->t.n[i];
	const err_t *ea = &g->E[n->a], *eb = &g->E[n->b];
	err_t *E = &g->E[i];
	af_mul(&g->X[i], &g->X[n->a], &g->X[n->b], nv);
	err_lin(E, &g->X[n->b], ea, &g->X[n->a], eb, nv);
	E->R = up_add(E->R, up_mul(err_total(ea, nv), err_total(eb, nv)));
}

/* Node i = a / b: its range, and its error from its operands' before any
   rounding of its own: a~/b~ - A/B = F/(1 + eta), F = (Ea - Q Eb)/B,
   eta = Eb/B. */
static int propagate_div(engine_t *g, int i, int nv, const char **why)
{
	const node_t *n = &g->c->t.n[i];
	const err_t *ea = &g->E[n->a], *eb = &g->E[n->b];
	err_t *E = &g->E[i];
	af_t inv, mQinv;
	double eta, F;
	if (!af_recip(&inv, &g->X[n->b], nv)) {
		*why = "a divisor's range holds zero";
		return 0;
	}
	af_mul(&g->X[i], &g->X[n->a], &inv, nv);
	af_mul(&mQinv, &g->X[i], &inv, nv);
	af_neg(&mQinv, &mQinv, nv);
	err_lin(E, &inv, ea, &mQinv, eb, nv);
	eta = up_rounded(err_total(eb, nv) / af_mig(&g->X[n->b], nv));
	if (!(eta < 0.5)) {
		*why = "a divisor's error is not small beside it";
		return 0;
	}
	F = err_total(E, nv);
	E->R = up_add(E->R, up_rounded(up_mul(F, eta) / (1 - eta)));
	return 1;
}

/* Node i = sqrt(a), likewise:
   sqrt(A + e) - sqrt(A) = e/(2 sqrt A) - e^2/(2 sqrt A (sqrt(A + e) + sqrt A)^2) */
static int propagate_sqrt(engine_t *g, int i, int nv, const char **why)
{
	const node_t *n = &g->c->t.n[i];
	const err_t *ea = &g->E[n->a];
	err_t *E = &g->E[i];
	af_t two_s, inv;
	double e = err_total(ea, nv), alo = af_lo(&g->X[n->a], nv), slo, d;
	if (!(alo > 0) || !(e < alo / 2) || !af_sqrt(&g->X[i], &g->X[n->a], nv)) {
		*why = "a square root's argument is not away from zero";
		return 0;
	}
	af_add(&two_s, &g->X[i], &g->X[i], nv);
	if (!af_recip(&inv, &two_s, nv)) {
		*why = "a square root's argument is not away from zero";
		return 0;
	}
	err_lin(E, &inv, ea, NULL, NULL, nv);
	slo = nextafter(sqrt(alo), 0);
	d = nextafter(sqrt(nextafter(alo - e, 0)), 0) + slo;
	E->R = up_add(E->R, up_rounded(up_mul(e, e) / nextafter(2 * slo * nextafter(d * d, 0), 0)));
	return 1;
}

/* hypot(a, b): X = sqrt(A^2 + B^2); its error (A Ea + B Eb)/X to first
   order, and the rest at most |e|^2 / (2 (X - |e|)), |e| <= |Ea| + |Eb|
   (the norm's Hessian is at most 1/|x| at x); where X can be 0 (T_z's
   r on the face w = 1, of u and v scaled, exact but for the forms' own
   roundings), at most |e|, hypot being 1-Lipschitz. */
static void propagate_hypot(engine_t *g, int i, int nv)
{
	const node_t *n = &g->c->t.n[i];
	const err_t *ea = &g->E[n->a], *eb = &g->E[n->b];
	err_t *E = &g->E[i];
	af_t inv, ca, cb;
	double e = up_add(err_total(ea, nv), err_total(eb, nv)), xlo;
	af_hypot(&g->X[i], &g->X[n->a], &g->X[n->b], nv);
	xlo = af_lo(&g->X[i], nv);
	if (!(e < xlo / 2) || !af_recip(&inv, &g->X[i], nv)) {
		/* hypot is 1-Lipschitz: at most |e| */
		err_zero(E);
		E->R = e;
		return;
	}
	af_mul(&ca, &g->X[n->a], &inv, nv);
	af_mul(&cb, &g->X[n->b], &inv, nv);
	err_lin(E, &ca, ea, &cb, eb, nv);
	E->R = up_add(E->R, up_rounded(up_mul(e, e) / nextafter(2 * nextafter(xlo - e, 0), 0)));
}

/* ---- the accurate style in double-word

   Where the accurate style evaluates in double-word (double and long
   double), each node's computed value is a double-word hi + lo, exact
   where the helper is (two-sums, two-products, negations, scalings by a
   power of two); a helper's own error, bounded from its operands'
   magnitudes (dd-bound.h), at most a few u^2 of them, goes to R, the
   second-order part, as does the sine and cosine helpers' error, proved
   once for the type (dd_kernel_bound).  Each lo part is bounded apart
   (g->dlo): the helpers do not renormalize.  The outputs are rounded once,
   to the type, as a cast is (cast_out). */

/* A double-word operand's magnitudes: |hi| <= |X| + |E| + |lo| */
static ddmag_t dd_mag(const engine_t *g, int k, int nv)
{
	double m = up_add(af_mag(&g->X[k], nv), err_total(&g->E[k], nv));
	return (ddmag_t){up_add(m, g->dlo[k]), g->dlo[k]};
}

/* a lower bound of |y.hi| and |y.hi + y.lo|, or 0 */
static double dd_mig(const engine_t *g, int k, int nv)
{
	double m = af_mig(&g->X[k], nv) - err_total(&g->E[k], nv) - g->dlo[k];
	return m > 0 ? nextafter(m * (1 - 0x1p-50), 0) : 0;
}

/* Node i = sqrt(a^2 + b^2), a and b exact: its error relative to the
   exact value at each point (ddb_sqrt_squares), times the largest value on
   the box, where that is below the error bounded from the argument's
   magnitudes (than), which holds only away from 0 (T_z's r, on the face
   w = 1, reaches 0).  0 where node i is not one, or that is not below. */
static int dd_sqrt_squares(engine_t *g, int i, int nv, double than)
{
	const node_t *n = &g->c->t.n[i];
	int a, b;
	double rel, lo_rel, m;
	af_t x;
	if (!tree_sum_of_squares(&g->c->t, n->a, &a, &b) || g->isdd[a] || g->isdd[b])
		return 0;
	af_hypot(&x, &g->X[a], &g->X[b], nv);
	m = af_mag(&x, nv);
	rel = ddb_sqrt_squares(g->p_eval, &lo_rel);
	if (!(up_mul(rel, m) < than))
		return 0;
	g->X[i] = x;
	err_zero(&g->E[i]);
	g->E[i].R = up_mul(rel, m);
	g->dlo[i] = up_mul(lo_rel, m);
	return 1;
}

static int dd_evaluate(engine_t *g, int i, int nv, const af_t *box, const char **why)
{
	const tree_t *t = &g->c->t;
	const node_t *n = &t->n[i];
	err_t *E = &g->E[i];
	af_t *X = &g->X[i], minus_one;
	const int p = g->p_eval;
	double own = 0;
	af_const(&minus_one, -1, nv);
	switch (n->op) {
	case N_NEG:
		af_neg(X, &g->X[n->a], nv);
		err_lin(E, &minus_one, &g->E[n->a], NULL, NULL, nv);
		g->dlo[i] = g->dlo[n->a];
		return 1;
	case N_ADD: case N_SUB:
		if (g->var_of[i] >= 0) {
			/* P2 - P1 as a two-sum: exact on the box, its lo at most u |X| */
			*X = box[g->var_of[i]];
			g->dlo[i] = up_mul(ldexp(1.0, -p), up_mul(1 + 0x1p-50, af_mag(X, nv)));
			return 1;
		}
		propagate_addsub(g, i, nv);
		own = ddb_add(dd_mag(g, n->a, nv), dd_mag(g, n->b, nv), p, &g->dlo[i]);
		break;
	case N_MUL:
		propagate_mul(g, i, nv);
		if (t->n[n->a].op == N_SCALE || t->n[n->b].op == N_SCALE) {
			g->dlo[i] = g->dlo[t->n[n->a].op == N_SCALE ? n->b : n->a];
			return 1;    /* by a power of two, part by part */
		}
		own = ddb_mul(dd_mag(g, n->a, nv), dd_mag(g, n->b, nv), p, &g->dlo[i]);
		break;
	case N_DIV:
		if (!propagate_div(g, i, nv, why))
			return 0;
		if (t->n[n->b].op == N_SCALE) {
			g->dlo[i] = g->dlo[n->a];
			return 1;    /* div2_qd: exact */
		}
		own = ddb_div(dd_mag(g, n->a, nv), dd_mag(g, n->b, nv), dd_mig(g, n->b, nv), p, &g->dlo[i]);
		break;
	case N_CALL:
		if (strcmp(n->text, "sqrt") == 0) {
			int ok = propagate_sqrt(g, i, nv, why);
			if (ok)
				own = ddb_sqrt(dd_mag(g, n->a, nv), dd_mig(g, n->a, nv), p, &g->dlo[i]);
			if (dd_sqrt_squares(g, i, nv, ok && isfinite(own) ? up_add(err_total(E, nv), own) : INFINITY))
				return 1;
			if (!ok)
				return 0;
			break;
		}
		if (strcmp(n->text, "sin") == 0 || strcmp(n->text, "cos") == 0) {
			trig_value(X, n, &box[g->var_of[n->a]], nv);
			E->R = g->kernel_err;
			g->dlo[i] = g->kernel_lo;
			return 1;
		}
		if (tree_is_degree_pair(n->text)) {
			trig_value(X, n, &box[g->var_of[n->a]], nv);
			E->R = n->text[0] == 's' ? g->deg.s : g->deg.v;
			g->dlo[i] = g->deg.lo;
			return 1;
		}
		if (strcmp(n->text, "sind") == 0 || strcmp(n->text, "cosd") == 0) {
			/* sincos_deg's double-words */
			trig_value(X, n, &box[g->var_of[n->a]], nv);
			E->R = g->deg.sc;
			g->dlo[i] = g->deg.sc_lo;
			return 1;
		}
		*why = "a call the bound does not model";
		return 0;
	default:
		*why = "an operation the bound does not model in double-word";
		return 0;
	}
	if (!isfinite(own)) {
		*why = "a double-word divisor or square root not away from zero";
		return 0;
	}
	E->R = up_add(E->R, own);
	return 1;
}

/* Half an ulp of the binade of the values of magnitude at most m, in a
   format of p bits: half_ulp's, but where m is a power of two, which
   rounds exactly, that of the binade below. */
static double half_ulp_upto(double m, int p)
{
	int e;
	return frexp(m, &e) == 0.5 ? half_ulp(m, p) / 2 : half_ulp(m, p);
}

/* Node i's rounding (a sum, product or quotient's).  At a vertex of the
   positions, one that depends on them is within half an ulp of the
   binade of its largest magnitude over the positions' box (mag_pos), a
   constant: the first-order part stays convex in the positions (the
   coefficient of a node that depends on them does not, the outputs being
   linear in them), so that its vertices still bound it. */
static void round_node(engine_t *g, int i, long vertex, int nv)
{
	if (vertex >= 0 && g->posdep[i] && g->mag_pos[i] >= 0)
		err_fixed(&g->E[i], i, half_ulp_upto(g->mag_pos[i], g->p_eval), nv);
	else
		err_round(&g->E[i], i, &g->X[i], err_total(&g->E[i], nv), 1, g->p_eval, g->relative[i], nv);
}

/* Evaluate the graph on a box (nv variables): the positions at the
   vertex given (bit j of vertex: position j is +2, else -2), or, vertex
   < 0, as the variables after the box's; returns 0 (with why) where it
   cannot.  reuse: the nodes that depend on no position are as the last
   call left them (the same box and pass, another vertex), and only the
   others are evaluated again. */
static int evaluate(engine_t *g, const af_t *box, int nv, long vertex, int reuse, const char **why)
{
	const tree_t *t = &g->c->t;
	af_t minus_one, dir[AF_MAX];
	af_const(&minus_one, -1, nv);
	if (g->unit && !unit_direction(g, box, nv, dir)) {
		*why = "the direction's length is not away from zero";
		return 0;
	}
	for (int i = 0; i < g->nnodes; i++) {
		const node_t *n = &t->n[i];
		err_t *E = &g->E[i];
		af_t *X = &g->X[i];
		if (reuse && !g->posdep[i])
			continue;
		err_zero(E);
		g->dlo[i] = 0;
		if (g->unused[i] || g->skip[i]) {
			af_const(X, 0, nv);
			continue;
		}
		if (g->isdd[i]) {
			if (!dd_evaluate(g, i, nv, box, why))
				return 0;
			if (g->unit && (i == g->kt || i == g->st) && !unit_model(g, i, nv, why))
				return 0;
			continue;
		}
		switch (n->op) {
		case N_PARAM:
			if (g->var_of[i] >= 0 && g->unit && g->kind[g->var_of[i]] == VAR_DIRECTION)
				*X = dir[g->var_of[i]];
			else if (g->var_of[i] >= 0)
				*X = box[g->var_of[i]];
			else if (g->pos_of[i] >= 0 && vertex >= 0)
				af_const(X, vertex >> g->pos_of[i] & 1 ? 2 : -2, nv);
			else if (g->pos_of[i] >= 0)
				*X = box[g->nvars + g->pos_of[i]];
			else    /* an angle, seen only through sin and cos */
				af_const(X, 0, nv);
			break;
		case N_CONST:
			af_const(X, mpq_get_d(n->q), nv);   /* dyadic, at most 53 bits: exact */
			break;
		case N_SCALE:
			af_const(X, 1, nv);
			break;
		case N_NEG:
			af_neg(X, &g->X[n->a], nv);
			err_lin(E, &minus_one, &g->E[n->a], NULL, NULL, nv);
			break;
		case N_ADD: case N_SUB:
			if (g->var_of[i] >= 0) {
				/* P2 - P1, exact on the box, rounded once */
				*X = box[g->var_of[i]];
				err_round(E, i, X, 0, 1, g->p_eval, 1, nv);
				break;
			}
			propagate_addsub(g, i, nv);
			round_node(g, i, vertex, nv);
			break;
		case N_MUL:
			propagate_mul(g, i, nv);
			/* fused: exact, and the sum that reads it rounds once */
			if (!(exact_factor(&t->n[n->a]) || exact_factor(&t->n[n->b]) || g->fused[i]))
				round_node(g, i, vertex, nv);
			break;
		case N_DIV:
			if (!propagate_div(g, i, nv, why))
				return 0;
			if (!exact_factor(&t->n[n->b]))
				round_node(g, i, vertex, nv);
			break;
		case N_CALL:
			if (strcmp(n->text, "sqrt") == 0) {
				if (!propagate_sqrt(g, i, nv, why))
					return 0;
				err_round(E, i, X, err_total(E, nv), 1, g->p_eval, g->relative[i], nv);
			} else if (strcmp(n->text, "sin") == 0 || strcmp(n->text, "cos") == 0) {
				trig_value(X, n, &box[g->var_of[n->a]], nv);
				if (g->fast_trig > 0)
					err_fast_trig(E, i, X, g->fast_trig, 2 * g->libm, g->p_eval, nv);
				else    /* libm: within libm ulps of the exact value */
					err_trig(E, i, X, 0, 2 * g->libm, g->p_eval, nv);
			} else if (tree_is_degree_pair(n->text)) {
				/* sinvers_deg in plain arithmetic */
				trig_value(X, n, &box[g->var_of[n->a]], nv);
				err_fixed(E, i, n->text[0] == 's' ? g->deg.s : g->deg.v, nv);
			} else if (strcmp(n->text, "sind") == 0 || strcmp(n->text, "cosd") == 0) {
				trig_value(X, n, &box[g->var_of[n->a]], nv);
				if (g->fast_trig_deg > 0) {
					/* the fast style's helper's, within its bound */
					err_fixed(E, i, g->fast_trig_deg, nv);
				} else if (g->deg_sc_dd) {
					/* a double-word within deg.sc, rounded once */
					err_trig(E, i, X, g->deg.sc, 1, g->p_eval, nv);
					E->R = up_add(E->R, g->deg.sc);
				} else {
					/* libm's, of an argument within deg.sc (1-Lipschitz) */
					err_trig(E, i, X, g->deg.sc, 2 * g->libm, g->p_eval, nv);
					E->R = up_add(E->R, g->deg.sc);
				}
			} else {
				*why = "a call the bound does not model";
				return 0;
			}
			break;
		case N_CALL2:
			if (strcmp(n->text, "hypot") != 0) {
				*why = "a call the bound does not model";
				return 0;
			}
			propagate_hypot(g, i, nv);
			/* libm: within hypot ulps of the exact value */
			err_round(E, i, X, err_total(E, nv), 2 * g->hypot, g->p_eval, g->relative[i], nv);
			break;
		default:
			*why = "an operation the bound does not model";
			return 0;
		}
		if (g->unit && (i == g->kt || i == g->st) && !unit_model(g, i, nv, why))
			return 0;
	}
	return 1;
}

/* ---- the domain */

static int add_var(engine_t *g, var_kind_t kind, double lo, double hi, const char **why)
{
	if (g->nvars + g->npos >= AF_MAX) {
		*why = "too many inputs";
		return -1;
	}
	g->kind[g->nvars] = kind;
	g->lo[g->nvars] = lo;
	g->hi[g->nvars] = hi;
	return g->nvars++;
}

/* A Jacobian's columns, in the metric of the audit (docs/accuracy.md):
   the derivatives in x, y, z and P1 are entries of R and I - R, in ulps
   of 1; in theta, a length, in ulps of the positions' scale, as the point;
   in the direction, a length over a length, in ulps of the scale over
   |<u, v, w>| (box_bound).  The audit's unit is the larger of that and of
   the column's largest entry, never below it. */
static int jacobian_setup(engine_t *g, const fn_ctx_t *c, const char **why)
{
	if (c->fn->shape == SHAPE_MATRIX_DERIV) {
		*why = "a matrix's derivatives in its parameters (--jacobian): not bounded";
		return 0;
	}
	if (c->fn->shape != SHAPE_JACOBIAN)
		return 1;
	if (c->fn->form == FORM_UNIT) {
		*why = "a unit form's derivatives: not bounded";
		return 0;
	}
	g->out_role = xmalloc((size_t)c->nout);
	for (int e = 0; e < c->nout; e++) {
		int role = fn_output_role(c, e);
		if (role == ROLE_SECOND_POINT) {
			*why = "a derivative in the second point: not bounded";
			return 0;
		}
		g->out_role[e] = (char)role;
	}
	return 1;
}

/* Is output e a Jacobian's derivative in the direction? */
static int direction_column(const engine_t *g, int e)
{
	return g->out_role && g->out_role[e] == ROLE_DIRECTION;
}

/* Is it one in x, y or z, an entry of the rotation R, at most 1 in
   magnitude? */
static int rotation_column(const engine_t *g, int e)
{
	return g->out_role && g->out_role[e] == ROLE_POINT;
}

/* Or one in the line's point, an entry of I - R, at most 2 in magnitude
   (1 - R_ii in [0, 2], -R_ij in [-1, 1])? */
static int line_point_column(const engine_t *g, int e)
{
	return g->out_role && g->out_role[e] == ROLE_LINE_POINT;
}

/* The direction's largest length on the box: the engine's unit over the
   audit's for a derivative in the direction (jacobian_setup). */
static double direction_length(const engine_t *g, const double *lo, const double *hi)
{
	double s = 0;
	for (int k = 0; k < g->nvars; k++)
		if (g->kind[k] == VAR_DIRECTION) {
			double m = fmax(fabs(lo[k]), fabs(hi[k]));
			s = up_add(s, up_rounded(m * m));
		}
	return up_rounded(sqrt(s) * (1 + 0x1p-52));
}

/* The nodes that the outputs of a pass (all, pass < 0) do not read,
   or read only through a scale (the scale taken as 1, below) */
static char *unused_by(const engine_t *g, int pass)
{
	const tree_t *t = &g->c->t;
	char *unused = xmalloc((size_t)t->count);
	memset(unused, 1, (size_t)t->count);
	for (int e = 0; e < g->c->nout; e++)
		if (pass < 0 || g->out_pass[e] == pass)
			unused[g->c->root[e]] = 0;
	for (int i = t->count - 1; i >= 0; i--) {
		const node_t *n = &t->n[i];
		if (unused[i] || n->op == N_SCALE)
			continue;
		if (n->a >= 0)
			unused[n->a] = 0;
		if (n->b >= 0)
			unused[n->b] = 0;
		if (n->c >= 0)
			unused[n->c] = 0;
	}
	return unused;
}

/* The symmetries of the code, which spare the boxes their images.  The
   reflection in the plane x_k = 0 (k = 0, 1, 2) negates component k of
   the direction and of every position and every angle (a reflection
   turns a rotation's sense); the mirror (d, theta) -> (-d, -theta) is the
   same rotation.  Where under one of them every node the code evaluates
   is even or odd (the parameters it negates odd, the others, the
   constants and the scales even; a sum of two of one parity, a product
   or quotient of any; sin odd in an odd argument, cos, sqrt, fabs and
   hypot even), each rounding to nearest at the image of an input is the
   negation or the copy of the original's, fl(-x) = -fl(x), and each libm
   call or helper is modelled by a bound on its error that depends only
   on the exact value's magnitude: the image's errors are those of an
   admissible evaluation at the original input, with the odd nodes'
   signs flipped.  So a bound over a box is a bound over its image, and
   the boxes need cover one of them: with the three reflections, the
   directions whose components are all at least 0 (the face +1 of the
   cube, the others in [0, 1]); with the mirror alone, the faces +1
   (first_boxes).  The angles' range [-pi, pi] is its own image, and so
   is the positions' box.  The half turn adds pi to the argument of the
   sines and cosines of the one angle: it negates every sine and cosine
   (their errors' models depend on the magnitudes only); where every node
   is even or odd under it (the sines and cosines odd, every parameter
   even), the argument's range is [0, pi], its image the rest. */
static int symmetric_under(const engine_t *g, int axis)    /* -1: the mirror; -2: the half turn */
{
	const tree_t *t = &g->c->t;
	enum { EVEN, ODD, NONE };
	char *par = xmalloc((size_t)t->count);
	int ok = 1;
	for (int i = 0; i < t->count; i++) {
		const node_t *n = &t->n[i];
		int pa = n->a >= 0 ? par[n->a] : NONE, pb = n->b >= 0 ? par[n->b] : NONE;
		int both = pa != NONE && pb != NONE, k = tree_direction_difference(t, i);
		switch (n->op) {
		case N_PARAM: {
			const param_t *p = param_by_name(n->text);
			if (axis == -2)
				par[i] = EVEN;    /* an angle: seen only through sin and cos */
			else if (p->role == ROLE_ANGLE)
				par[i] = ODD;
			else if (p->role == ROLE_SECOND_POINT)    /* seen only through P2 - P1 (setup) */
				par[i] = axis >= 0 && p->var % 3 == axis ? ODD : EVEN;
			else if (axis < 0)
				par[i] = p->role == ROLE_DIRECTION ? ODD : EVEN;
			else
				par[i] = p->var % 3 == axis ? ODD : EVEN;    /* x y z, a b c, u v w */
			break;
		}
		case N_CONST: case N_SCALE:
			par[i] = EVEN;
			break;
		case N_NEG:
			par[i] = (char)pa;
			break;
		case N_ADD: case N_SUB:
			if (k >= 0)    /* P2 - P1: a direction */
				par[i] = axis == -2 ? EVEN : axis < 0 || k == axis ? ODD : EVEN;
			else
				par[i] = pa == pb ? (char)pa : NONE;
			break;
		case N_MUL: case N_DIV:
			par[i] = both ? (char)(pa ^ pb) : NONE;
			break;
		case N_CALL:
			if (axis == -2 && tree_is_trig(n))
				par[i] = strcmp(n->text, "vers_deg") ? ODD : NONE;    /* 1 - cos: no parity */
			else if (pa == NONE)
				par[i] = NONE;
			else if (!strcmp(n->text, "sin") || !strcmp(n->text, "sind") || !strcmp(n->text, "sin_deg"))
				par[i] = (char)pa;
			else if (tree_is_trig(n) || !strcmp(n->text, "fabs"))
				par[i] = EVEN;
			else
				par[i] = !strcmp(n->text, "sqrt") && pa == EVEN ? EVEN : NONE;
			break;
		case N_CALL2:
			par[i] = !strcmp(n->text, "hypot") && both ? EVEN : NONE;
			break;
		default:
			par[i] = NONE;
		}
		if (par[i] == NONE && !g->unused[i])
			ok = 0;
	}
	free(par);
	return ok;
}

static void symmetry_setup(engine_t *g)
{
	int ndir = 0, nangle = 0, angle = -1;
	for (int k = 0; k < g->nvars; k++) {
		ndir += g->kind[k] == VAR_DIRECTION;
		if (g->kind[k] == VAR_ANGLE)
			nangle++, angle = k;
	}
	g->reflections = ndir == 3;
	for (int axis = 0; axis < 3 && g->reflections; axis++)
		g->reflections = symmetric_under(g, axis);
	g->mirror = ndir > 0 && symmetric_under(g, -1);
	if (nangle == 1 && symmetric_under(g, -2))
		g->lo[angle] = 0;
}

/* As emit.c prints with fma (fma.h): the plain printing's products fused,
   in a fast derivative's first pass (the double-word one has none). */
static void fma_setup(engine_t *g)
{
	const int count = g->c->t.count;
	g->fused_pass[0] = xmalloc((size_t)count);
	g->fused_pass[1] = xcalloc((size_t)count, 1);
	g->fused = g->fused_pass[0];
	fma_fused(g->c, g->fused_pass[0]);
}

static int setup(engine_t *g, const fn_ctx_t *c, const bound_opts_t *o, const char **why)
{
	const tree_t *t = &c->t;
	const prec_t *eval = prec_eval(c->prec, c->style);
	memset(g, 0, sizeof *g);
	g->c = c;
	g->o = o;
	g->nnodes = t->count;
	g->nnoise = t->count + c->nout;
	g->p_eval = eval->bits;
	g->p_out = precs[c->prec].bits;
	g->cast_out = eval != &precs[c->prec];
	g->libm = o->libm_ulps[eval - precs];
	g->hypot = o->hypot_ulps[eval - precs];
	/* as emit.c evaluates: the accurate style in double-word (fn_double_word) */
	if (fn_double_word(c->fn, c->style, c->prec)) {
		g->dd = 1;
		/* each output a double-word, rounded once to the type, a
		   batch's in its loop too */
		g->cast_out = 1;
		if (!dd_kernel_bound(g->p_out, &g->kernel_err, &g->kernel_lo, why))
			return 0;
	}
	/* as emit.c prints a fast derivative (fast_derived_dd): the outputs
	   that are entries of the rotation, and the point, in plain
	   arithmetic; the others from the same graph in double-word, with
	   plain sin and cos, each rounded once to the type */
	if (fn_fast_double_word_part(c->fn, c->style, c->prec))
		g->dd = g->fast_derived = 1;
	/* as emit.c prints the fast style in double (uses_fast_trig), a
	   derivative's double-word part too: sin and cos of radians by
	   fast-trig.c's helper */
	if (c->style == STYLE_FAST && eval == &precs[PREC_DOUBLE]) {
		g->fast_trig = ldexp(fast_trig_bound(c->fma), -53);
		g->fast_trig_deg = ldexp(fast_trig_deg_bound(c->fma), -53);
	}
	if (c->fn->degrees) {
		/* the helpers as emit.c prints them: sind and cosd in double-word
		   where the evaluation type has it, sinvers_deg in double-word
		   in the double-word evaluation (above), else plain; but */
		g->deg_sc_dd = eval->double_word;
		if (!deg_bound_printed(g->p_eval, g->libm, g->dd, g->deg_sc_dd, &g->deg, why))
			return 0;
		/* the fast style's in double: fast-trig.c's, sind and cosd
		   (fast_trig_deg) and sinvers_deg */
		if (g->fast_trig_deg > 0)
			deg_bound_fast_sinvers(ldexp(fast_trig_half_deg_bound(c->fma), -53), &g->deg);
	}
	if (!jacobian_setup(g, c, why))
		return 0;
	g->var_of = xmalloc((size_t)t->count * sizeof *g->var_of);
	g->pos_of = xmalloc((size_t)t->count * sizeof *g->pos_of);
	g->posdep = xmalloc((size_t)t->count);
	g->isdd_pass[0] = xcalloc((size_t)t->count, 1);
	g->isdd_pass[1] = xcalloc((size_t)t->count, 1);
	g->isdd = g->isdd_pass[g->fast_derived];
	g->out_pass = xcalloc((size_t)c->nout, 1);
	g->second = xcalloc((size_t)c->nout, sizeof *g->second);
	g->mag_pos = xcalloc((size_t)t->count, sizeof *g->mag_pos);
	for (int e = 0; e < c->nout; e++)
		g->out_pass[e] = (char)(g->fast_derived && fn_output_derived(c, e));
	g->dlo = xcalloc((size_t)t->count, sizeof *g->dlo);
	/* A scale (N_SCALE) is a power of two the code picks from its inputs
	   (the direction, the positions) and multiplies or divides by: it
	   changes no rounding (barring overflow and underflow, assumed away),
	   so it is taken as 1, and what it is computed from is not used. */
	g->unused = unused_by(g, -1);
	/* a pass evaluates only what its outputs read */
	for (int pass = 0; pass < 2; pass++)
		g->skip_pass[pass] = unused_by(g, pass);
	g->skip = g->skip_pass[g->fast_derived];
	for (int i = 0; i < t->count; i++) {
		const node_t *n = &t->n[i];
		if (g->unused[i])
			continue;
		{
			int ops[3] = {n->a, n->b, n->c};
			for (int k = 0; k < 3 && n->op != N_SCALE; k++)
				if (ops[k] >= 0 && t->n[ops[k]].op == N_SCALE && !(n->op == N_MUL || (n->op == N_DIV && k == 1))) {
					*why = "a scale used but as a factor or a divisor";
					return 0;
				}
		}
		/* as emit.c prints it (a batch's points too, in the loop) */
		g->isdd[i] = g->dd && (g->fast_derived ? tree_dd_node_plain_trig(t, i) : tree_dd_node(t, i));
		if (!g->isdd[i] && n->op != N_SCALE && tree_reads(t, i, g->isdd)) {
			*why = "a plain operation on a double-word value";
			return 0;
		}
	}
	fma_setup(g);
	for (int i = 0; i < t->count; i++) {
		const node_t *n = &t->n[i];
		g->var_of[i] = g->pos_of[i] = -1;
		g->posdep[i] = 0;
		if (g->unused[i])
			continue;
		if (n->op == N_PARAM) {
			const param_t *p = param_by_name(n->text);
			if (!p) {
				*why = "a parameter of no known role";
				return 0;
			}
			if (p->role == ROLE_DIRECTION) {
				if ((g->var_of[i] = add_var(g, VAR_DIRECTION, -1, 1, why)) < 0)
					return 0;
			} else if (p->role == ROLE_SECOND_POINT) {
				/* seen only through the direction P2 - P1 (below) */
			} else if (p->role != ROLE_ANGLE) {
				if (g->npos == MAX_POSITIONS || g->nvars + g->npos + 1 > AF_MAX) {
					*why = "too many inputs";
					return 0;
				}
				g->pos_of[i] = g->npos++;
				g->posdep[i] = 1;
			}
			continue;
		}
		if (tree_direction_difference(t, i) >= 0) {
			/* the line through two points: its direction, d - a,
			   rounded once, is a variable of the boxes as a direction
			   given is (every direction is some P2 - P1) */
			if ((g->var_of[i] = add_var(g, VAR_DIRECTION, -1, 1, why)) < 0)
				return 0;
			continue;
		}
		if (tree_is_trig(n)) {
			/* the argument: an angle, or an angle times a power of two */
			const node_t *a = &t->n[n->a];
			int ok = a->op == N_PARAM
				 || (a->op == N_MUL && ((t->n[a->a].op == N_PARAM && is_pow2_const(&t->n[a->b]))
							|| (t->n[a->b].op == N_PARAM && is_pow2_const(&t->n[a->a]))));
			if (!ok || (a->op == N_PARAM && param_by_name(a->text)->role != ROLE_ANGLE)) {
				*why = "a sine or cosine of something but an angle";
				return 0;
			}
			if (g->var_of[n->a] < 0
			    && (g->var_of[n->a] = add_var(g, VAR_ANGLE, -3.1415926535897936, 3.1415926535897936, why)) < 0)
				return 0;
			continue;
		}
		/* linear in the positions: no product, quotient or call of two
		   things that depend on them */
		{
			int da = n->a >= 0 && g->posdep[n->a], db = n->b >= 0 && g->posdep[n->b];
			g->posdep[i] = da || db;
			if (n->op == N_SCALE) {
				g->posdep[i] = 0;    /* taken as 1 (above) */
				continue;
			}
			if ((n->op == N_MUL && da && db) || (n->op == N_DIV && db) || ((n->op == N_CALL || n->op == N_CALL2) && (da || db))) {
				*why = "not linear in the positions";
				return 0;
			}
		}
	}
	/* The direction is taken with its largest component exactly 1 (the
	   code's scaling then leaves it as it is); the real one is rho times
	   that, rho in [1, 2), times a power of two.  The bound is the same for
	   every rho where each rounding of a value that scales with rho (of
	   degree k != 0 in the direction) is taken relative, u |x| (then it
	   scales as rho^k, as the value's effect on an output scales as
	   rho^-k): in the ulps of its binade only where the value does not
	   depend on rho.  The same holds for the positions, of which the
	   outputs are of degree 1. */
	{
		int *deg = xmalloc((size_t)t->count * sizeof *deg);
		enum { MIXED = 1000 };
		for (int i = 0; i < t->count; i++) {
			const node_t *n = &t->n[i];
			int da = n->a >= 0 ? deg[n->a] : 0, db = n->b >= 0 ? deg[n->b] : 0;
			switch (n->op) {
			case N_PARAM:
				deg[i] = g->var_of[i] >= 0 && g->kind[g->var_of[i]] == VAR_DIRECTION;
				break;
			case N_SUB:
				if (g->var_of[i] >= 0) {    /* a direction, P2 - P1 */
					deg[i] = 1;
					break;
				}
				deg[i] = da == db ? da : MIXED;
				break;
			case N_CONST: case N_SCALE:
				deg[i] = 0;
				break;
			case N_MUL:
				deg[i] = da == MIXED || db == MIXED ? MIXED : da + db;
				break;
			case N_DIV:
				deg[i] = da == MIXED || db == MIXED ? MIXED : da - db;
				break;
			case N_ADD:
				deg[i] = da == db ? da : MIXED;
				break;
			case N_NEG:
				deg[i] = da;
				break;
			case N_CALL:
				deg[i] = tree_is_trig(n) ? 0 : strcmp(n->text, "sqrt") == 0 && da != MIXED && da % 2 == 0 ? da / 2 : MIXED;
				break;
			case N_CALL2:    /* hypot, the rest unused (a scale's fmax) */
				deg[i] = strcmp(n->text, "hypot") == 0 && da == db ? da : MIXED;
				break;
			default:
				deg[i] = MIXED;
			}
		}
		/* a unit form's direction is on the sphere's shell as given
		   (unit_direction): no rho, and each value's binade is its own */
		g->relative = xmalloc((size_t)t->count);
		for (int i = 0; i < t->count; i++)
			g->relative[i] = g->posdep[i] || (deg[i] != 0 && c->fn->form != FORM_UNIT);
		free(deg);
	}
	/* an angle is used only through sin and cos (and the multiple they take) */
	for (int i = 0; i < t->count; i++) {
		const node_t *n = &t->n[i];
		int operands[2] = {n->a, n->b};
		if (tree_is_trig(n) || n->op == N_PARAM || n->op == N_CONST)
			continue;
		for (int k = 0; k < 2; k++) {
			int a = operands[k];
			int angle_param = a >= 0 && t->n[a].op == N_PARAM && param_by_name(t->n[a].text)->role == ROLE_ANGLE;
			int trig_arg = a >= 0 && g->var_of[a] >= 0 && g->kind[g->var_of[a]] == VAR_ANGLE;
			if ((trig_arg && t->n[a].op != N_PARAM) || (angle_param && g->var_of[i] < 0)) {
				*why = "an angle used but through sin and cos";
				return 0;
			}
		}
	}
	/* the second point is used only in the direction's differences */
	for (int i = 0; i < t->count; i++) {
		const node_t *n = &t->n[i];
		int operands[2] = {n->a, n->b};
		if (tree_direction_difference(t, i) >= 0)
			continue;
		for (int k = 0; k < 2; k++)
			if (operands[k] >= 0 && t->n[operands[k]].op == N_PARAM
			    && param_by_name(t->n[operands[k]].text)->role == ROLE_SECOND_POINT) {
				*why = "the second point used but in the direction P2 - P1";
				return 0;
			}
	}
	if (c->fn->form == FORM_UNIT && !unit_setup(g, c, why))
		return 0;
	symmetry_setup(g);
	g->X = xmalloc((size_t)t->count * sizeof *g->X);
	g->E = xmalloc((size_t)t->count * sizeof *g->E);
	g->pool = xmalloc((size_t)t->count * (size_t)g->nnoise * sizeof *g->pool);
	for (int i = 0; i < t->count; i++)
		g->E[i].c = g->pool + (size_t)i * (size_t)g->nnoise;
	return 1;
}

static void release(engine_t *g)
{
	free(g->var_of);
	free(g->pos_of);
	free(g->posdep);
	free(g->relative);
	free(g->isdd_pass[0]);
	free(g->isdd_pass[1]);
	free(g->out_pass);
	free(g->skip_pass[0]);
	free(g->skip_pass[1]);
	free(g->fused_pass[0]);
	free(g->fused_pass[1]);
	free(g->second);
	free(g->mag_pos);
	free(g->unused);
	free(g->dlo);
	free(g->out_role);
	free(g->X);
	free(g->E);
	free(g->pool);
}

/* Is output e rounded to the output type, from the evaluation type or
   from a double-word (a fast derivative's double-word outputs)? */
static int rounded_to_type(const engine_t *g, int e)
{
	return g->cast_out || g->out_pass[e];
}

/* Is the last rounding of output root r counted apart, in ulps of the
   output itself?  Where r depends on the positions, the scale of the
   audit (docs/accuracy.md) is the largest of the positions' coordinates
   and of |r's exact value|: never below either, so that an error in ulps
   of the positions' (the engine's unit) is at most as many of it, and the
   last rounding, to nearest, of a value y~ within b of the exact y is at
   most half its ulp, that is half an ulp of the scale, or, where y~ is
   in a binade above the scale's (y is then within b of the power of two
   between them), at most b and at most one ulp of the scale (half an ulp
   of the binade above, the only one y~ can reach while b is below 2^(p-1)
   ulps).  The relative rounding u |y~| would count up to 3.5 of the
   engine's unit, for a result 3.5 times larger than the positions.  The
   last rounding is the cast to the output type, or the root's own
   (noise r: no other node makes it). */
static int last_rounding_apart(const engine_t *g, int e, int r)
{
	return g->posdep[r] && (rounded_to_type(g, e) || g->E[r].last == r + 1);
}

double bound_last_rounding(double b, int p)
{
	return b < ldexp(1.0, p - 1) ? fmax(0.5, fmin(b, 1)) : b;
}

double bound_before_last(double B, int p)
{
	/* the inverse of b + bound_last_rounding(b, p), increasing */
	double b = B <= 1 ? B - 0.5 : B <= 2 ? B / 2 : B - 1;
	if (!(b < ldexp(1.0, p - 1)))
		b = B / 2;
	return b > 0 ? b : 0;
}

/* Is output e an entry of a rotation's 3x3 block, so that its exact
   value is at most 1 in magnitude (a rotation matrix is orthogonal; T_P1's
   block is the identity; not the paper style's unit formula, off the
   rotation where |<u,v,w>| is not 1)? */
static int in_rotation_block(const fn_ctx_t *c, int e)
{
	const fn_spec_t *fn = c->fn;
	return (fn->shape == SHAPE_MATRIX3 || fn->shape == SHAPE_MATRIX4) && !fn->derivative && c->cols
	       && e / c->cols < 3 && e % c->cols < 3 && !(fn->form == FORM_UNIT && c->style == STYLE_PAPER);
}

/* The last rounding, to p bits, of a value within b of an exact y, |y| <=
   mx: half an ulp of mx's binade, or, where y + b can reach the binade
   above, at most b there too (its power of two is within b of it, and
   representable), and at most half an ulp of that binade. */
static double block_rounding(double mx, double b, int p)
{
	double m = up_add(mx, b);
	int e_x, e_m;
	if (mx == 0)
		return half_ulp(m, p);
	(void)frexp(mx, &e_x);
	(void)frexp(m, &e_m);
	if (e_x == e_m)
		return half_ulp(m, p);
	return fmax(half_ulp(mx, p), fmin(b, half_ulp(m, p)));
}

/* Each output's bound on the box lo..hi, in ulps of its scale, into
   entry[]; returns the largest: +inf if the box is too wide to see its
   divisors and square roots away from zero (it must be split), -1 if a
   point is (why says what). */
static double box_bound(engine_t *g, const double *lo, const double *hi, double *entry, const char **why)
{
	double worst = 0, eps = ldexp(1.0, 1 - g->p_out);
	int nout = g->c->nout, point = 1;
	af_t box[AF_MAX];
	for (int k = 0; k < g->nvars; k++) {
		af_var(&box[k], lo[k], hi[k], k, g->nvars + g->npos);
		point &= lo[k] == hi[k];
	}
	for (int e = 0; e < nout; e++)
		entry[e] = 0;
	for (int pass = 0; pass < 2; pass++) {
		int any = 0;
		for (int e = 0; e < nout; e++)
			any |= g->out_pass[e] == pass;
		if (!any)
			continue;
		g->isdd = g->isdd_pass[pass];
		g->skip = g->skip_pass[pass];
		g->fused = g->fused_pass[pass];
		/* the second-order part over the whole box, positions included,
		   and each node's largest magnitude there (round_node) */
		if (g->npos) {
			for (int i = 0; i < g->c->t.count; i++)
				g->mag_pos[i] = -1;
			for (int j = 0; j < g->npos; j++)
				af_var(&box[g->nvars + j], -2, 2, g->nvars + j, g->nvars + g->npos);
			if (!evaluate(g, box, g->nvars + g->npos, -1, 0, why))
				return point ? -1 : INFINITY;
			for (int i = 0; i < g->c->t.count; i++)
				if (g->posdep[i] && !g->unused[i] && !g->skip[i])
					g->mag_pos[i] = up_add(af_mag(&g->X[i], g->nvars + g->npos),
							       err_total(&g->E[i], g->nvars + g->npos));
			for (int e = 0; e < nout; e++)
				if (g->out_pass[e] == pass)
					g->second[e] = g->E[g->c->root[e]].R;
		}
		for (long v = 0; v < 1L << g->npos; v++) {
			if (!evaluate(g, box, g->nvars, v, v > 0, why))
				return point ? -1 : INFINITY;
			for (int e = 0; e < nout; e++) {
				int r = g->c->root[e];
				err_t before = g->E[r];
				double total;
				if (g->out_pass[e] != pass || (v > 0 && !g->posdep[r]))
					continue;    /* another pass's, or as at vertex 0 */
				/* where the last rounding is apart (added at the end),
				   all but it */
				if (last_rounding_apart(g, e, r) && !rounded_to_type(g, e))
					before.last = r;
				total = err_first_order(&before, g->nvars);
				if (rounded_to_type(g, e) && !g->posdep[r] && g->c->t.n[r].op != N_CONST) {    /* a constant is exact */
					/* the last rounding, to the output type */
					double mx = af_mag(&g->X[r], g->nvars), b = up_add(total, g->E[r].R);
					double y = in_rotation_block(g->c, e) || rotation_column(g, e) ? 1 : line_point_column(g, e) ? 2 : 0;
					if (y > 0 && mx >= y)
						/* |y| <= Y, a power of two: y~ below Y rounds
						   within half an ulp of [Y/2, Y), from Y to
						   Y + b within b */
						total = up_add(total, fmax(half_ulp(0.75 * y, g->p_out), fmin(b, half_ulp(1.5 * y, g->p_out))));
					else
						total = up_add(total, block_rounding(mx, b, g->p_out));
				}
				entry[e] = fmax(entry[e], total);
			}
		}
		if (!g->npos)    /* the second-order part: the one evaluation's */
			for (int e = 0; e < nout; e++)
				if (g->out_pass[e] == pass)
					g->second[e] = g->E[g->c->root[e]].R;
	}
	for (int e = 0; e < nout; e++) {
		int r = g->c->root[e];
		entry[e] = up_rounded(up_add(entry[e], g->second[e]) / eps);
		if (direction_column(g, e))
			entry[e] = up_rounded(entry[e] * direction_length(g, lo, hi));
		if (last_rounding_apart(g, e, r))
			entry[e] = up_add(entry[e], bound_last_rounding(entry[e], g->p_out));
		worst = fmax(worst, entry[e]);
	}
	return worst;
}

/* ---- branch and bound */

typedef struct {
	double lo[AF_MAX], hi[AF_MAX];
	double bound;
	double entry[FN_MAX_OUT];
} box_t;

typedef struct {
	box_t *b;
	int n, alloc;
} heap_t;    /* a max-heap on the bound */

static void heap_push(heap_t *h, const box_t *b)
{
	int i;
	if (h->n == h->alloc) {
		h->alloc = h->alloc ? 2 * h->alloc : 256;
		h->b = xrealloc(h->b, (size_t)h->alloc * sizeof *h->b);
	}
	for (i = h->n++; i > 0 && h->b[(i - 1) / 2].bound < b->bound; i = (i - 1) / 2)
		h->b[i] = h->b[(i - 1) / 2];
	h->b[i] = *b;
}

static box_t heap_pop(heap_t *h)
{
	box_t top = h->b[0], last = h->b[--h->n];
	int i = 0;
	for (;;) {
		int l = 2 * i + 1, r = l + 1, m = i;
		double mb = last.bound;
		if (l < h->n && h->b[l].bound > mb)
			m = l, mb = h->b[l].bound;
		if (r < h->n && h->b[r].bound > mb)
			m = r;
		if (m == i)
			break;
		h->b[i] = h->b[m];
		i = m;
	}
	if (h->n)
		h->b[i] = last;
	return top;
}

static int push_box(engine_t *g, heap_t *h, box_t *b, bound_t *res, const char **why)
{
	b->bound = box_bound(g, b->lo, b->hi, b->entry, why);
	res->boxes++;
	if (b->bound < 0)
		return 0;
	heap_push(h, b);
	return 1;
}

/* The bound at a box's centre: what the worst rounding errors cost there
   to first order, which the box's bound cannot be below. */
static double centre_value(engine_t *g, const box_t *b, const char **why)
{
	double p[AF_MAX], entry[FN_MAX_OUT];
	for (int k = 0; k < g->nvars; k++)
		p[k] = b->lo[k] + (b->hi[k] - b->lo[k]) / 2;
	return box_bound(g, p, p, entry, why);
}

/* The first boxes: the direction on each face of the cube [-1, 1]^3 (one
   component exactly -1 or 1, see setup), the others in [-1, 0] or [0, 1]
   (where the code has the symmetries of symmetry_setup, only the faces
   +1, and with the reflections only [0, 1]); each angle in one of 16
   pieces of [-pi, pi] (8 where there are more angles than one). */

static int first_boxes(engine_t *g, heap_t *h, bound_t *res, const char **why)
{
	int ndir = 0, dir[3], nangle = 0, angle[AF_MAX];
	long combos;
	for (int k = 0; k < g->nvars; k++) {
		if (g->kind[k] == VAR_DIRECTION)
			dir[ndir++] = k;
		else if (g->kind[k] == VAR_ANGLE)
			angle[nangle++] = k;
	}
	const int ANGLE_PIECES = nangle > 1 ? 8 : 16;
	combos = g->reflections ? 1 : 1L << (ndir ? ndir - 1 : 0);
	for (int k = 0; k < nangle; k++)
		combos *= ANGLE_PIECES;
	for (int f = 0; f < (ndir ? 2 * ndir : 1); f++)
		for (long m = 0; m < combos && !((g->reflections || g->mirror) && f % 2 == 0); m++) {    /* -1: an image's */
			box_t b;
			long rest = m;
			for (int k = 0; k < ndir; k++) {
				int j = dir[k];
				if (k == f / 2) {
					b.lo[j] = b.hi[j] = f % 2 ? 1 : -1;
				} else if (g->reflections) {
					b.lo[j] = 0, b.hi[j] = 1;
				} else {
					b.lo[j] = rest % 2 ? 0 : -1;
					b.hi[j] = b.lo[j] + 1;
					rest /= 2;
				}
			}
			if (g->unit) {
				b.lo[g->length] = g->lo[g->length];
				b.hi[g->length] = g->hi[g->length];
			}
			for (int k = 0; k < nangle; k++) {
				int j = angle[k], q = (int)(rest % ANGLE_PIECES);
				const double step = (g->hi[j] - g->lo[j]) / ANGLE_PIECES;
				rest /= ANGLE_PIECES;
				b.lo[j] = q == 0 ? g->lo[j] : g->lo[j] + q * step;
				b.hi[j] = q == ANGLE_PIECES - 1 ? g->hi[j] : g->lo[j] + (q + 1) * step;
			}
			if (!push_box(g, h, &b, res, why))
				return 0;
		}
	return 1;
}

int fn_bound_supported(const fn_ctx_t *c, const bound_opts_t *o, const char **why)
{
	engine_t g;
	int ok = setup(&g, c, o, why);
	release(&g);
	return ok;
}

void fn_bound(const fn_ctx_t *c, const bound_opts_t *o, bound_t *res)
{
	engine_t g;
	heap_t h = {0};
	const char *why = NULL;
	memset(res, 0, sizeof *res);
	double tolerance;
	long budget;
	if (!setup(&g, c, o, &why) || !first_boxes(&g, &h, res, &why))
		goto fail;
	/* where the outputs are double-words, each rounded once (not a fast
	   derivative's, whose plain outputs are not) */
	tolerance = g.dd && g.cast_out ? bound_dd_tolerance(o) : o->tolerance;
	budget = g.npos == 0 ? bound_no_position_budget(o) : (long)o->max_boxes;
	if (g.dd && g.cast_out)
		budget *= DD_BUDGET_FACTOR;    /* bound_dd_budget */
	{
		double work = 0;
		for (int pass = 0; pass < 2; pass++)
			for (int i = 0; i < g.nnodes; i++)
				work += !g.skip_pass[pass][i];
		work *= (double)(1L << g.npos) * g.nnoise;
		if ((double)budget * work > WORK_BUDGET)
			budget = (long)(WORK_BUDGET / work);
	}
	while (res->boxes < budget) {
		box_t top = heap_pop(&h), kid;
		int split = 0;
		double width = -1, cv = centre_value(&g, &top, &why), mid;
		if (cv < 0)
			goto fail;
		res->attained = fmax(res->attained, cv);
		if (top.bound <= res->attained * tolerance) {
			heap_push(&h, &top);
			break;
		}
		for (int k = 0; k < g.nvars; k++) {
			double w = (top.hi[k] - top.lo[k]) / (g.hi[k] - g.lo[k]);
			if (g.kind[k] == VAR_LENGTH)
				continue;    /* thin: what it changes is smooth and tiny */
			if (w > width)
				width = w, split = k;
		}
		if (width <= 0)    /* a point: nothing to split */
			break;
		mid = top.lo[split] + (top.hi[split] - top.lo[split]) / 2;
		kid = top;
		kid.hi[split] = mid;
		if (!push_box(&g, &h, &kid, res, &why))
			goto fail;
		kid = top;
		kid.lo[split] = mid;
		if (!push_box(&g, &h, &kid, res, &why))
			goto fail;
	}
	res->supported = 1;
	res->norm = h.b[0].bound;
	for (int i = 0; i < h.n; i++)
		for (int e = 0; e < c->nout; e++)
			res->entry[e] = fmax(res->entry[e], h.b[i].entry[e]);
	for (int e = 0; e < c->nout; e++)
		if (res->entry[e] == res->norm)
			res->worst = e;
	free(h.b);
	release(&g);
	return;
fail:
	res->supported = 0;
	res->why = why;
	free(h.b);
	release(&g);
}
