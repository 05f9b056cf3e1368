/* SPDX-License-Identifier: MIT */
/* search -- the inputs of the largest errors, found by climbing to them,
   and the corpus that keeps them (search.h).

   Random samples find an error as large as the luck of their draw: a
   normwise error is a sum of many roundings, and its worst case needs
   them to line up, which a random input rarely does.  So for every
   function, type and style the audit measures (and the peers), hill
   climbs: `starts` of them (many short climbs find more than a few long
   ones), each from the worst of SCREEN samples of the audit's random
   domains of the normal range.  Each step moves one to three of the
   inputs the function reads by a random number of ulps of its type (1 to
   2^k, k uniform: small moves and large) and keeps the move if the
   normwise error does not decrease; then one more climb from the best
   input found (with --from a corpus, the better of it and of the
   subject's row there, itself climbed first: a run finds at least what
   the corpus it goes on from holds).  The error is measured against the
   same function in the accurate style of the next wider type
   (audit_norm_against: a few thousandths of an ulp off, at a hundredth
   of the MPFR reference's cost) or, where there is none (long double,
   angles in degrees),
   against the MPFR reference with a sixteenth of the steps.  The best
   input is then measured against MPFR, and written.

   Deterministic: a function's climb depends on the seed, on its name,
   type and style and on the corpus gone on from alone, whatever the
   threads. */
#define _POSIX_C_SOURCE 200809L
#include "search.h"

#include <errno.h>
#include <math.h>
#include <pthread.h>
#include <stdatomic.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "measure.h"

/* the MPFR reference costs about 16 times a step against a wider type */
#define MPFR_STEP_DIVISOR 16
/* a climb starts from the worst of this many samples */
#define SCREEN 8

static const char *type_names[3] = {"double", "float", "long-double"};

static uint64_t hash(const char *s, uint64_t h)
{
	while (*s)
		h = (h ^ (unsigned char)*s++) * 0x100000001b3u;
	return h;
}

/* The sample's fields a subject reads, in sample_t's order: a, b, c, u,
   v, w, x, y, z, theta. */
static int fields_read(const subject_t *sj, int field[10])
{
	int n = 0;
	for (int f = 0; f < 10; f++)
		if ((f >= 3 || sj->line) && (f < 6 || f > 8 || sj->kind == OUT_POINT || sj->kind == OUT_JACOBIAN))
			field[n++] = f;
	return n;
}

static long double *field_of(sample_t *s, int f)
{
	long double *p[10] = {&s->a, &s->b, &s->c, &s->u, &s->v, &s->w, &s->x, &s->y, &s->z, &s->theta};
	return p[f];
}

static long double in_type(long double v, int prec)
{
	return prec == 0 ? (long double)(double)v : prec == 1 ? (long double)(float)v : v;
}

/* v moved by 1 to 2^k ulps of its type (p bits), k uniform in [0, 24]
   (in float [0, 15]: at most a 256th of v). */
static long double nudge(long double v, int prec, rng_t *r)
{
	int p = prec == 0 ? 53 : prec == 1 ? 24 : 64, k = (int)(audit_next(r) % (uint64_t)(p < 33 ? p - 8 : 25));
	long double ulp, m = (long double)(1 + (audit_next(r) & ((UINT64_C(1) << k) - 1)));
	if (v == 0 || !isfinite(v))
		return v;
	ulp = ldexpl(1, ilogbl(in_type(v, prec)) - p + 1);
	return in_type(audit_next(r) & 1 ? v + m * ulp : v - m * ulp, prec);
}

typedef struct {
	const subject_t *sj, *wider;
	rng_t rng;
	int field[10], nfields;
} climb_t;

static long double error_at(const climb_t *c, const sample_t *s)
{
	long double e = c->wider ? audit_norm_against(c->sj, c->wider, s) : audit_norm(c->sj, s);
	return isnan(e) ? INFINITY : e;
}

/* From *s (its error *e), `steps` steps uphill. */
static void climb(climb_t *c, sample_t *s, long double *e, long steps)
{
	for (long i = 0; i < steps && *e < INFINITY; i++) {
		sample_t t = *s;
		long double f;
		int moves = 1 + (int)(audit_next(&c->rng) % 3);
		for (int m = 0; m < moves; m++) {
			long double *x = field_of(&t, c->field[audit_next(&c->rng) % (uint64_t)c->nfields]);
			*x = nudge(*x, c->sj->prec, &c->rng);
		}
		f = error_at(c, &t);
		if (f >= *e) {
			*s = t;
			*e = f;
		}
	}
}

typedef struct {
	uint64_t seed;
	long starts, steps;
	const char *only;
	atomic_int next_subject;
	sample_t *best;        /* per subject */
	long double *found;    /* its error against MPFR; -1: none measured */
	const char *from;      /* a corpus to go on from, or NULL */
	sample_t *from_rows;
	char **from_labels;    /* "name\ttype\tstyle" a row */
	long nfrom;
} search_t;

