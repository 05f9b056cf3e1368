/* SPDX-License-Identifier: MIT */
/* gappa-dd -- the accurate style's double-word code in a Gappa script
   (gappa-dd.h).

   Each node's exact value is bounded in an interval over the box, and its
   computed one by how far it can be from it (e) and how large its lo part
   can be (l), as bound.c's dd_evaluate takes them: a helper reads its
   operands' magnitudes |hi| <= |X| + e + l and |lo| <= l.  Intervals are
   loose where the affine forms of bound.c are not, but a helper's own
   error is a few u^2 of its operands: a looser magnitude costs the bound
   nothing a ulp can see. */
#include "gappa-dd.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "affine.h"
#include "dd.h"
#include "deg-bound.h"
#include "tree.h"
#include "util.h"

typedef struct {
	double lo, hi;    /* the exact value */
	double e, l;      /* the computed value's error, its lo part */
} mag_t;

static double down(double x)
{
	return nextafter(x, -INFINITY);
}

static double upward(double x)
{
	return nextafter(x, INFINITY);
}

static double mag(const mag_t *a)
{
	return fmax(fabs(a->lo), fabs(a->hi));
}

/* the least |x| over the interval: 0 if it holds 0 */
static double mig(const mag_t *a)
{
	return a->lo > 0 ? a->lo : a->hi < 0 ? -a->hi : 0;
}

static ddmag_t operand(const mag_t *a)
{
	return (ddmag_t){up_add(up_add(mag(a), a->e), a->l), a->l};
}

/* the least |hi| and |hi + lo| of a divisor's computed value, or 0 */
static double operand_min(const mag_t *a)
{
	double m = mig(a) - a->e - a->l;
	return m > 0 ? down(m * (1 - 0x1p-50)) : 0;
}

static void iv_mul(mag_t *r, const mag_t *a, const mag_t *b, int square)
{
	double p[4] = {a->lo * b->lo, a->lo * b->hi, a->hi * b->lo, a->hi * b->hi};
	r->lo = r->hi = p[0];
	for (int k = 1; k < 4; k++)
		r->lo = fmin(r->lo, p[k]), r->hi = fmax(r->hi, p[k]);
	if (square)
		r->lo = fmax(r->lo, a->lo > 0 || a->hi < 0 ? mig(a) * mig(a) : 0);
	r->lo = down(r->lo), r->hi = upward(r->hi);
}

/* the quotient's interval, b away from 0 */
static void iv_div(mag_t *r, const mag_t *a, const mag_t *b)
{
	double q[4] = {a->lo / b->lo, a->lo / b->hi, a->hi / b->lo, a->hi / b->hi};
	r->lo = r->hi = q[0];
	for (int k = 1; k < 4; k++)
		r->lo = fmin(r->lo, q[k]), r->hi = fmax(r->hi, q[k]);
	r->lo = down(r->lo), r->hi = upward(r->hi);
}

/* The degrees' or the radians' sine and cosine helpers: their error and
   their lo parts. */
static int trig_of(const fn_ctx_t *c, const node_t *n, double *err, double *lo, const char **why)
{
	const prec_t *eval = prec_eval(c->prec, c->style);
	deg_bound_t deg;
	int sc = strcmp(n->text, "sind") == 0 || strcmp(n->text, "cosd") == 0;
	if (strcmp(n->text, "sin") == 0 || strcmp(n->text, "cos") == 0)
		return dd_kernel_bound(eval->bits, err, lo, why);
	if (!tree_is_degree_pair(n->text) && !sc) {
		*why = "a call the double-word script does not model";
		return 0;
	}
	if (!deg_bound_printed(eval->bits, 0, 1, eval->double_word, &deg, why))
		return 0;
	*err = sc ? deg.sc : n->text[0] == 's' ? deg.s : deg.v;
	*lo = sc ? deg.sc_lo : deg.lo;
	return 1;
}

int gappa_dd_applies(const fn_ctx_t *c)
{
	return fn_double_word(c->fn, c->style, c->prec);
}

/* Which nodes are double-words, which are rounded (as bound.c's setup). */
static int classify(gappa_dd_t *m, const fn_ctx_t *c, const char **why)
{
	const tree_t *t = &c->t;
	int ok = 1;
	for (int i = 0; i < t->count && ok; i++) {
		m->dd[i] = tree_dd_node(t, i);
		if (!m->dd[i] && t->n[i].op != N_SCALE && tree_reads(t, i, m->dd)) {
			*why = "a plain operation on a double-word value";
			ok = 0;
		}
	}
	/* each output, a double-word, rounded once (a batch's in its loop) */
	for (int e = 0; e < c->nout; e++)
		if (m->dd[c->root[e]])
			m->rounded[c->root[e]] = 1;
	return ok;
}

