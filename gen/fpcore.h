/* SPDX-License-Identifier: MIT */
/* fpcore -- the library's functions as FPCore 2.0 (fpbench.org), the
   exchange format of Herbie, FPTaylor and Daisy: one core per output of
   each function, type and style, the expression graph the code is printed
   from, with the contract's precondition */
#ifndef AXISROT_GEN_FPCORE_H
#define AXISROT_GEN_FPCORE_H

#include <stdio.h>

#include "bound-table.h"

/* Write the cores of every function o selects (o->banner: the command,
   for the first line); the functions with no core (batches) are listed in
   a comment.  Returns the number of cores. */
int fpcore_write(FILE *out, derivation_t *d, const table_opts_t *o);

#endif
