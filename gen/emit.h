/* SPDX-License-Identifier: MIT */
/* emit -- C text: each function of the catalog and each product of the
   data file, built and proved by build.c, printed with its checks in the
   library's conventions or in the caller's */
#ifndef AXISROT_GEN_EMIT_H
#define AXISROT_GEN_EMIT_H

#include <stdio.h>

#include "build.h"

typedef struct {
	int library;            /* the library's own file: axisrot.h, paper_ names */
	const char *prefix;     /* of the function names; "axisrot_" */
	int types;              /* bit p: precision p */
	int styles;             /* bit s: style s */
	int forms;              /* bit 0: general, bit 1: unit; 0: everything */
	const char **only;      /* --only: the functions' names, or NULL */
	int nonly;
	const char **jacobian;  /* --jacobian: the functions to differentiate */
	int njacobian;
	int column_major;       /* m[j][i] holds row i, column j */
	int row_vectors;        /* v' = v M: the transpose of the article's M */
	int header_only;        /* one .h of static inline functions */
	int fma;                /* 0: fma where fn_fma says (the fast style in
				   double); 1 (--fma): in the accurate style's plain
				   arithmetic too; -1 (--no-fma): nowhere */
	int plain;              /* the accurate style without double-word arithmetic */
	int libm_trig;          /* the fast style's sin and cos from libm, not fast-trig.c's */
	const char *qualifier;  /* before each function, e.g. "__host__ __device__" */
	int unproved;           /* --unproved: proofs were not required */
	const char *bounds;     /* NULL, or the proved bounds (docs/bounds.tsv) each
				   comment states, where the row is the code's */
	const char *certified;  /* NULL, or the bounds Gappa certifies (docs/gappa.tsv) */
} emit_opts_t;

/* The library's defaults: everything, both styles, row-major, column
   vectors, as src/axisrot.h declares. */
void emit_opts_library(emit_opts_t *o);
/* A caller's defaults: every function, accurate style, double. */
void emit_opts_user(emit_opts_t *o);
/* Is the function selected by --only and --form (and, for the library,
   one of the catalog's)? */
int emit_selects(const emit_opts_t *o, const fn_spec_t *fn);

/* Write the source.  banner is the first line's command.  log (or NULL)
   gets one line per function's proof.  Returns the number of functions
   that could not be proved (0 on success). */
int emit_c(FILE *out, derivation_t *d, const emit_opts_t *o, const char *banner, proof_log_t *log);

#endif
