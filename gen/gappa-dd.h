/* SPDX-License-Identifier: MIT */
/* gappa-dd -- the accurate style's double-word code in a Gappa script.
   Gappa has no model of a double-word helper, so the script takes each
   helper's result as the exact operation on its operands plus an error of
   its own, a variable within the bound gen/dd-bound.c proves for the
   helper from its operands' magnitudes; these magnitudes are bounded here,
   in interval arithmetic over the script's box.  The sine and cosine
   helpers' error is the one dd_kernel_bound proves (dd.h), the degrees'
   the one deg-bound.h does.  Which nodes are double-words, and which of
   them are rounded to the type, is decided as the bound engine decides it
   (bound.c, engine_setup): as emit.c prints the code. */
#ifndef AXISROT_GEN_GAPPA_DD_H
#define AXISROT_GEN_GAPPA_DD_H

#include "build.h"

typedef struct {
	int on;                  /* the code evaluates in double-word */
	char *dd;                /* node i is a double-word value */
	unsigned char *rounded;  /* ... rounded once to the type: a plain
				    operation reads it, or an output (a
				    double-word helper reading it too reads
				    it before the rounding) */
	double *own;             /* its helper's own error at most own[i] (0:
				    exact); a sine's or cosine's, its error */
	unsigned char *relative; /* own[i] is its error relative to the exact
				    value (a square root of a sum of exact
				    squares that can be 0: T_z's r) */
} gappa_dd_t;

/* Does the function evaluate in double-word (the accurate style of a
   rotation in a type that has it)? */
int gappa_dd_applies(const fn_ctx_t *c);

/* The model of c's code on a box: lo[i], hi[i] bound each parameter and
   each difference P2 - P1 the script takes as an input; lm1 >= 0, a unit
   form's node of |d|^2 - 1, in [-delta, delta].  m->on is 0 where the
   code is not double-word (and nothing is allocated).  0 (why says why)
   where it cannot be modelled. */
int gappa_dd_init(gappa_dd_t *m, const fn_ctx_t *c, const double *lo, const double *hi, int lm1, double delta,
		  const char **why);
void gappa_dd_clear(gappa_dd_t *m);

#endif
