/* SPDX-License-Identifier: MIT */
/* axisrot-audit -- every matrix and point function of axisrot, in every
   precision and both styles, and the peers users would pick instead,
   against the MPFR reference of the article's seven steps, over named
   input domains: componentwise and normwise errors in ulps, orthogonality
   and determinant defects, drift of points on the axis, each maximum with
   its worst input.  Deterministic: sample i of a domain depends on the seed,
   the domain and i alone, so threads and shards give the same report.

   usage: axisrot-audit [--samples N] [--seed S] [--domain NAME] [--threads T]
                        [--shard I/N --state FILE] [--markdown FILE]
          axisrot-audit merge --markdown FILE [--corpus FILE] STATE...
          axisrot-audit replay --domain NAME --seed S --sample I [--corpus FILE]
          axisrot-audit search [--seed S] [--starts N] [--steps N] [--from FILE] -o FILE
          axisrot-audit sweep [--type double|float|long-double]  (data for plots) */
#define _POSIX_C_SOURCE 200809L
#include <float.h>
#include <math.h>
#include <pthread.h>
#include <stdatomic.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include "measure.h"
#include "reference.h"
#include "search.h"
#include "subjects.h"
#include "ulp.h"

/* ----------------------------------------------------------- the domains */

static uint64_t next(rng_t *r)
{
	uint64_t z = (r->s += 0x9e3779b97f4a7c15u);
	z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9u;
	z = (z ^ (z >> 27)) * 0x94d049bb133111ebu;
	return z ^ (z >> 31);
}

static long double unit01(rng_t *r)
{
	return (long double)(next(r) >> 11) / 9007199254740992.0L;
}

static long double gauss(rng_t *r)
{
	long double a = unit01(r), b = unit01(r);
	if (a < 1e-300L)
		a = 1e-300L;
	return sqrtl(-2 * logl(a)) * cosl(6.283185307179586476925L * b);
}

static long double logu(rng_t *r, long double lo, long double hi)
{
	return expl(logl(lo) + (logl(hi) - logl(lo)) * unit01(r));
}

static long double sign(rng_t *r)
{
	return next(r) & 1 ? 1 : -1;
}

static void direction(rng_t *r, long double d[3], int near_axis)
{
	long double n = 0;
	int axis = (int)(next(r) % 3);
	for (int k = 0; k < 3; k++) {
		d[k] = gauss(r);
		if (near_axis && k != axis)
			d[k] *= logu(r, 1e-12L, 1e-3L);
		n += d[k] * d[k];
	}
	for (int k = 0; k < 3; k++)
		d[k] /= sqrtl(n);
}

#define PI_L 3.141592653589793238462643383279502884L

typedef struct {
	const char *name, *what;
	int subnormal;    /* results in the subnormal range: bounded on their own */
	int corpus;       /* the samples are the corpus's rows (--corpus), all of them */
} domain_t;

static const domain_t domains[] = {
	{"uniform", "directions uniform over the sphere, |theta| < pi, line point and point within 10 of the origin", 0, 0},
	{"near-axis", "directions within 1e-12 to 1e-3 of a coordinate axis", 0, 0},
	{"small-angle", "|theta| log-uniform in [1e-12, 1e-3]", 0, 0},
	{"near-pi", "theta within 1e-12 to 1e-3 of +-pi or +-2 pi", 0, 0},
	{"large-angle", "|theta| log-uniform in [1, 1e6]", 0, 0},
	{"far-line", "line points 1e8 from the origin, points within 1 of them", 0, 0},
	{"length", "direction lengths log-uniform in [1e-150, 1e150]", 0, 0},
	{"near-line", "points within 1e-9 to 1e-3 of the line", 0, 0},
	{"subnormal-direction", "direction lengths 2^k, k uniform in [-1074, -1000] (subnormal in double)", 0, 0},
	{"full-length", "direction lengths 2^k, k uniform over [-1074, 1020]", 0, 0},
	{"mixed-components", "direction components of exponents uniform in [-500, 500] each", 0, 0},
	{"huge-angle", "|theta| = m 2^k, k uniform in [21, 1023]: Payne and Hanek's reduction", 0, 0},
	{"tiny-positions", "line points and points 2^k, k uniform in [-1070, -1000] (near and in double's subnormal range)", 1, 0},
	{"searched", "the inputs `axisrot-audit search` climbed to (docs/worst-inputs.tsv, `--corpus`): the worst it found for each function, type and style, every one measured on every function", 0, 1},
};
#define NDOMAINS (int)(sizeof domains / sizeof domains[0])

static int domain_lookup(const char *name)
{
	for (int k = 0; k < NDOMAINS; k++)
		if (!strcmp(domains[k].name, name))
			return k;
	return -1;
}

/* the rows of --corpus, the samples of its domain */
static sample_t *corpus;
static long ncorpus;
static const char *corpus_path;

/* How many samples domain k has in a run of `samples` each. */
static long domain_samples(int k, long samples)
{
	return domains[k].corpus ? ncorpus : samples;
}

/* Sample i of domain k: a function of (seed, k, i) alone, or the corpus's
   row i. */
static void draw(sample_t *s, uint64_t seed, int k, long i)
{
	if (domains[k].corpus) {
		*s = corpus[i];
		return;
	}
	rng_t r = {seed * 0x9e3779b97f4a7c15u + (uint64_t)k * 0xd1b54a32d192ed03u + (uint64_t)i * 0x8cb92ba72f3d8dd7u};
	long double d[3], len = 1;
	const char *n = domains[k].name;
	direction(&r, d, !strcmp(n, "near-axis"));
	if (!strcmp(n, "length"))
		len = logu(&r, 1e-150L, 1e150L);
	else if (!strcmp(n, "subnormal-direction"))
		len = ldexpl(1, -1074 + (int)(next(&r) % 75));
	else if (!strcmp(n, "full-length"))
		len = ldexpl(1, -1074 + (int)(next(&r) % 2095));
	s->u = d[0] * len, s->v = d[1] * len, s->w = d[2] * len;
	if (!strcmp(n, "mixed-components")) {
		s->u = ldexpl(d[0], -500 + (int)(next(&r) % 1001));
		s->v = ldexpl(d[1], -500 + (int)(next(&r) % 1001));
		s->w = ldexpl(d[2], -500 + (int)(next(&r) % 1001));
	}
	s->a = (unit01(&r) * 2 - 1) * 10, s->b = (unit01(&r) * 2 - 1) * 10, s->c = (unit01(&r) * 2 - 1) * 10;
	if (!strcmp(n, "far-line")) {
		long double e[3];
		direction(&r, e, 0);
		s->a = e[0] * 1e8L, s->b = e[1] * 1e8L, s->c = e[2] * 1e8L;
	}
	s->x = s->a + gauss(&r) * (strcmp(n, "far-line") ? 10 : 1);
	s->y = s->b + gauss(&r) * (strcmp(n, "far-line") ? 10 : 1);
	s->z = s->c + gauss(&r) * (strcmp(n, "far-line") ? 10 : 1);
	if (!strcmp(n, "tiny-positions")) {
		long double sc = ldexpl(1, -1070 + (int)(next(&r) % 71));
		s->a *= sc / 10, s->b *= sc / 10, s->c *= sc / 10;
		s->x = s->a + gauss(&r) * sc, s->y = s->b + gauss(&r) * sc, s->z = s->c + gauss(&r) * sc;
	}
	if (!strcmp(n, "near-line")) {
		/* on the line, then a small step across */
		long double t = gauss(&r) * 10, e = logu(&r, 1e-9L, 1e-3L);
		s->x = s->a + t * d[0] + e * gauss(&r);
		s->y = s->b + t * d[1] + e * gauss(&r);
		s->z = s->c + t * d[2] + e * gauss(&r);
	}
	s->theta = (unit01(&r) * 2 - 1) * PI_L;
	if (!strcmp(n, "small-angle"))
		s->theta = sign(&r) * logu(&r, 1e-12L, 1e-3L);
	else if (!strcmp(n, "near-pi"))
		s->theta = sign(&r) * ((next(&r) & 1 ? PI_L : 2 * PI_L) + sign(&r) * logu(&r, 1e-12L, 1e-3L));
	else if (!strcmp(n, "large-angle"))
		s->theta = sign(&r) * logu(&r, 1, 1e6L);
	else if (!strcmp(n, "huge-angle"))
		s->theta = sign(&r) * ldexpl(1 + unit01(&r), 21 + (int)(next(&r) % 1003));
}

/* ------------------------------------------------------------ the metrics */

/* M_HELD: the normwise error the proved bounds are held to, M_NORM's but
   for what lies outside their assumption of no underflow while the results
   are normal (jacobian_norm) */
enum { M_NORM, M_COMP, M_ORTH, M_DET, M_DRIFT, M_SHARE, M_HELD, NMETRICS };