static int corpus_read_labelled(const char *path, sample_t **rows, long *n, char ***labels);

static void search_one(search_t *g, int t)
{
	const subject_t *sj = &subjects[t];
	climb_t c = {sj, audit_wider(sj), {0}, {0}, 0};
	long steps = c.wider ? g->steps : g->steps / MPFR_STEP_DIVISOR;
	int starts_from[32], nstart = 0;
	sample_t best;
	long double best_e = -1;
	c.rng.s = hash(type_names[sj->prec], hash(sj->style, hash(sj->name, g->seed * 0x9e3779b97f4a7c15u)));
	c.nfields = fields_read(sj, c.field);
	for (int k = 0; k < audit_ndomains() && nstart < 32; k++)
		if (audit_domain_starts(k))
			starts_from[nstart++] = k;
	for (long i = 0; i < g->starts; i++) {
		sample_t s;
		long double e = -1;
		for (int q = 0; q < SCREEN; q++) {
			sample_t r;
			long double er;
			long j = i * SCREEN + q;
			audit_draw(&r, g->seed, starts_from[j % nstart], j / nstart + (long)(c.rng.s % 1000000));
			for (int f = 0; f < 10; f++)
				*field_of(&r, f) = in_type(*field_of(&r, f), sj->prec);
			er = error_at(&c, &r);
			if (er > e)
				s = r, e = er;
		}
		if (e < 0)
			continue;
		climb(&c, &s, &e, steps);
		if (e > best_e) {
			best = s;
			best_e = e;
		}
	}
	/* the corpus gone on from: its row for this subject climbs too, and
	   the better of it and the best of the starts climbs last, so that
	   each run finds at least what the last one did */
	for (long r = 0; r < g->nfrom; r++) {
		char label[256];
		snprintf(label, sizeof label, "%s\t%s\t%s", sj->name, type_names[sj->prec], sj->style);
		if (strcmp(label, g->from_labels[r]) == 0) {
			sample_t s = g->from_rows[r];
			long double e;
			for (int f = 0; f < 10; f++)
				*field_of(&s, f) = in_type(*field_of(&s, f), sj->prec);
			e = error_at(&c, &s);
			climb(&c, &s, &e, steps);
			if (e > best_e) {
				best = s;
				best_e = e;
			}
			break;
		}
	}
	if (best_e >= 0) {
		climb(&c, &best, &best_e, steps);
		g->best[t] = best;
		g->found[t] = audit_norm(sj, &best);
	}
}

static void *worker(void *arg)
{
	search_t *g = arg;
	int t;
	while ((t = atomic_fetch_add(&g->next_subject, 1)) < nsubjects)
		if (!g->only || !strcmp(g->only, subjects[t].name))
			search_one(g, t);
	return NULL;
}

static int usage(void)
{
	fputs("usage: axisrot-audit search [--seed S] [--starts N] [--steps N] [--threads T] [--only NAME] [--from FILE] -o FILE\n",
	      stderr);
	return 2;
}