/* Node i = sqrt(a^2 + b^2), a and b exact, as bound.c's dd_sqrt_squares
   takes it: within ddb_sqrt_squares's error relative to the exact value,
   where that is below the error bounded from the argument's magnitudes
   (than), which holds only away from 0 (T_z's r).  0 where it is not
   one, or that is not below. */
static int sqrt_squares(gappa_dd_t *m, const fn_ctx_t *c, int i, mag_t *x, double than)
{
	const node_t *n = &c->t.n[i];
	const mag_t *arg = &x[n->a];
	int a, b;
	double rel, lo_rel, hi;
	if (!tree_sum_of_squares(&c->t, n->a, &a, &b) || m->dd[a] || m->dd[b])
		return 0;
	rel = ddb_sqrt_squares(prec_eval(c->prec, c->style)->bits, &lo_rel);
	hi = upward(upward(sqrt(arg->hi)));
	if (!(up_mul(rel, hi) < than))
		return 0;
	x[i] = (mag_t){arg->lo > 0 ? down(down(sqrt(arg->lo))) : 0, hi, up_mul(rel, hi), up_mul(lo_rel, hi)};
	m->own[i] = rel;
	m->relative[i] = 1;
	return 1;
}

/* Node i, a double-word: its interval, error and lo part, and its own
   error, from its operands' (x[]). */
static int evaluate(gappa_dd_t *m, const fn_ctx_t *c, int i, mag_t *x, const char **why)
{
	const node_t *n = &c->t.n[i];
	const int p = prec_eval(c->prec, c->style)->bits;
	mag_t *r = &x[i], *a = n->a >= 0 ? &x[n->a] : NULL, *b = n->b >= 0 ? &x[n->b] : NULL;
	double own = 0, bmin;
	int scaled;
	switch (n->op) {
	case N_NEG:
		*r = (mag_t){-a->hi, -a->lo, a->e, a->l};
		break;
	case N_ADD: case N_SUB:
		if (tree_direction_difference(&c->t, i) >= 0)
			break;    /* a two-sum, exact: an input of the script */
		r->lo = down(n->op == N_ADD ? a->lo + b->lo : a->lo - b->hi);
		r->hi = upward(n->op == N_ADD ? a->hi + b->hi : a->hi - b->lo);
		own = ddb_add(operand(a), operand(b), p, &r->l);
		if (!m->dd[n->a] && !m->dd[n->b])
			own = 0;    /* a two-sum of plain values: exact */
		r->e = up_add(up_add(a->e, b->e), own);
		break;
	case N_MUL:
		scaled = c->t.n[n->a].op == N_SCALE || c->t.n[n->b].op == N_SCALE;
		if (scaled) {
			*r = c->t.n[n->a].op == N_SCALE ? *b : *a;    /* the scale taken as 1 */
			break;
		}
		iv_mul(r, a, b, n->a == n->b);
		own = ddb_mul(operand(a), operand(b), p, &r->l);
		/* a two-product of plain values, or a product by a power of two
		   part by part: exact (no underflow) */
		if ((!m->dd[n->a] && !m->dd[n->b]) || tree_is_power_of_two(&c->t.n[n->a]) || tree_is_power_of_two(&c->t.n[n->b]))
			own = 0;
		r->e = up_add(up_add(up_mul(mag(a), b->e), up_mul(mag(b), a->e)), up_add(up_mul(a->e, b->e), own));
		break;
	case N_DIV:
		if (c->t.n[n->b].op == N_SCALE) {
			*r = *a;
			break;
		}
		bmin = mig(b) - b->e;
		if (!(bmin > 0) || !(operand_min(b) > 0)) {
			*why = "a double-word divisor not away from zero on the box";
			return 0;
		}
		iv_div(r, a, b);
		own = ddb_div(operand(a), operand(b), operand_min(b), p, &r->l);
		/* a~/b~ - A/B = ((a~ - A) - (A/B)(b~ - B))/b~ */
		r->e = up_add(upward(up_add(a->e, up_mul(mag(r), b->e)) / down(bmin)), own);
		break;
	case N_CALL:
		if (strcmp(n->text, "sqrt") == 0) {
			double amin = mig(a), slo;
			int away = a->lo > 0 && operand_min(a) > 0 && amin > a->e;
			if (away) {
				r->lo = down(down(sqrt(a->lo)));
				r->hi = upward(upward(sqrt(a->hi)));
				own = ddb_sqrt(operand(a), operand_min(a), p, &r->l);
				/* sqrt(a~) - sqrt(A) = (a~ - A)/(sqrt(a~) + sqrt(A)) */
				slo = down(down(sqrt(amin))) + down(down(sqrt(down(amin - a->e))));
				r->e = up_add(upward(a->e / down(slo)), own);
			}
			if (sqrt_squares(m, c, i, x, away ? r->e : INFINITY))
				return 1;
			if (!away) {
				*why = "a double-word square root's argument not away from zero on the box";
				return 0;
			}
			break;
		}
		if (!trig_of(c, n, &own, &r->l, why))
			return 0;
		r->lo = strcmp(n->text, "vers_deg") == 0 ? 0 : -1;
		r->hi = strcmp(n->text, "vers_deg") == 0 ? 2 : 1;
		r->e = own;
		break;
	default:
		*why = "an operation the double-word script does not model";
		return 0;
	}
	if (!isfinite(own) || !isfinite(r->e) || !isfinite(r->l)) {
		*why = "a double-word value without a bound on the box";
		return 0;
	}
	m->own[i] = own;
	return 1;
}

