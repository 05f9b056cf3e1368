/* emit -- the catalog of library functions, and their C text: each one
   built as a tree from the derivation, proved equal to its product, then
   printed */
#ifndef AXISROT_GEN_EMIT_H
#define AXISROT_GEN_EMIT_H

#include <stdio.h>

#include "derive.h"
#include "prove.h"

typedef enum { STYLE_ACCURATE, STYLE_PAPER } style_t;
typedef enum { PREC_DOUBLE, PREC_FLOAT, PREC_LONG_DOUBLE, NPRECS } prec_id;

/* Write the library source for one precision.  banner is the first line's
   command.  log (or NULL) gets one line per function's proof.  Returns the
   number of functions that could not be proved (0 on success). */
int emit_c(FILE *out, derivation_t *d, prec_id prec, const char *banner, proof_log_t *log);

/* Parse "double", "float", "long-double"; -1 if none. */
int prec_lookup(const char *name);

#endif
