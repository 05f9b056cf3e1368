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
	bound_opts_t bound;
} table_opts_t;

/* Bound every selected function of the catalog and print the table, and
   if md is not NULL the same as markdown into md; returns the number of
   rows. */
int bound_table(FILE *out, FILE *md, derivation_t *d, const table_opts_t *o);
/* Compare the tsv table in file with the code: every row's fingerprint
   must be its function's, and every function the options select that can
   be bounded must have a row.  Each difference is reported as
   "file:line: ..."; returns their number (-1 if the file cannot be read). */
int bound_table_check(const char *file, derivation_t *d, const table_opts_t *o);

#endif
