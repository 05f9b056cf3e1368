/* SPDX-License-Identifier: MIT */
/* measure.h -- every error the suites measure, in ulps, against the bound
   stated for it in bounds.h.  A value over its bound fails the test with
   the seed, the iteration and the inputs; a metric without a stated bound
   fails too.  AXISROT_MEASURE=1 fails nothing and reports all maxima (how
   the bounds were set: the measured maximum, rounded up). */
#ifndef AXISROT_TESTS_MEASURE_H
#define AXISROT_TESTS_MEASURE_H

#include <stdio.h>

typedef struct metric metric_t;

/* The metric (precision, style, function, what), created on first use. */
metric_t *metric(const char *prec, const char *style, const char *fn, const char *what);
/* Record one value. */
void measure(metric_t *m, long double ulps);
/* The inputs of the current sample, printed on failure (printf format;
   use %La for every value). */
void measure_context(int iteration, const char *fmt, ...) __attribute__((format(printf, 2, 3)));
/* A fact that must hold exactly (no bound to learn): when ok is 0, fail
   with what, the seed, the iteration and the inputs, even with
   AXISROT_MEASURE=1. */
void measure_require(int ok, const char *what);
/* One line per metric: "measure|prec|style|fn|what|max|p99.9|bound|count". */
void measure_report(FILE *out);

#endif
