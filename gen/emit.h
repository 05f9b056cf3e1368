/* emit -- the catalog of library functions, and their C text: each one
   built as a tree from the derivation, proved equal to its product, then
   printed */
#ifndef AXISROT_GEN_EMIT_H
#define AXISROT_GEN_EMIT_H

#include <stdio.h>

#include "derive.h"

typedef enum { STYLE_ACCURATE, STYLE_PAPER } style_t;
typedef enum { PREC_DOUBLE, PREC_FLOAT, PREC_LONG_DOUBLE, NPRECS } prec_id;

/* Write the library source for one precision.  banner is the first line's
   command.  verbose: print a "proved" line per function on stderr.
   Returns the number of functions that could not be proved (0 on success). */
int emit_c(FILE *out, derivation_t *d, prec_id prec, const char *banner, FILE *proof_log);

/* Parse "double", "float", "long-double"; -1 if none. */
int prec_lookup(const char *name);

#endif