/* the 99.9th percentile of comp: 1/16 ulp up to 16, then 1/8 of a binade */
#define NBINS 1024

typedef struct {
	long double max[NMETRICS];
	long worst[NMETRICS];   /* the sample of the maximum; the first on ties */
	long count;             /* samples, and of them measured */
	long measured;
	unsigned long bins[NBINS];
} acc_t;

static int bin_of(long double v)
{
	int b;
	if (!(v >= 0))
		return NBINS - 1;
	if (v < 16)
		return (int)(v * 16);
	if (!(v < 0x1p60L))    /* the last bin, infinity included */
		return NBINS - 1;
	b = 256 + (int)(log2l(v / 16) * 8);
	return b < NBINS ? b : NBINS - 1;
}

static long double bin_top(int b)
{
	return b < 256 ? (b + 1) / 16.0L : 16 * exp2l((b - 256 + 1) / 8.0L);
}

/* Keep the maximum and the first sample that reached it. */
static void note(acc_t *a, int m, long double v, long sample)
{
	if (isnan(v))
		v = INFINITY;
	if (a->worst[m] < 0 || v > a->max[m] || (v == a->max[m] && sample < a->worst[m])) {
		a->max[m] = v;
		a->worst[m] = sample;
	}
}

static long double eps_of(int prec)
{
	return prec == 0 ? DBL_EPSILON : prec == 1 ? FLT_EPSILON : LDBL_EPSILON;
}

static long double tiny_of(int prec)
{
	return prec == 0 ? DBL_TRUE_MIN : prec == 1 ? FLT_TRUE_MIN : LDBL_TRUE_MIN;
}

static int bits_of(int prec)
{
	return prec == 0 ? 53 : prec == 1 ? 24 : 64;
}

static void evaluate_reference(const subject_t *sj, const sample_t *in, long double a, long double b,
			       long double c, long double out[SUBJECT_OUT], long double eps, long double tiny,
			       long double values[NMETRICS], long double *comp_entries, int *ncomp);

/* The normwise error of a point against want + tail: in ulps of the
   largest magnitude among the point, the line point and the result. */
static long double point_norm(const sample_t *in, long double a, long double b, long double c,
			      const long double out[SUBJECT_OUT], const long double want[3],
			      const long double tail[3], long double eps)
{
	long double scale = fmaxl(fmaxl(fmaxl(fabsl(in->x), fabsl(in->y)), fabsl(in->z)),
				  fmaxl(fmaxl(fabsl(a), fabsl(b)), fabsl(c))), worst = 0;
	for (int i = 0; i < 3; i++)
		scale = fmaxl(scale, fabsl(want[i]));
	for (int i = 0; i < 3; i++)
		worst = fmaxl(worst, ulps_of_tail(out[i], want[i], tail[i], scale, eps));
	return worst;
}

/* The normwise error of an n x n matrix (n = 4 or 3, row-major in out)
   against want + tail: in ulps of 1 in the 3x3 block, of max(|P1|,
   |entry|) in the translation. */
static long double matrix_norm(int n, long double p1, const long double out[SUBJECT_OUT], ldmat_t want,
			       ldmat_t tail, long double eps)
{
	long double worst = 0;
	for (int i = 0; i < n; i++)
		for (int j = 0; j < n; j++) {
			long double s = j == 3 && i < 3 ? fmaxl(p1, fabsl(want[i][j])) : 1;
			worst = fmaxl(worst, ulps_of_tail(out[i * 4 + j], want[i][j], tail[i][j], s, eps));
		}
	return worst;
}

/* The n columns of a Jacobian subject's J, as indices of q = x, y, z, a,
   b, c, u, v, w, theta (the axis function's: x, y, z, u, v, w, theta). */
static const int *jacobian_columns(const subject_t *sj, int *n)
{
	static const int line_cols[10] = {0, 1, 2, 3, 4, 5, 6, 7, 8, 9}, axis_cols[7] = {0, 1, 2, 6, 7, 8, 9};
	*n = sj->line ? 10 : 7;
	return sj->line ? line_cols : axis_cols;
}

/* A point and its Jacobian: the normwise error of each column of J, in
   ulps of its largest entry or, if larger, of the column's unit: 1 for x,
   y, z and P1 (their columns are entries of R and I - R), the problem's
   scale s for theta (a length), s / |u,v,w| for the direction (a length
   over a length).  The largest is the norm; no componentwise figure.  The
   point is the point function's, bit for bit (tests/t-jacobian.c), and is
   audited as that function.  Against the point pe and J = Je + Jt.  *held
   (if not NULL) gets the norm without the direction's columns whose unit
   is below 2^(2p) times the least normal of the type the code evaluates
   in (2^-916 in double, float's included): there the double-word's lo
   parts, and a plain product's error, are subnormal, outside the proved
   bounds' assumption, though the results are normal. */
static long double jacobian_norm(const subject_t *sj, const sample_t *in, long double a, long double b, long double c,
				 const long double out[SUBJECT_OUT], const long double pe[3], long double Je[3][10],
				 long double Jt[3][10], long double eps, long double *held)
{
	int n;
	const int *from = jacobian_columns(sj, &n);
	const long double floor = sj->prec == 2 ? LDBL_MIN * 0x1p128L : DBL_MIN * 0x1p106L;
	long double worst = 0, kept = 0;
	long double dlen = sqrtl(in->u * in->u + in->v * in->v + in->w * in->w);
	long double s = fmaxl(fmaxl(fabsl(in->x), fabsl(in->y)), fmaxl(fabsl(in->z), fmaxl(fmaxl(fabsl(a), fabsl(b)), fabsl(c))));
	for (int i = 0; i < 3; i++)
		s = fmaxl(s, fabsl(pe[i]));
	for (int k = 0; k < n; k++) {
		int q = from[k];
		long double unit = q < 6 ? 1 : q == 9 ? s : s / dlen;
		for (int i = 0; i < 3; i++)
			unit = fmaxl(unit, fabsl(Je[i][q]));
		for (int i = 0; i < 3; i++) {
			long double e = ulps_of_tail(out[3 + i * n + k], Je[i][q], Jt[i][q], unit, eps);
			worst = fmaxl(worst, e);
			if (!(q >= 6 && q < 9 && unit < floor))
				kept = fmaxl(kept, e);
		}
	}
	if (held)
		*held = kept;
	return worst;
}

static void jacobian_errors(const subject_t *sj, const sample_t *in, long double a, long double b, long double c,
			    const long double out[SUBJECT_OUT], long double eps, long double values[NMETRICS])
{
	long double pe[3], pt[3], Je[3][10], Jt[3][10];
	ref_point_jacobian(pe, pt, Je, Jt, in->x, in->y, in->z, a, b, c, in->u, in->v, in->w, in->theta);
	values[M_NORM] = jacobian_norm(sj, in, a, b, c, out, pe, Je, Jt, eps, &values[M_HELD]);
}

/* dM/dtheta of the 4x4 matrix about a line: normwise as the matrix (1 in
   the 3x3 block, max(|P1|, |entry|) in the translation), its last row
   exactly zero; against me + mt. */
static long double dtheta_norm(long double p1, const long double out[SUBJECT_OUT], ldmat_t me, ldmat_t mt,
			       long double eps)
{
	long double worst = matrix_norm(3, p1, out, me, mt, eps);
	for (int i = 0; i < 3; i++) {
		long double sc = fmaxl(p1, fabsl(me[i][3]));
		worst = fmaxl(worst, ulps_of_tail(out[i * 4 + 3], me[i][3], mt[i][3], sc, eps));
	}
	for (int j = 0; j < 4; j++)
		worst = fmaxl(worst, out[12 + j] == 0 ? 0 : INFINITY);
	return worst;
}

static void dtheta_errors(const sample_t *in, long double a, long double b, long double c,
			  const long double out[SUBJECT_OUT], long double eps, long double values[NMETRICS])
{
	ldmat_t me, mt;
	ref_line_dtheta(me, mt, a, b, c, in->u, in->v, in->w, in->theta);
	values[M_NORM] = dtheta_norm(fmaxl(fmaxl(fabsl(a), fabsl(b)), fabsl(c)), out, me, mt, eps);
}

/* The errors of one subject on one sample; values[] gets each metric (-1:
   not measured). */