/* A plain node a double-word may read, exact (a constant, a scale, a
   product by a power of two of exact values): its interval; 0 if it is
   not one. */
static int plain_exact(const tree_t *t, int i, mag_t *x, const unsigned char *known)
{
	const node_t *n = &t->n[i];
	double v;
	switch (n->op) {
	case N_PARAM:
		return known[i];
	case N_CONST:
		v = mpq_get_d(n->q);
		x[i] = (mag_t){down(v), upward(v), 0, 0};
		return 1;
	case N_SCALE:
		x[i] = (mag_t){1, 1, 0, 0};    /* taken as 1, as the script does */
		return 1;
	case N_NEG:
		x[i] = (mag_t){-x[n->a].hi, -x[n->a].lo, 0, 0};
		return known[n->a];
	case N_MUL:
		if (!known[n->a] || !known[n->b] || !(tree_is_power_of_two(&t->n[n->a]) || tree_is_power_of_two(&t->n[n->b])))
			return 0;
		iv_mul(&x[i], &x[n->a], &x[n->b], 0);
		return 1;
	default:
		return 0;
	}
}

int gappa_dd_init(gappa_dd_t *m, const fn_ctx_t *c, const double *lo, const double *hi, int lm1, double delta,
		  const char **why)
{
	const tree_t *t = &c->t;
	const int p = prec_eval(c->prec, c->style)->bits;
	mag_t *x;
	unsigned char *known;
	int ok = 1;
	memset(m, 0, sizeof *m);
	if (!gappa_dd_applies(c))
		return 1;
	m->on = 1;
	m->dd = xcalloc((size_t)t->count, 1);
	m->rounded = xcalloc((size_t)t->count, 1);
	m->own = xcalloc((size_t)t->count, sizeof *m->own);
	m->relative = xcalloc((size_t)t->count, 1);
	if (!classify(m, c, why))
		return 0;
	x = xcalloc((size_t)t->count, sizeof *x);
	known = xcalloc((size_t)t->count, 1);
	for (int i = 0; i < t->count && ok; i++) {
		const node_t *n = &t->n[i];
		int ops[3] = {n->a, n->b, n->c};
		for (int k = 0; k < 3 && m->dd[i] && tree_direction_difference(t, i) < 0; k++)
			if (ops[k] >= 0 && !known[ops[k]] && !tree_is_trig(n)) {
				*why = "a double-word node of an operand the script does not bound";
				ok = 0;
			}
		if (!ok)
			break;
		known[i] = 1;
		if (n->op == N_PARAM || tree_direction_difference(t, i) >= 0) {
			known[i] = !isnan(lo[i]);
			x[i] = (mag_t){lo[i], hi[i], 0, 0};
			if (n->op != N_PARAM)    /* the two-sum's lo part */
				x[i].l = up_mul(ldexp(1.0, -p), up_mul(1 + 0x1p-50, mag(&x[i])));
		}
		if (m->dd[i])
			ok = evaluate(m, c, i, x, why);
		else if (!plain_exact(t, i, x, known))
			known[i] = 0;
		if (i == lm1) {
			/* the contract: the exact |d|^2 - 1 in [-delta, delta] */
			x[i].lo = fmax(x[i].lo, -delta);
			x[i].hi = fmin(x[i].hi, delta);
		}
	}
	free(known);
	free(x);
	return ok;
}

void gappa_dd_clear(gappa_dd_t *m)
{
	free(m->dd);
	free(m->rounded);
	free(m->own);
	free(m->relative);
	memset(m, 0, sizeof *m);
}