int cmd_search(int argc, char **argv)
{
	search_t g = {20261217, 4096, 625, NULL, 0, NULL, NULL, NULL, NULL, NULL, 0};
	const char *path = NULL;
	int nthreads = (int)sysconf(_SC_NPROCESSORS_ONLN);
	pthread_t tid[64];
	FILE *f;
	for (int a = 2; a < argc; a += 2) {
		const char *v = a + 1 < argc ? argv[a + 1] : NULL;
		char *end = NULL;
		if (!v)
			return usage();
		if (!strcmp(argv[a], "--seed"))
			g.seed = strtoull(v, &end, 0);
		else if (!strcmp(argv[a], "--starts"))
			g.starts = strtol(v, &end, 0);
		else if (!strcmp(argv[a], "--steps"))
			g.steps = strtol(v, &end, 0);
		else if (!strcmp(argv[a], "--threads"))
			nthreads = (int)strtol(v, &end, 0);
		else if (!strcmp(argv[a], "--only"))
			g.only = v;
		else if (!strcmp(argv[a], "--from"))
			g.from = v;
		else if (!strcmp(argv[a], "-o"))
			path = v;
		else
			return usage();
		if (end && *end)
			return usage();
	}
	if (!path || g.starts < 1 || g.steps < 0 || nthreads < 1 || nthreads > 64)
		return usage();
	if (g.only) {
		int found = 0;
		for (int t = 0; t < nsubjects; t++)
			found |= !strcmp(g.only, subjects[t].name);
		if (!found) {
			fprintf(stderr, "axisrot-audit: search --only: the audit measures no function named '%s'\n", g.only);
			return 2;
		}
	}
	if (g.from && !corpus_read_labelled(g.from, &g.from_rows, &g.nfrom, &g.from_labels))
		return 1;
	g.best = calloc((size_t)nsubjects, sizeof *g.best);
	g.found = malloc((size_t)nsubjects * sizeof *g.found);
	if (!g.best || !g.found) {
		fputs("axisrot-audit: out of memory\n", stderr);
		return 1;
	}
	for (int t = 0; t < nsubjects; t++)
		g.found[t] = -1;
	for (int t = 0; t < nthreads; t++)
		pthread_create(&tid[t], NULL, worker, &g);
	for (int t = 0; t < nthreads; t++)
		pthread_join(tid[t], NULL);
	f = fopen(path, "w");
	if (!f) {
		fprintf(stderr, "axisrot-audit: cannot write %s: %s\n", path, strerror(errno));
		free(g.best);
		free(g.found);
		return 1;
	}
	fprintf(f, "# Written by `axisrot-audit search --seed %llu --starts %ld --steps %ld%s%s%s%s`: for each "
		"function, type and style, the input of the largest normwise error its search found (docs/accuracy.md, "
		"domain searched).\n# function\ttype\tstyle\ta\tb\tc\tu\tv\tw\tx\ty\tz\ttheta\n",
		(unsigned long long)g.seed, g.starts, g.steps, g.only ? " --only " : "", g.only ? g.only : "",
		g.from ? " --from " : "", g.from ? g.from : "");
	for (int t = 0; t < nsubjects; t++) {
		const subject_t *sj = &subjects[t];
		const sample_t *s = &g.best[t];
		if (g.found[t] < 0)
			continue;
		fprintf(f, "%s\t%s\t%s\t%La\t%La\t%La\t%La\t%La\t%La\t%La\t%La\t%La\t%La\n", sj->name,
			type_names[sj->prec], sj->style, s->a, s->b, s->c, s->u, s->v, s->w, s->x, s->y, s->z, s->theta);
		printf("%-56s %-11s %-8s %.4Lg ulps\n", sj->name, type_names[sj->prec], sj->style, g.found[t]);
	}
	free(g.best);
	free(g.found);
	for (long r = 0; r < g.nfrom; r++)
		free(g.from_labels[r]);
	free(g.from_labels);
	free(g.from_rows);
	if (fclose(f) != 0) {
		fprintf(stderr, "axisrot-audit: cannot write %s\n", path);
		return 1;
	}
	return 0;
}

/* corpus_read, and where labels is not NULL each row's function, type and
   style, "name\ttype\tstyle", into (*labels)[row] (malloc'd) */
static int corpus_read_labelled(const char *path, sample_t **rows, long *n, char ***labels)
{
	FILE *f = fopen(path, "r");
	char line[2048];
	long cap = 0, lineno = 0;
	*rows = NULL;
	*n = 0;
	if (labels)
		*labels = NULL;
	if (!f) {
		fprintf(stderr, "%s: cannot read: %s\n", path, strerror(errno));
		return 0;
	}
	while (fgets(line, sizeof line, f)) {
		char *p = line, *end, *label_end;
		long double v[10];
		lineno++;
		if (line[0] == '#' || line[0] == '\n')
			continue;
		/* function, type, style: labels */
		for (int k = 0; k < 3 && p; k++)
			p = strchr(p, '\t') ? strchr(p, '\t') + 1 : NULL;
		label_end = p ? p - 1 : NULL;
		for (int k = 0; k < 10 && p; k++) {
			v[k] = strtold(p, &end);
			p = end != p && isfinite(v[k]) && (*end == '\t' || (k == 9 && (*end == '\n' || !*end))) ? end + 1 : NULL;
		}
		if (!p) {
			fprintf(stderr, "%s:%ld: expected a function, its type and style, and ten finite numbers, tab-separated\n",
				path, lineno);
			fclose(f);
			free(*rows);
			if (labels) {
				for (long i = 0; i < *n; i++)
					free((*labels)[i]);
				free(*labels);
			}
			return 0;
		}
		if (*n == cap) {
			sample_t *r = realloc(*rows, (size_t)(cap = 2 * cap + 64) * sizeof *r);
			char **l = labels ? realloc(*labels, (size_t)cap * sizeof *l) : NULL;
			if (!r || (labels && !l)) {
				fputs("axisrot-audit: out of memory\n", stderr);
				exit(1);
			}
			*rows = r;
			if (labels)
				*labels = l;
		}
		if (labels && !((*labels)[*n] = strndup(line, (size_t)(label_end - line)))) {
			fputs("axisrot-audit: out of memory\n", stderr);
			exit(1);
		}
		{
			sample_t *s = &(*rows)[(*n)++];
			s->a = v[0], s->b = v[1], s->c = v[2], s->u = v[3], s->v = v[4], s->w = v[5];
			s->x = v[6], s->y = v[7], s->z = v[8], s->theta = v[9];
		}
	}
	fclose(f);
	return 1;
}

int corpus_read(const char *path, sample_t **rows, long *n)
{
	return corpus_read_labelled(path, rows, n, NULL);
}