static void evaluate(const subject_t *sj, const sample_t *in, long double values[NMETRICS],
		     long double *comp_entries, int *ncomp)
{
	long double out[SUBJECT_OUT], eps = eps_of(sj->prec), tiny = tiny_of(sj->prec);
	sample_t seen;
	long double a, b, c;
	for (int m = 0; m < NMETRICS; m++)
		values[m] = -1;
	*ncomp = 0;
	switch (sj->run(out, in, &seen)) {
	case 0:
		break;
	case -1:
		return;   /* not representable in the subject's type: not measured */
	case 3:
		return;   /* AXISROT_ERANGE: outside the paper style's documented range */
	default:
		values[M_NORM] = values[M_HELD] = INFINITY;   /* a status on a valid input */
		return;
	}
	a = sj->line ? seen.a : 0, b = sj->line ? seen.b : 0, c = sj->line ? seen.c : 0;
	ref_angles_in_degrees(sj->degrees);
	evaluate_reference(sj, &seen, a, b, c, out, eps, tiny, values, comp_entries, ncomp);
	ref_angles_in_degrees(0);
	if (values[M_HELD] < 0)
		values[M_HELD] = values[M_NORM];
}

/* The metrics of one sample against the reference (in the subject's
   angle unit). */
static void evaluate_reference(const subject_t *sj, const sample_t *in, long double a, long double b,
			       long double c, long double out[SUBJECT_OUT], long double eps, long double tiny,
			       long double values[NMETRICS], long double *comp_entries, int *ncomp)
{
	const sample_t seen = *in;
	ldmat_t re, rt, rr;
	if (sj->kind == OUT_JACOBIAN) {
		jacobian_errors(sj, &seen, a, b, c, out, eps, values);
		return;
	}
	if (sj->kind == OUT_POINT) {
		long double pe[3], pt[3], pr[3];
		ref_point_tail(pe, pt, pr, bits_of(sj->prec), seen.x, seen.y, seen.z, a, b, c, seen.u, seen.v, seen.w,
			       seen.theta);
		values[M_NORM] = point_norm(&seen, a, b, c, out, pe, pt, eps);
		for (int i = 0; i < 3; i++)
			comp_entries[(*ncomp)++] = ulps_comp(out[i], pr[i], eps, tiny);
		return;
	}
	if (sj->kind == OUT_DTHETA) {
		dtheta_errors(&seen, a, b, c, out, eps, values);
		return;
	}
	ref_line_tail(re, rt, rr, bits_of(sj->prec), a, b, c, seen.u, seen.v, seen.w, seen.theta);
	{
		long double p1 = fmaxl(fmaxl(fabsl(a), fabsl(b)), fabsl(c));
		int n = sj->kind == OUT_MATRIX4 ? 4 : 3;
		ldmat_t g;
		for (int i = 0; i < 4; i++)
			for (int j = 0; j < 4; j++)
				g[i][j] = out[i * 4 + j];
		values[M_NORM] = matrix_norm(n, p1, out, re, rt, eps);
		for (int i = 0; i < n; i++)
			for (int j = 0; j < n; j++)
				comp_entries[(*ncomp)++] = ulps_comp(g[i][j], rr[i][j], eps, tiny);
		values[M_ORTH] = mp_orth_defect(g) / eps;
		values[M_DET] = mp_det_defect(g) / eps;
		/* drift of a point of the axis: P1 + t <u,v,w>, t = 10 */
		{
			long double q[3] = {a + 10 * seen.u, b + 10 * seen.v, c + 10 * seen.w}, got[3];
			long double sc = fmaxl(fmaxl(fabsl(q[0]), fabsl(q[1])), fmaxl(fabsl(q[2]), p1));
			mp_apply(got, g, n, q[0], q[1], q[2]);
			values[M_DRIFT] = 0;
			for (int i = 0; i < 3; i++)
				values[M_DRIFT] = fmaxl(values[M_DRIFT], ulps_of(got[i], q[i], sc, eps));
		}
		if (sj->unit) {
			/* the error of trusting the direction to be unit: the exact unit
			   formula at the direction as the function saw it, against the
			   rotation about it normalized exactly */
			ldmat_t f;
			long double share = 0;
			ref_unit_formula(f, seen.u, seen.v, seen.w, seen.theta);
			for (int i = 0; i < 3; i++)
				for (int j = 0; j < 3; j++)
					share = fmaxl(share, ulps_of(f[i][j], re[i][j], 1, eps));
			values[M_SHARE] = share;
		}
	}
}

/* ------------------------------------------- for the search (measure.h) */

long double audit_norm(const subject_t *sj, const sample_t *in)
{
	long double values[NMETRICS], comp[SUBJECT_OUT];
	int n;
	evaluate(sj, in, values, comp, &n);
	return values[M_NORM];
}

long double audit_norm_against(const subject_t *sj, const subject_t *ref, const sample_t *in)
{
	long double out[SUBJECT_OUT], want[SUBJECT_OUT], eps = eps_of(sj->prec);
	sample_t seen, seen_ref;
	long double a, b, c;
	switch (sj->run(out, in, &seen)) {
	case 0:
		break;
	case -1:
	case 3:
		return -1;
	default:
		return INFINITY;
	}
	if (ref->run(want, &seen, &seen_ref) != 0)
		return -1;
	a = sj->line ? seen.a : 0, b = sj->line ? seen.b : 0, c = sj->line ? seen.c : 0;
	if (sj->kind == OUT_POINT) {
		static const long double none[3];
		return point_norm(&seen, a, b, c, out, want, none, eps);
	}
	if (sj->kind == OUT_JACOBIAN) {
		/* want: p, then J row by row in sj's columns */
		int n;
		const int *from = jacobian_columns(sj, &n);
		long double J[3][10] = {{0}}, none[3][10] = {{0}};
		for (int i = 0; i < 3; i++)
			for (int k = 0; k < n; k++)
				J[i][from[k]] = want[3 + i * n + k];
		return jacobian_norm(sj, &seen, a, b, c, out, want, J, none, eps, NULL);
	}
	{
		ldmat_t w, none = {{0}};
		long double p1 = fmaxl(fmaxl(fabsl(a), fabsl(b)), fabsl(c));
		for (int i = 0; i < 16; i++)
			w[i / 4][i % 4] = want[i];
		if (sj->kind == OUT_DTHETA)
			return dtheta_norm(p1, out, w, none, eps);
		return matrix_norm(sj->kind == OUT_MATRIX4 ? 4 : 3, p1, out, w, none, eps);
	}
}

const subject_t *audit_wider(const subject_t *sj)
{
	int prec = sj->prec == 1 ? 0 : sj->prec == 0 ? 2 : -1;
	if (prec < 0 || sj->degrees)
		return NULL;
	/* the same rotation: a batch's is its point function's, the line
	   through two points' the line matrix's at its direction as seen */
	for (int t = 0; t < nsubjects; t++) {
		const subject_t *r = &subjects[t];
		if (r->prec == prec && !strcmp(r->style, "accurate") && r->kind == sj->kind && r->line == sj->line
		    && r->unit == sj->unit && !r->degrees && !strstr(r->name, "points") && !strstr(r->name, "two_point"))
			return r;
	}
	return NULL;
}

uint64_t audit_next(rng_t *r)
{
	return next(r);
}

int audit_ndomains(void)
{
	return NDOMAINS;
}

int audit_domain_starts(int k)
{
	return !domains[k].subnormal && !domains[k].corpus;
}

void audit_draw(sample_t *s, uint64_t seed, int k, long i)
{
	draw(s, seed, k, i);
}

/* ------------------------------------------------------------- the run */

typedef struct {
	uint64_t seed;
	int domain;          /* -1: all */
	long samples;
	int shard, nshards;
	int thread, nthreads;
	acc_t *acc;          /* [NDOMAINS][nsubjects] */
	atomic_long *done;   /* samples finished, over all threads */
	atomic_int *running;
} job_t;

static acc_t *acc_new(void)
{
	acc_t *a = calloc((size_t)NDOMAINS * (size_t)nsubjects, sizeof *a);
	if (!a) {
		fputs("axisrot-audit: out of memory\n", stderr);
		exit(1);
	}
	for (int i = 0; i < NDOMAINS * nsubjects; i++)
		for (int m = 0; m < NMETRICS; m++)
			a[i].worst[m] = -1;
	return a;
}

static void *work(void *arg)
{
	job_t *j = arg;
	long double comp[SUBJECT_OUT], values[NMETRICS];
	for (int k = 0; k < NDOMAINS; k++) {
		if (j->domain >= 0 && k != j->domain)
			continue;
		for (long i = 0; i < domain_samples(k, j->samples); i++) {
			sample_t s;
			/* this shard's samples, split among the threads */
			if (i % j->nshards != j->shard || (i / j->nshards) % j->nthreads != j->thread)
				continue;
			draw(&s, j->seed, k, i);
			for (int t = 0; t < nsubjects; t++) {
				acc_t *a = &j->acc[k * nsubjects + t];
				int n;
				evaluate(&subjects[t], &s, values, comp, &n);
				a->count++;
				a->measured += values[M_NORM] >= 0;
				for (int m = 0; m < NMETRICS; m++)
					if (values[m] >= 0 && m != M_COMP)
						note(a, m, values[m], i);
				for (int e = 0; e < n; e++) {
					note(a, M_COMP, comp[e], i);
					a->bins[bin_of(comp[e])]++;
				}
			}
			atomic_fetch_add(j->done, 1);
		}
	}
	atomic_fetch_sub(j->running, 1);
	return NULL;
}

