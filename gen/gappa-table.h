/* SPDX-License-Identifier: MIT */
/* gappa-table -- the Gappa scripts of the library's functions, written
   into a directory, each stating the bound a table certifies (or asking
   Gappa for its own) */
#ifndef AXISROT_GEN_GAPPA_TABLE_H
#define AXISROT_GEN_GAPPA_TABLE_H

#include "bound-table.h"
#include "gappa.h"

/* A table of certified bounds (docs/gappa.tsv): "function type style
   bound" rows, the bound in ulps of the scale. */
typedef struct {
	char name[64], type[32], style[16];
	double bound;
	int line, used;
} certified_row_t;
typedef struct {
	certified_row_t *r;
	int n;
} certified_t;

/* Read it; 0 after an error ("file:line: ..."). */
int certified_read(const char *file, certified_t *t);
/* c's row, or NULL. */
certified_row_t *certified_find(certified_t *t, const fn_ctx_t *c);
void certified_free(certified_t *t);

/* Write dir/NAME-TYPE-STYLE[-FACE].g for every function o selects that has
   a script.  certified: NULL (the goals are "in ?"), or a tsv table of
   "function type style bound" rows whose bound each script states; a
   function without a row is an error "certified:line: ...".  Returns 1 if
   every script was written. */
int gappa_write(const char *dir, const char *certified, derivation_t *d, const table_opts_t *o,
		const gappa_opts_t *g);

#endif
