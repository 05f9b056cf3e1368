/* SPDX-License-Identifier: MIT */
/* measure -- every error the suites measure, against its stated bound */
#include "measure.h"

#include <check.h>
#include <math.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>

#include "rng.h"

struct bound {
	const char *prec, *style, *fn, *what;
	double ulps;
};

static const struct bound bounds[] = {
#include "bounds.h"
	{NULL, NULL, NULL, NULL, 0}
};

/* a histogram: 1/64 ulp up to 16 ulps, then 1/32 of a binade */
#define NBINS 4096

struct metric {
	char key[128];
	const char *prec, *style, *fn, *what;
	long double max, bound;
	int has_bound;
	unsigned long count, bins[NBINS];
	metric_t *next;
};

#define NHASH 1024
static metric_t *table[NHASH];
static char context[1024];
static int context_iteration;

static int learning(void)
{
	static int mode = -1;
	if (mode < 0) {
		const char *e = getenv("AXISROT_MEASURE");
		mode = e && *e && *e != '0';
	}
	return mode;
}

static unsigned hash(const char *s)
{
	unsigned h = 2166136261u;
	while (*s)
		h = (h ^ (unsigned char)*s++) * 16777619u;
	return h;
}

metric_t *metric(const char *prec, const char *style, const char *fn, const char *what)
{
	char key[128];
	unsigned h;
	metric_t *m;
	snprintf(key, sizeof key, "%s|%s|%s|%s", prec, style, fn, what);
	h = hash(key) % NHASH;
	for (m = table[h]; m; m = m->next)
		if (strcmp(m->key, key) == 0)
			return m;
	m = calloc(1, sizeof *m);
	if (!m)
		ck_abort_msg("out of memory");
	strcpy(m->key, key);
	m->prec = prec, m->style = style, m->fn = fn, m->what = what;
	for (size_t i = 0; bounds[i].prec; i++)
		if (!strcmp(bounds[i].prec, prec) && !strcmp(bounds[i].style, style)
		    && !strcmp(bounds[i].fn, fn) && !strcmp(bounds[i].what, what)) {
			m->bound = bounds[i].ulps;
			m->has_bound = 1;
		}
	if (!m->has_bound && !learning())
		ck_abort_msg("no bound is stated in tests/bounds.h for %s", key);
	m->next = table[h];
	table[h] = m;
	return m;
}

static int bin_of(long double v)
{
	int b;
	if (!(v >= 0))
		return NBINS - 1;
	if (v < 16)
		return (int)(v * 64);
	b = 1024 + (int)(log2l(v / 16) * 32);
	return b < NBINS - 1 ? b : NBINS - 1;
}

static long double bin_top(int b)
{
	if (b < 1024)
		return (b + 1) / 64.0L;
	return 16 * exp2l((b - 1024 + 1) / 32.0L);
}

void measure_context(int iteration, const char *fmt, ...)
{
	va_list ap;
	context_iteration = iteration;
	va_start(ap, fmt);
	vsnprintf(context, sizeof context, fmt, ap);
	va_end(ap);
}

void measure(metric_t *m, long double v)
{
	if (isnan(v))
		v = INFINITY;
	m->count++;
	m->bins[bin_of(v)]++;
	if (v > m->max)
		m->max = v;
	if (!learning() && !(v <= m->bound))
		ck_abort_msg("%s: %.3Lg ulps > bound %.3Lg; replay: AXISROT_SEED=%llu AXISROT_ITERATION=%d;"
			     " %s", m->key, v, m->bound, (unsigned long long)rng_seed, context_iteration, context);
}

void measure_require(int ok, const char *what)
{
	if (!ok)
		ck_abort_msg("%s; replay: AXISROT_SEED=%llu AXISROT_ITERATION=%d; %s", what,
			     (unsigned long long)rng_seed, context_iteration, context);
}

static int by_key(const void *x, const void *y)
{
	return strcmp((*(metric_t *const *)x)->key, (*(metric_t *const *)y)->key);
}

void measure_report(FILE *out)
{
	metric_t *all[4096];
	size_t n = 0;
	for (int h = 0; h < NHASH; h++)
		for (metric_t *m = table[h]; m && n < 4096; m = m->next)
			all[n++] = m;
	qsort(all, n, sizeof all[0], by_key);
	for (size_t i = 0; i < n; i++) {
		metric_t *m = all[i];
		unsigned long seen = 0, want = m->count - m->count / 1000;
		int b = 0;
		for (; b < NBINS; b++) {
			seen += m->bins[b];
			if (seen >= want)
				break;
		}
		long double p = bin_top(b);
		if (p > m->max)
			p = m->max;
		fprintf(out, "measure|%s|%s|%s|%s|%.3Lg|%.3Lg|", m->prec, m->style, m->fn, m->what, m->max, p);
		if (m->has_bound)
			fprintf(out, "%.3g|%lu\n", (double)m->bound, m->count);
		else
			fprintf(out, "none|%lu\n", m->count);
	}
}