static void merge_one(acc_t *dst, const acc_t *src)
{
	dst->count += src->count;
	dst->measured += src->measured;
	for (int b = 0; b < NBINS; b++)
		dst->bins[b] += src->bins[b];
	for (int m = 0; m < NMETRICS; m++)
		if (src->worst[m] >= 0)
			note(dst, m, src->max[m], src->worst[m]);
}

static void merge_into(acc_t *dst, const acc_t *src)
{
	for (int i = 0; i < NDOMAINS * nsubjects; i++)
		merge_one(&dst[i], &src[i]);
}

static long double p999(const acc_t *a)
{
	unsigned long total = 0, seen = 0, want;
	int b;
	for (b = 0; b < NBINS; b++)
		total += a->bins[b];
	if (!total)
		return 0;
	want = total - total / 1000;
	for (b = 0; b < NBINS; b++) {
		seen += a->bins[b];
		if (seen >= want)
			break;
	}
	return fminl(bin_top(b), a->max[M_COMP]);
}

/* State files: the accumulators, exactly (%La), for merge. */
static int write_state(const char *path, const acc_t *acc, uint64_t seed, long samples)
{
	FILE *f = fopen(path, "w");
	if (!f)
		return 0;
	fprintf(f, "axisrot-audit-state 1 %llu %ld %d %d\n", (unsigned long long)seed, samples, NDOMAINS, nsubjects);
	for (int i = 0; i < NDOMAINS * nsubjects; i++) {
		fprintf(f, "%ld %ld", acc[i].count, acc[i].measured);
		for (int m = 0; m < NMETRICS; m++)
			fprintf(f, " %La %ld", acc[i].max[m], acc[i].worst[m]);
		for (int b = 0; b < NBINS; b++)
			if (acc[i].bins[b])
				fprintf(f, " %d:%lu", b, acc[i].bins[b]);
		fputc('\n', f);
	}
	return fclose(f) == 0;
}

static int read_state(const char *path, acc_t *acc, uint64_t *seed, long *samples)
{
	FILE *f = fopen(path, "r");
	char line[65536];
	unsigned long long s;
	int nd, ns;
	if (!f || !fgets(line, sizeof line, f)
	    || sscanf(line, "axisrot-audit-state 1 %llu %ld %d %d", &s, samples, &nd, &ns) != 4
	    || nd != NDOMAINS || ns != nsubjects) {
		fprintf(stderr, "%s:1: not an axisrot-audit state of this build\n", path);
		if (f)
			fclose(f);
		return 0;
	}
	*seed = s;
	for (int i = 0; i < NDOMAINS * nsubjects; i++) {
		char *p = line, *end;
		acc_t a;
		memset(&a, 0, sizeof a);
		for (int m = 0; m < NMETRICS; m++)
			a.worst[m] = -1;
		if (!fgets(line, sizeof line, f)) {
			fprintf(stderr, "%s:%d: truncated\n", path, i + 2);
			fclose(f);
			return 0;
		}
		a.count = strtol(p, &end, 10);
		p = end;
		a.measured = strtol(p, &end, 10);
		p = end;
		for (int m = 0; m < NMETRICS; m++) {
			a.max[m] = strtold(p, &end);
			p = end;
			a.worst[m] = strtol(p, &end, 10);
			p = end;
		}
		while (*p == ' ') {
			int b = (int)strtol(p + 1, &end, 10);
			unsigned long n = strtoul(end + 1, &end, 10);
			if (b >= 0 && b < NBINS)
				a.bins[b] = n;
			p = end;
		}
		merge_one(&acc[i], &a);
	}
	fclose(f);
	return 1;
}

/* ---------------------------------------------------------- the report */

static const char *prec_names[3] = {"double", "float", "long double"};

static int is_derivative(const subject_t *sj)
{
	return sj->kind == OUT_JACOBIAN || sj->kind == OUT_DTHETA;
}

/* the largest value of metric m over the subjects that match, in the
   domains that match (NULL: all; the derivatives have goals of their own) */
static long double worst_of(const acc_t *acc, int m, int prec, const char *style, int general_only,
			    int matrices_only, const char *domain, int pct)
{
	long double w = 0;
	for (int k = 0; k < NDOMAINS; k++) {
		if (domain && strcmp(domains[k].name, domain))
			continue;
		for (int t = 0; t < nsubjects; t++) {
			const subject_t *sj = &subjects[t];
			const acc_t *a = &acc[k * nsubjects + t];
			if (sj->prec != prec || strcmp(sj->style, style) || (general_only && sj->unit)
			    || (matrices_only && sj->kind == OUT_POINT) || is_derivative(sj) || !a->count)
				continue;
			w = fmaxl(w, pct ? p999(a) : a->max[m]);
		}
	}
	return w;
}

/* the largest normwise error of one function in one style and precision,
   over every domain */
static long double worst_fn(const acc_t *acc, int prec, const char *style, const char *name)
{
	long double w = 0;
	for (int k = 0; k < NDOMAINS; k++)
		for (int t = 0; t < nsubjects; t++) {
			const subject_t *sj = &subjects[t];
			if (sj->prec == prec && !strcmp(sj->style, style) && !strcmp(sj->name, name)
			    && acc[k * nsubjects + t].count)
				w = fmaxl(w, acc[k * nsubjects + t].max[M_NORM]);
		}
	return w;
}

static void goal_row(FILE *out, const char *what, long double got, long double goal, long double paper,
		     long double peer)
{
	fprintf(out, "| %s | %.3Lg | ≤ %.3Lg | %s | %.3Lg (%.2Lg×) |", what, got, goal, got <= goal ? "met" : "missed",
		paper, got / (paper > 0 ? paper : 1));
	if (peer >= 0)
		fprintf(out, " %.3Lg (%.2Lg×) |\n", peer, got / (peer > 0 ? peer : 1));
	else
		fputs(" — |\n", out);
}

/* The accurate style's goals, with the ratio to the paper style and to the
   best peer of the same type. */
static void goals(FILE *out, const acc_t *acc)
{
	long double peer_d = INFINITY, peer_f = INFINITY, peer_d_small = INFINITY;
	for (int t = 0; t < nsubjects; t++) {
		long double w = 0, ws = 0;
		if (strcmp(subjects[t].style, "peer"))
			continue;
		for (int k = 0; k < NDOMAINS; k++)
			w = fmaxl(w, acc[k * nsubjects + t].max[M_NORM]);
		for (int k = 0; k < NDOMAINS; k++)
			if (!strcmp(domains[k].name, "small-angle"))
				ws = p999(&acc[k * nsubjects + t]);
		if (subjects[t].prec == 0) {
			peer_d = fminl(peer_d, w);
			peer_d_small = fminl(peer_d_small, ws);
		} else {
			peer_f = fminl(peer_f, w);
		}
	}
	fputs("\n## Goals of the accurate style\n\nEach with the paper style's figure and the best peer's (of the same type), and the "
	      "accurate style's ratio to them.\n\n| goal | measured | target | | paper style | best peer |\n|---|---|---|---|---|---|\n", out);
	goal_row(out, "double, general forms: normwise max, every domain",
		 worst_of(acc, M_NORM, 0, "accurate", 1, 0, NULL, 0), 1.5, worst_of(acc, M_NORM, 0, "paper", 1, 0, NULL, 0), peer_d);
	goal_row(out, "double, small angles: componentwise 99.9%, matrices",
		 worst_of(acc, M_COMP, 0, "accurate", 0, 1, "small-angle", 1), 4,
		 worst_of(acc, M_COMP, 0, "paper", 0, 1, "small-angle", 1), peer_d_small);
	goal_row(out, "float: normwise max, every domain",
		 worst_of(acc, M_NORM, 1, "accurate", 0, 0, NULL, 0), 0.6, worst_of(acc, M_NORM, 1, "paper", 0, 0, NULL, 0), peer_f);
	goal_row(out, "long double: normwise max, every domain",
		 worst_of(acc, M_NORM, 2, "accurate", 0, 0, NULL, 0), 2, worst_of(acc, M_NORM, 2, "paper", 0, 0, NULL, 0), -1);
	{
		static const struct {
			const char *name;
			int prec;
			double goal;
		} fast[] = {{"line_matrix_unit", 0, 1.5}, {"line_matrix", 0, 1.5}, {"line_point", 0, 1.5},
			    {"line_point_unit", 0, 1.5}, {"axis_matrix_unit", 0, 1.0}, {"line_matrix_unit", 1, 0.6}};
		fputs("\n## Goals of the fast style\n\nNormwise max over every domain, with the paper style's "
		      "figure for the same function and the best peer's (the matrix about a line, same type).\n\n"
		      "| goal | measured | target | | paper style | best peer |\n|---|---|---|---|---|---|\n", out);
		for (size_t i = 0; i < sizeof fast / sizeof fast[0]; i++) {
			char what[96];
			snprintf(what, sizeof what, "`axisrot_fast_%s%s`", fast[i].name, fast[i].prec ? "f" : "");
			goal_row(out, what, worst_fn(acc, fast[i].prec, "fast", fast[i].name), fast[i].goal,
				 worst_fn(acc, fast[i].prec, "paper", fast[i].name), fast[i].prec ? peer_f : peer_d);
		}
	}
	fputs("\n## Goals of the derivatives\n\nNormwise max over every domain: each column of "
	      "a Jacobian in ulps of the column's largest entry or, if larger, of its unit (1 for the point's and "
	      "P1's columns, the problem's scale for θ's, the scale over |u, v, w| for the direction's); dM/dθ as "
	      "the matrix. The point the Jacobian functions return is the point function's, bit for bit, and is "
	      "audited as that function. Goals: the accurate style within 1 ulp, the fast style within 4.\n\n"
	      "| function | type | accurate | | fast | |\n|---|---|---|---|---|---|\n", out);
	for (int t = 0; t < nsubjects; t++) {
		const subject_t *sj = &subjects[t];
		long double acc_max, fast_max;
		if (!is_derivative(sj) || strcmp(sj->style, "accurate"))
			continue;
		acc_max = worst_fn(acc, sj->prec, "accurate", sj->name);
		fast_max = worst_fn(acc, sj->prec, "fast", sj->name);
		fprintf(out, "| `%s` | %s | %.3Lg | %s | %.3Lg | %s |\n", sj->name, prec_names[sj->prec], acc_max,
			acc_max <= 1 ? "met" : "missed", fast_max, fast_max <= 4 ? "met" : "missed");
	}
}

