/* emit -- the library's C text: each function of the catalog, built and
   proved by build.c, printed with its checks */
#ifndef AXISROT_GEN_EMIT_H
#define AXISROT_GEN_EMIT_H

#include <stdio.h>

#include "build.h"

/* Write the library source for one precision.  banner is the first line's
   command.  log (or NULL) gets one line per function's proof.  Returns the
   number of functions that could not be proved (0 on success). */
int emit_c(FILE *out, derivation_t *d, prec_id prec, const char *banner, proof_log_t *log);

#endif
