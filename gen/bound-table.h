/* SPDX-License-Identifier: MIT */
/* bound-table -- the proved bounds of the library's functions as a table
   (text, tsv, markdown), and the check that a tsv table still describes
   the code the generator emits (each row's fingerprint) */
#ifndef AXISROT_GEN_BOUND_TABLE_H
#define AXISROT_GEN_BOUND_TABLE_H

#include <stdio.h>

#include "bound.h"
#include "derive.h"

typedef enum { TABLE_TEXT, TABLE_TSV, TABLE_MARKDOWN } table_format_t;

typedef struct {
	table_format_t format;
	const char **only;      /* function names, or NULL for every one */
	int nonly;
	int types;              /* bit p: precision p (0: every one) */
	int styles;             /* bit s: style s (0: every one) */
	const char *banner;     /* the command, for the first line of tsv and markdown */
	const char *certified;  /* NULL, or the bounds Gappa certifies (docs/gappa.tsv),
				   a column of the markdown */
	const char *table;      /* NULL, or a tsv table (docs/bounds.tsv) whose rows are
				   printed instead of computed (their fingerprints are
				   bound_table_check's) */
	bound_opts_t bound;
} table_opts_t;

/* Do the options select fn in style s and precision p? */
int table_selects(const table_opts_t *o, const fn_spec_t *fn, int s, int p);
/* Bound every selected function of the catalog and print the table, and
   if md is not NULL the same as markdown into md; returns the number of
   rows. */
int bound_table(FILE *out, FILE *md, derivation_t *d, const table_opts_t *o);
/* The bound the tsv table in file proves for c's code, in *bound, if its
   row's fingerprint is c's (this very code, analysed with the default
   options); 0 if there is none. */
int bound_table_lookup(const char *file, const fn_ctx_t *c, double *bound);
/* Compare the tsv table in file with the code: every row's fingerprint
   must be its function's, and every function the options select that can
   be bounded must have a row.  Each difference is reported as
   "file:line: ..."; returns their number (-1 if the file cannot be read). */
int bound_table_check(const char *file, derivation_t *d, const table_opts_t *o);

#endif