/* The bound the tsv file states for fn, type, style in its column (5:
   docs/bounds.tsv, 4: docs/gappa.tsv); 0 if it has none. */
/* A row of a bounds table: function, type, style and the bound in its
   column (5: docs/bounds.tsv, 4: docs/gappa.tsv); 0 for a comment or
   anything else. */
static int tsv_bound(const char *line, int column, char fn[64], char type[32], char style[32], double *v)
{
	return line[0] != '#'
	       && sscanf(line, column == 5 ? "%63s %31s %31s %*s %lf" : "%63s %31s %31s %lf", fn, type, style, v) == 4;
}

static double bound_in(const char *file, int column, const char *fn, const char *type, const char *style)
{
	FILE *f = file ? fopen(file, "r") : NULL;
	char line[512];
	double found = 0;
	while (f && !found && fgets(line, sizeof line, f)) {
		char a[64], b[32], c[32];
		double v;
		if (tsv_bound(line, column, a, b, c, &v) && !strcmp(a, fn) && !strcmp(b, type) && !strcmp(c, style))
			found = v;
	}
	if (f)
		fclose(f);
	return found;
}

/* Is the subject's bound against its own formula, not the rotation: the
   paper style's unit forms, which take the direction as unit?  Their
   error here, against the rotation, is that bound's rounding and what the
   formula is off by where |<u,v,w>| is not 1 (dir-share): the rounding
   alone is held to the bound by tests/t-fpcore.c, against the formula. */
static int formula_bound(const subject_t *sj)
{
	return sj->unit && !strcmp(sj->style, "paper");
}

/* The largest normwise errors (M_HELD) subject t measured, sampled and at
   the corpus (-1: none) */
static void held_maxima(const acc_t *acc, int t, long double *sampled, long double *searched)
{
	*sampled = 0;
	*searched = -1;
	for (int k = 0; k < NDOMAINS; k++) {
		const acc_t *x = &acc[k * nsubjects + t];
		if (domains[k].subnormal || !x->measured)
			continue;
		if (domains[k].corpus)
			*searched = x->max[M_HELD];
		else
			*sampled = fmaxl(*sampled, x->max[M_HELD]);
	}
}

/* A Jacobian's point function, of the same type and style (its point is
   that function's, bit for bit: tests/t-jacobian.c), or -1 */
static int point_subject(const subject_t *sj)
{
	const char *point = !strcmp(sj->name, "line_point_jacobian") ? "line_point"
			    : !strcmp(sj->name, "axis_point_jacobian") ? "axis_point" : NULL;
	for (int t = 0; point && t < nsubjects; t++)
		if (!strcmp(subjects[t].name, point) && subjects[t].prec == sj->prec
		    && !strcmp(subjects[t].style, sj->style))
			return t;
	return -1;
}

/* The bounds proved (docs/bounds.tsv) and certified by Gappa
   (docs/gappa.tsv) beside the largest normwise error measured on the
   domains of the normal range, and their ratios.  A Jacobian's bound
   holds its point too, so its row counts its point's errors, measured as
   the point function's. */
static void proved_section(FILE *out, const acc_t *acc, const char *proved, const char *certified)
{
	fputs("\n## Proved against measured\n\nThe proved bound (docs/bounds.md, `axisrot-gen bounds`) and the "
	      "bound Gappa certifies (`make prove-bounds`) of each function that has one, beside the largest "
	      "normwise error measured over the random domains of the normal range (sampled) and at the inputs "
	      "the search found (domain `searched`), in ulps; the ratios, to the larger of the two, say how far "
	      "the errors found are from the worst case the proofs allow. A Jacobian's bound holds its point too, "
	      "so its row counts its point's errors, which are the point function's (bit for bit, "
	      "tests/t-jacobian.c). The proofs assume no underflow: a "
	      "Jacobian's derivatives in the direction, whose unit s/|<u,v,w>| can be below 2^-916 (a direction "
	      "longer than about 2^916 times the positions' scale, in double; 2^-16254 in long double) while "
	      "the results are normal, are left out of these maxima there, as the double-word's lo parts and a "
	      "product's error are subnormal (they are in the tables above).\n\n"
	      "| function | type | style | sampled max | searched max | proved | proved / measured | Gappa | Gappa / measured |\n"
	      "|---|---|---|---|---|---|---|---|---|\n", out);
	int formulas = 0;
	for (int t = 0; t < nsubjects; t++) {
		const subject_t *sj = &subjects[t];
		const char *type = sj->prec == 0 ? "double" : sj->prec == 1 ? "float" : "long-double";
		double p = bound_in(proved, 5, sj->name, type, sj->style), g = bound_in(certified, 4, sj->name, type, sj->style);
		long double m = 0, sampled, searched;
		int pt = point_subject(sj);
		if (!p && !g)
			continue;
		held_maxima(acc, t, &sampled, &searched);
		if (pt >= 0) {
			long double ps, pc;
			held_maxima(acc, pt, &ps, &pc);
			sampled = fmaxl(sampled, ps);
			if (pc >= 0)
				searched = fmaxl(searched, pc);
		}
		m = fmaxl(sampled, searched);
		fprintf(out, "| `%s` | %s | %s | %.3Lg |", sj->name, prec_names[sj->prec], sj->style, sampled);
		if (searched >= 0)
			fprintf(out, " %.3Lg |", searched);
		else
			fputs(" – |", out);
		if (p)
			fprintf(out, " %.4g | %.3Lg× |", p, m > 0 ? (long double)p / m : 0);
		else
			fputs(" – | |", out);
		if (g)
			fprintf(out, " %.4g | %.3Lg× |\n", g, m > 0 ? (long double)g / m : 0);
		else
			fputs(" – | |\n", out);
		formulas += formula_bound(sj);
	}
	if (formulas)
		fputs("\nThe paper style's unit forms take their direction to be unit: their bounds are of the rounding "
		      "error against the article's unit formula at the direction as given, while the errors measured here "
		      "are against the rotation, and hold what the formula is off by where |⟨u,v,w⟩| is not 1 too "
		      "(dir-share); `make check` holds their rounding to the bounds against the formula "
		      "(tests/t-fpcore.c), and `--proved` does not compare them.\n", out);
}

static const char *report_proved, *report_certified;

