/* SPDX-License-Identifier: MIT */
/* measure.h -- what the audit (audit.c) lends its search (search.c): a
   subject's normwise error at one input, and the domains' samples. */
#ifndef AXISROT_AUDIT_MEASURE_H
#define AXISROT_AUDIT_MEASURE_H

#include <stdint.h>

#include "subjects.h"

/* The audit's random numbers (SplitMix64): the next of state r. */
typedef struct {
	uint64_t s;
} rng_t;
uint64_t audit_next(rng_t *r);

/* The normwise error of sj at in against the MPFR reference, in ulps of
   sj's type, as the audit's tables give it: -1 where it is not measured
   (sj's type cannot hold in, or AXISROT_ERANGE), infinity where sj
   returns another status. */
long double audit_norm(const subject_t *sj, const sample_t *in);

/* The same against ref's outputs at the inputs as sj saw them: ref
   computes sj's function in a wider type (audit_wider), so that this is
   the error to a few thousandths of an ulp, at a hundredth of the cost. */
long double audit_norm_against(const subject_t *sj, const subject_t *ref, const sample_t *in);

/* The accurate style's subject of sj's rotation in the next wider type
   (float: double, double: long double), or NULL: long double, the angles
   in degrees (a subject takes its sample's angle in radians). */
const subject_t *audit_wider(const subject_t *sj);

/* The domains: their number, and whether a search may start from them
   (the normal range's random domains); sample i of domain k drawn with
   seed. */
int audit_ndomains(void);
int audit_domain_starts(int k);
void audit_draw(sample_t *s, uint64_t seed, int k, long i);

#endif
