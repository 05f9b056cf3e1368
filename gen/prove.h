/* SPDX-License-Identifier: MIT */
/* prove -- the identities `axisrot-gen verify` proves, exactly: one line
   each, "proved" or the remainder that is not zero */
#ifndef AXISROT_GEN_PROVE_H
#define AXISROT_GEN_PROVE_H

#include <stdio.h>

#include "derive.h"

typedef struct {
	FILE *out;           /* one line per identity, or NULL */
	int proved, failed;
	/* the first identity that failed, with the data file's line it comes
	   from (found by prove_zero through art, if set) */
	const article_t *art;
	const char *first_file;
	int first_line;
	char first_what[320];
} proof_log_t;

/* Count a failure; the first is kept with its place. */
void proof_log_fail(proof_log_t *log, const char *file, int line, const char *what);
/* Report the first failure of log as "file:line: message", if any. */
void proof_log_report(const proof_log_t *log, const char *fallback_file);

/* Report an identity: diff, normalized modulo rel, must be zero. */
void prove_zero(proof_log_t *log, const char *what, rat_srcptr diff, const rel_t *rel);

/* T T^-1 = I for each pair the data file names. */
void prove_inverses(proof_log_t *log, derivation_t *d);
/* The article's facts: rotations are orthogonal with det 1, M(theta)
   M(-theta) = I, the line is fixed, the unit form multiplied out on its own
   is the general form at L = 1, T_z T_xz <u,v,w> = (0,0,sqrt L), the
   composed rotations are the products of R_x, R_y, R_z. */
void prove_properties(proof_log_t *log, derivation_t *d);
/* Each formula of the published data file equals the derived entry;
   returns 0 if the file cannot be read (reported). */
int prove_published(proof_log_t *log, derivation_t *d, const char *file);

/* The derived entry that a published name denotes ("unit-line-matrix" 1,4;
   "line-point" 2 with j = 0), and the relations it holds under.  Returns 0
   for an unknown name. */
int derived_entry(rat_ptr out, const rel_t **rel, derivation_t *d, const char *name, int i, int j);

#endif