static void report(FILE *out, const acc_t *acc, uint64_t seed, long samples, const char *command)
{
	fprintf(out, "<!-- Written by `%s`. -->\n", command);
	fprintf(out, "# Accuracy\n\n");
	{
		char cpu[160] = "unknown CPU", line[256];
		FILE *f = fopen("/proc/cpuinfo", "r");
		while (f && fgets(line, sizeof line, f))
			if (!strncmp(line, "model name", 10) && strchr(line, ':')) {
				snprintf(cpu, sizeof cpu, "%s", strchr(line, ':') + 2);
				cpu[strcspn(cpu, "\n")] = 0;
				break;
			}
		if (f)
			fclose(f);
		fprintf(out, "Measured on %s with the library built by gcc %s (`-O2`, ISO C11); glibc's libm "
			"for sin and cos in the paper style, in float and in the peers. Replay any worst case with "
			"`build/axisrot-audit replay ...` as given in its row.\n\n", cpu, __VERSION__);
	}
	fprintf(out, "Every matrix and point function of axisrot, in each precision and style, and the "
		"peers users would pick instead, against the MPFR reference of the article's seven steps "
		"(`tests/reference.c`, 256 bits), on %ld samples of each domain, seed %llu",
		samples, (unsigned long long)seed);
	for (int k = 0; k < NDOMAINS; k++)
		if (domains[k].corpus && acc[k * nsubjects].count)
			fprintf(out, ", and at the %ld inputs of the domain `searched`", acc[k * nsubjects].count);
	fputs(".\n\n", out);
	fputs("| domain | inputs |\n|---|---|\n", out);
	for (int k = 0; k < NDOMAINS; k++)
		fprintf(out, "| `%s` | %s |\n", domains[k].name, domains[k].what);
	fputs("\nSamples a type cannot hold (a direction of length 1e150 in float), and those outside "
	      "the paper style's documented range (it returns AXISROT_ERANGE when L = u² + v² + w² over- or "
	      "underflows) are not measured; the tables say how many were. ", out);
	fputs("Metrics, in ulps of the type: **norm**, the normwise error (scale 1 in the 3×3 block, "
	      "max(‖P1‖∞, |entry|) in the translation; for points the largest magnitude among point, "
	      "line point and result); **comp**, each entry against its correctly rounded value (max and "
	      "99.9th percentile); **orth**, ‖R Rᵀ − I‖max; **det**, |det R − 1|; **drift**, the matrix "
	      "applied to P1 + 10⟨u,v,w⟩; **dir-share** (unit forms), what the exact unit formula at the "
	      "direction as the function saw it (normalized in its type) is off from the rotation about it "
	      "normalized exactly — the error of a unit form that takes its direction to be exactly unit, "
	      "as the paper style does (the accurate style corrects for it). Unit forms and the "
	      "peers are held to the rotation about their direction normalized exactly. Errors are "
	      "measured against the reference's value in long double plus its tail (the rest of the "
	      "256-bit value), so that they are exact in long double too.\n\n"
	      "The accurate style evaluates every entry in double-word arithmetic (in double and long "
	      "double; float is computed in double), with sin and cos of θ/2 from its own double-word "
	      "kernel, the direction's normalization on the factors of 1 − cos θ and sin θ, and a unit "
	      "direction taken to third order in its rounding; each result is rounded once. Its errors "
	      "are that final rounding, half an ulp, and a few hundredths. The batch functions "
	      "(`line_points` and the like) are audited on a batch of one point, whose arithmetic is every "
	      "point's: they take R − I (the paper style M) once and apply it to each point, the paper "
	      "and fast styles rounded, in plain arithmetic, so that they are a few ulps off; the "
	      "accurate style in double-word, p − P1 exact and each point rounded once, within half an "
	      "ulp and a few hundredths as its point functions. The derivatives (`line_point_jacobian`, "
	      "`axis_point_jacobian`, `line_matrix_dtheta`) are held to the derivatives of the seven "
	      "steps by dual numbers in MPFR (`tests/reference-dual.c`), normwise only (see their goals "
	      "below). The functions in degrees (`_deg`) are audited with the "
	      "samples' angles converted to degrees and the reference in degrees (MPFR's sinu and "
	      "cosu).\n\nWhat is measured here is sampled, or searched: a random input seldom lines up "
	      "the roundings that make an error large, so `make search` (`axisrot-audit search`, "
	      "audit/search.c) climbs, for each function, type and style, from thousands of random inputs "
	      "and from the worst input a run before it kept, to larger errors, moving the inputs by ulps, "
	      "and keeps the worst input it reached for each (docs/worst-inputs.tsv); the domain `searched` measures every function at every one of them. "
	      "Its maxima are errors the functions make, found, not bounded. docs/bounds.md gives, for the three "
	      "styles of the rotations, matrices, points and batches, in radians and in degrees, and of the "
	      "derivatives, in the units of their goals (the paper style's unit forms' against their own "
	      "formula, which takes the direction as unit), "
	      "a bound proved over every input "
	      "(`axisrot-gen bounds`); `make check` fails if a maximum measured on a domain of the "
	      "normal range exceeds it (`axisrot-audit --proved docs/bounds.tsv`; tests/t-fpcore.c for the "
	      "paper style's unit forms, against their formula). Below the normal range "
	      "(`tiny-positions`) the accurate style rounds each result once, to the subnormal grid, so "
	      "that it stays within half an ulp of the scale and a few hundredths there too "
	      "(tests/t-extremes.c holds it to 0.51).\n", out);
	/* the headline: line_matrix in double, accurate against paper and peers */
	fputs("\n## Headline: the 4×4 matrix about a line, double, normwise max in ulps\n\n| | ", out);
	for (int k = 0; k < NDOMAINS; k++)
		fprintf(out, "`%s` | ", domains[k].name);
	fputs("\n|---|", out);
	for (int k = 0; k < NDOMAINS; k++)
		fputs("---|", out);
	fputc('\n', out);
	for (int t = 0; t < nsubjects; t++) {
		const subject_t *sj = &subjects[t];
		if (sj->prec != 0 || sj->kind != OUT_MATRIX4 || (strcmp(sj->name, "line_matrix") && strcmp(sj->style, "peer")))
			continue;
		fprintf(out, "| %s%s%s | ", sj->name, strcmp(sj->style, "peer") ? ", " : "", strcmp(sj->style, "peer") ? sj->style : "");
		for (int k = 0; k < NDOMAINS; k++)
			fprintf(out, "%.3Lg | ", acc[k * nsubjects + t].max[M_NORM]);
		fputc('\n', out);
	}
	goals(out, acc);
	if (report_proved || report_certified)
		proved_section(out, acc, report_proved, report_certified);
	for (int k = 0; k < NDOMAINS; k++) {
		fprintf(out, "\n## `%s`\n\n| function | style | type | measured | norm max | comp 99.9%% | comp max | orth | det | drift | dir-share | worst norm: replay |\n"
			"|---|---|---|---|---|---|---|---|---|---|---|---|\n", domains[k].name);
		for (int t = 0; t < nsubjects; t++) {
			const acc_t *a = &acc[k * nsubjects + t];
			const subject_t *sj = &subjects[t];
			if (!a->count)
				continue;
			fprintf(out, "| %s | %s | %s | %ld | %.3Lg |", sj->name, sj->style, prec_names[sj->prec],
				a->measured, a->max[M_NORM]);
			if (a->worst[M_COMP] >= 0)
				fprintf(out, " %.3Lg | %.3Lg |", p999(a), a->max[M_COMP]);
			else
				fputs(" – | – |", out);
			for (int m = M_ORTH; m <= M_SHARE; m++) {
				if (a->worst[m] >= 0)
					fprintf(out, " %.3Lg |", a->max[m]);
				else
					fputs(" |", out);
			}
			fprintf(out, " `replay --domain %s --seed %llu --sample %ld%s%s` |\n", domains[k].name,
				(unsigned long long)seed, a->worst[M_NORM], domains[k].corpus ? " --corpus " : "",
				domains[k].corpus && corpus_path ? corpus_path : "");
		}
	}
}

/* The domains' three classes, each with its own bounds in tests/bounds.h:
   the random domains of the normal range, those of the subnormal range, and
   the corpus's (whose maxima are above the random ones': its own bounds
   keep the suites', which share "norm", as tight as their samples). */
enum { CLASS_NORMAL, CLASS_SUBNORMAL, CLASS_SEARCHED, NCLASSES };

static int domain_class(int k)
{
	return domains[k].corpus ? CLASS_SEARCHED : domains[k].subnormal ? CLASS_SUBNORMAL : CLASS_NORMAL;
}

/* The name of a subject's normwise metric in tests/bounds.h for a class
   of domains: "norm", "norm-subnormal", "norm-searched"; for the
   derivatives "audit-norm" and so on, since their suite's "norm" is the
   point's alone. */
static const char *norm_metric(const subject_t *sj, int cls)
{
	static const char *names[2][NCLASSES] = {{"norm", "norm-subnormal", "norm-searched"},
						 {"audit-norm", "audit-norm-subnormal", "audit-norm-searched"}};
	return names[is_derivative(sj)][cls];
}

/* Each normwise maximum (M_HELD, as the proved bounds the file takes for
   its thresholds) against the bound tests/bounds.h states for the same
   function, type and style ("norm"); the violations are listed.
   Returns their number, or -1 if the file cannot be read. */
static int check_bounds(const char *file, const acc_t *acc)
{
	FILE *f = fopen(file, "r");
	char line[512];
	int bad = 0, lineno = 0;
	if (!f) {
		fprintf(stderr, "axisrot-audit: cannot read %s\n", file);
		return -1;
	}
	while (fgets(line, sizeof line, f)) {
		char prec[32], style[32], fn[64], what[32];
		double bound;
		lineno++;
		if (sscanf(line, "{\"%31[^\"]\", \"%31[^\"]\", \"%63[^\"]\", \"%31[^\"]\", %lf}", prec, style, fn, what, &bound) != 5)
			continue;
		for (int t = 0; t < nsubjects; t++) {
			const subject_t *sj = &subjects[t];
			int cls = 0;
			while (cls < NCLASSES && strcmp(what, norm_metric(sj, cls)))
				cls++;
			if (strcmp(sj->name, fn) || strcmp(sj->style, style) || strcmp(prec_names[sj->prec], prec)
			    || cls == NCLASSES)
				continue;
			for (int k = 0; k < NDOMAINS; k++) {
				const acc_t *x = &acc[k * nsubjects + t];
				if (domain_class(k) != cls)
					continue;
				if (x->measured && x->max[M_HELD] > bound) {
					printf("%s:%d: %s %s %s: %.3Lg ulps in domain %s > the tests' bound %g; "
					       "replay --domain %s --seed ... --sample %ld\n", file, lineno, prec, style, fn,
					       x->max[M_HELD], domains[k].name, bound, domains[k].name, x->worst[M_HELD]);
					bad++;
				}
			}
		}
	}
	fclose(f);
	return bad;
}

/* Each normwise maximum (the domains of the normal range, M_HELD: the
   bounds assume no underflow) against the proved bound docs/bounds.tsv states for
   the same function, type and style (axisrot-gen bounds); the violations
   are listed.  Returns their number, or -1 if the file cannot be read.
   *rows gets the number of bounds compared. */
static int check_proved(const char *file, int column, const acc_t *acc, int *rows)
{
	FILE *f = fopen(file, "r");
	char line[512];
	int bad = 0, lineno = 0;
	*rows = 0;
	if (!f) {
		fprintf(stderr, "axisrot-audit: cannot read %s\n", file);
		return -1;
	}
	while (fgets(line, sizeof line, f)) {
		char fn[64], type[32], style[32];
		double proved;
		lineno++;
		if (!tsv_bound(line, column, fn, type, style, &proved))
			continue;
		if (!strcmp(type, "long-double"))
			strcpy(type, "long double");
		for (int t = 0; t < nsubjects; t++) {
			const subject_t *sj = &subjects[t];
			if (strcmp(sj->name, fn) || strcmp(sj->style, style) || strcmp(prec_names[sj->prec], type))
				continue;
			if (formula_bound(sj))
				continue;
			(*rows)++;
			for (int k = 0; k < NDOMAINS; k++) {
				const acc_t *x = &acc[k * nsubjects + t];
				if (domains[k].subnormal || !x->measured || x->max[M_HELD] <= proved)
					continue;
				printf("%s:%d: %s %s %s: %.4Lg ulps in domain %s > the proved bound %g; "
				       "replay --domain %s --seed ... --sample %ld\n", file, lineno, type, style, fn,
				       x->max[M_HELD], domains[k].name, proved, domains[k].name, x->worst[M_HELD]);
				bad++;
			}
		}
	}
	fclose(f);
	return bad;
}

/* ------------------------------------------------------------ commands */

static int usage(void)
{
	fputs("usage: axisrot-audit [--samples N] [--seed S] [--domain NAME] [--threads T]\n"
	      "                     [--shard I/N --state FILE] [--markdown FILE] [--bounds FILE]\n"
	      "                     [--proved FILE]  (docs/bounds.tsv: fail where a measure exceeds it)\n"
	      "                     [--certified FILE]  (docs/gappa.tsv: the same for Gappa's bounds)\n"
	      "                     [--maxima FILE]  (each subject's normwise maximum, for make bench)\n"
	      "                     [--measure 1]  (normwise maxima as make bounds reads them)\n"
	      "                     [--corpus FILE]  (docs/worst-inputs.tsv: the domain searched)\n"
	      "       axisrot-audit merge [--markdown FILE] [--corpus FILE] STATE...\n"
	      "       axisrot-audit replay --domain NAME --seed S --sample I [--corpus FILE]\n"
	      "       axisrot-audit search [--seed S] [--starts N] [--steps N] [--threads T] [--only NAME] [--from FILE] -o FILE\n"
	      "       axisrot-audit sweep [--type double|float|long-double] [--seed S]\n", stderr);
	return 2;
}

static char *join(int argc, char **argv)
{
	size_t n = 16;
	char *s;
	for (int i = 1; i < argc; i++)
		n += strlen(argv[i]) + 1;
	s = malloc(n);
	if (!s)
		exit(1);
	strcpy(s, "axisrot-audit");
	for (int i = 1; i < argc; i++) {
		strcat(s, " ");
		strcat(s, argv[i]);
	}
	return s;
}

/* Error against theta, for the plots: the worst normwise error of the 4x4
   line matrix over 16 lines at each of 109 angles from 1e-12 to 1e6, for
   each style and peer of one type.  Columns: theta, then one per subject. */
static int cmd_sweep(int argc, char **argv)
{
	int prec = 0, cols[16], ncols = 0;
	uint64_t seed = 20261212;
	for (int a = 2; a + 1 < argc; a += 2) {
		if (!strcmp(argv[a], "--type"))
			prec = !strcmp(argv[a + 1], "float") ? 1 : !strcmp(argv[a + 1], "long-double") ? 2 : 0;
		else if (!strcmp(argv[a], "--seed"))
			seed = strtoull(argv[a + 1], NULL, 0);
		else
			return usage();
	}
	printf("theta");
	for (int t = 0; t < nsubjects && ncols < 16; t++)
		if (subjects[t].prec == prec && subjects[t].kind == OUT_MATRIX4
		    && (!strcmp(subjects[t].name, "line_matrix") || !strcmp(subjects[t].style, "peer"))) {
			cols[ncols++] = t;
			printf("\t\"%s%s%s\"", subjects[t].name, strcmp(subjects[t].style, "peer") ? ", " : "",
			       strcmp(subjects[t].style, "peer") ? subjects[t].style : "");
		}
	putchar('\n');
	for (int i = 0; i <= 108; i++) {
		long double theta = powl(10, -12 + i / 6.0L), worst[16] = {0};
		for (long k = 0; k < 16; k++) {
			sample_t s;
			long double values[NMETRICS], comp[SUBJECT_OUT];
			int n;
			draw(&s, seed, 0, k);
			s.theta = theta;
			for (int c = 0; c < ncols; c++) {
				evaluate(&subjects[cols[c]], &s, values, comp, &n);
				worst[c] = fmaxl(worst[c], values[M_NORM]);
			}
		}
		printf("%.6Le", theta);
		for (int c = 0; c < ncols; c++)
			printf("\t%.6Lg", worst[c]);
		putchar('\n');
	}
	return 0;
}

static int cmd_replay(int argc, char **argv)
{
	int k = -1;
	uint64_t seed = 0;
	long i = -1;
	sample_t s;
	for (int a = 2; a + 1 < argc; a += 2) {
		if (!strcmp(argv[a], "--domain"))
			k = domain_lookup(argv[a + 1]);
		else if (!strcmp(argv[a], "--seed"))
			seed = strtoull(argv[a + 1], NULL, 0);
		else if (!strcmp(argv[a], "--sample"))
			i = strtol(argv[a + 1], NULL, 0);
		else if (!strcmp(argv[a], "--corpus")) {
			if (!corpus_read(argv[a + 1], &corpus, &ncorpus))
				return 1;
		} else
			return usage();
	}
	if (k < 0 || i < 0 || i >= domain_samples(k, i + 1))
		return usage();
	draw(&s, seed, k, i);
	printf("domain %s, seed %llu, sample %ld:\n  a,b,c = %La %La %La\n  u,v,w = %La %La %La\n"
	       "  x,y,z = %La %La %La\n  theta = %La\n", domains[k].name, (unsigned long long)seed, i,
	       s.a, s.b, s.c, s.u, s.v, s.w, s.x, s.y, s.z, s.theta);
	for (int t = 0; t < nsubjects; t++) {
		long double values[NMETRICS], comp[SUBJECT_OUT], cmax = 0;
		int n;
		evaluate(&subjects[t], &s, values, comp, &n);
		for (int e = 0; e < n; e++)
			cmax = fmaxl(cmax, comp[e]);
		printf("%-44s %-8s %-11s norm %.3Lg comp %.3Lg\n", subjects[t].name, subjects[t].style,
		       prec_names[subjects[t].prec], values[M_NORM], cmax);
	}
	return 0;
}

/* Each subject's normwise maximum over every domain, one line each
   (precision, style, name, ulps), for make bench's plot of speed against
   accuracy. */
static int write_maxima(const char *file, const acc_t *acc, const char *command)
{
	FILE *f = fopen(file, "w");
	if (!f)
		return 0;
	fprintf(f, "# Written by `%s`; normwise maxima in ulps over every domain.\n", command);
	for (int t = 0; t < nsubjects; t++) {
		long double w = 0;
		for (int k = 0; k < NDOMAINS; k++)
			if (acc[k * nsubjects + t].count)
				w = fmaxl(w, acc[k * nsubjects + t].max[M_NORM]);
		fprintf(f, "%s\t%s\t%s\t%.3Lg\n", prec_names[subjects[t].prec], subjects[t].style, subjects[t].name, w);
	}
	return fclose(f) == 0;
}

int main(int argc, char **argv)
{
	static atomic_long done;
	static atomic_int running;
	job_t base = {20261212, -1, 200, 0, 1, 0, 1, NULL, &done, &running};
	const char *md = NULL, *state = NULL, *bounds = NULL, *maxima = NULL, *proved = NULL, *certified = NULL;
	int measure_lines = 0;
	int nthreads = (int)sysconf(_SC_NPROCESSORS_ONLN);
	char *command = join(argc, argv);
	acc_t *total;
	if (argc > 1 && !strcmp(argv[1], "search"))
		return cmd_search(argc, argv);
	if (argc > 1 && !strcmp(argv[1], "replay"))
		return cmd_replay(argc, argv);
	if (argc > 1 && !strcmp(argv[1], "sweep"))
		return cmd_sweep(argc, argv);
	if (argc > 1 && !strcmp(argv[1], "merge")) {
		uint64_t seed = 0;
		long samples = 0;
		int files = 0;
		total = acc_new();
		for (int i = 2; i < argc; i++) {
			if (!strcmp(argv[i], "--markdown") && i + 1 < argc) {
				md = argv[++i];
				continue;
			}
			/* the corpus the shards measured: named in the report's replays */
			if (!strcmp(argv[i], "--corpus") && i + 1 < argc) {
				corpus_path = argv[++i];
				continue;
			}
			if (!read_state(argv[i], total, &seed, &samples))
				return 1;
			files++;
		}
		if (!files)
			return usage();
		{
			FILE *out = md ? fopen(md, "w") : stdout;
			char cmd[512];
			snprintf(cmd, sizeof cmd, "axisrot-audit --samples %ld --seed %llu%s%s", samples,
				 (unsigned long long)seed, corpus_path ? " --corpus " : "", corpus_path ? corpus_path : "");
			if (!out)
				return 1;
			report(out, total, seed, samples, cmd);
			if (md)
				fclose(out);
		}
		return 0;
	}
	for (int i = 1; i < argc; i++) {
		const char *a = argv[i], *v = i + 1 < argc ? argv[i + 1] : NULL;
		if (!v)
			return usage();
		i++;
		if (!strcmp(a, "--samples"))
			base.samples = strtol(v, NULL, 0);
		else if (!strcmp(a, "--seed"))
			base.seed = strtoull(v, NULL, 0);
		else if (!strcmp(a, "--domain")) {
			base.domain = domain_lookup(v);
			if (base.domain < 0)
				return usage();
		} else if (!strcmp(a, "--threads"))
			nthreads = atoi(v);
		else if (!strcmp(a, "--shard")) {
			if (sscanf(v, "%d/%d", &base.shard, &base.nshards) != 2 || base.nshards < 1
			    || base.shard < 0 || base.shard >= base.nshards)
				return usage();
		} else if (!strcmp(a, "--state"))
			state = v;
		else if (!strcmp(a, "--markdown"))
			md = v;
		else if (!strcmp(a, "--bounds"))
			bounds = v;
		else if (!strcmp(a, "--proved"))
			proved = v;
		else if (!strcmp(a, "--certified"))
			certified = v;
		else if (!strcmp(a, "--maxima"))
			maxima = v;
		else if (!strcmp(a, "--measure"))
			measure_lines = atoi(v);
		else if (!strcmp(a, "--corpus")) {
			if (!corpus_read(v, &corpus, &ncorpus))
				return 1;
			corpus_path = v;
		} else
			return usage();
	}
	if (nthreads < 1 || nthreads > 64 || base.samples < 1)
		return usage();
	{
		pthread_t tid[64];
		job_t jobs[64];
		time_t start = time(NULL), last = start;
		long total_samples = 0;
		for (int k = 0; k < NDOMAINS; k++)
			if (base.domain < 0 || k == base.domain)
				total_samples += domain_samples(k, base.samples) / base.nshards;
		total = acc_new();
		atomic_store(&running, nthreads);
		for (int t = 0; t < nthreads; t++) {
			jobs[t] = base;
			jobs[t].thread = t;
			jobs[t].nthreads = nthreads;
			jobs[t].acc = acc_new();
			pthread_create(&tid[t], NULL, work, &jobs[t]);
		}
		/* a progress line every 5 s on long runs */
		while (atomic_load(&running) > 0) {
			struct timespec pause = {0, 200000000};
			nanosleep(&pause, NULL);
			if (time(NULL) - last >= 5) {
				last = time(NULL);
				fprintf(stderr, "axisrot-audit: %ld of %ld samples, %ld s\n", (long)atomic_load(&done),
					total_samples, (long)(last - start));
			}
		}
		for (int t = 0; t < nthreads; t++) {
			pthread_join(tid[t], NULL);
			merge_into(total, jobs[t].acc);
			free(jobs[t].acc);
		}
	}
	if (maxima && !write_maxima(maxima, total, command)) {
		fprintf(stderr, "axisrot-audit: cannot write %s\n", maxima);
		return 1;
	}
	if (state && !write_state(state, total, base.seed, base.samples)) {
		fprintf(stderr, "axisrot-audit: cannot write %s\n", state);
		return 1;
	}
	if (measure_lines) {
		/* the normwise maxima over every domain, as the suites print them, for make bounds */
		for (int t = 0; t < nsubjects; t++) {
			/* the normal range's always, the others where measured */
			long double w[NCLASSES] = {0, -1, -1};
			if (!strcmp(subjects[t].style, "peer"))
				continue;
			for (int k = 0; k < NDOMAINS; k++) {
				const acc_t *x = &total[k * nsubjects + t];
				if (domain_class(k) == CLASS_NORMAL || x->measured)
					w[domain_class(k)] = fmaxl(w[domain_class(k)], x->max[M_NORM]);
			}
			for (int cls = 0; cls < NCLASSES; cls++)
				if (w[cls] >= 0)
					printf("measure|%s|%s|%s|%s|%.3Lg|0|none|0\n", prec_names[subjects[t].prec],
					       subjects[t].style, subjects[t].name, norm_metric(&subjects[t], cls), w[cls]);
		}
		return 0;
	}
	if (bounds || proved || certified) {
		int bad = 0, rows = 0;
		if (bounds) {
			int b = check_bounds(bounds, total);
			if (b)
				printf("axisrot-audit: %d normwise maxima over the tests' bounds\n", b);
			else
				printf("axisrot-audit: every normwise maximum within the tests' bounds\n");
			bad += b != 0;
		}
		if (proved) {
			int b = check_proved(proved, 5, total, &rows);
			if (b)
				printf("axisrot-audit: %d normwise maxima over the proved bounds\n", b);
			else
				printf("axisrot-audit: every normwise maximum within the proved bounds (%d compared)\n", rows);
			bad += b != 0 || rows == 0;
		}
		if (certified) {
			int b = check_proved(certified, 4, total, &rows);
			if (b)
				printf("axisrot-audit: %d normwise maxima over the bounds Gappa certifies\n", b);
			else
				printf("axisrot-audit: every normwise maximum within the bounds Gappa certifies (%d compared)\n", rows);
			bad += b != 0 || rows == 0;
		}
		if (bad || !md) {
			free(total);
			free(command);
			return bad != 0;
		}
	}
	report_proved = proved;
	report_certified = certified;
	if (!state || md) {
		FILE *out = md ? fopen(md, "w") : stdout;
		char cmd[512];
		snprintf(cmd, sizeof cmd, "axisrot-audit --samples %ld --seed %llu%s%s%s%s%s%s", base.samples,
			 (unsigned long long)base.seed, corpus_path ? " --corpus " : "", corpus_path ? corpus_path : "",
			 proved ? " --proved " : "", proved ? proved : "", certified ? " --certified " : "",
			 certified ? certified : "");
		if (!out)
			return 1;
		report(out, total, base.seed, base.samples, base.nshards == 1 && base.domain < 0 ? cmd : command);
		if (md)
			fclose(out);
	}
	free(command);
	return 0;
}
