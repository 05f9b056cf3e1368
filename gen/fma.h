/* SPDX-License-Identifier: MIT */
/* fma -- which products a printing fuses into the sums that read them.

   Where the code is printed with fma (the fast style in double, and what
   --fma asks for), a sum or difference that reads a product is printed
   fma(x, y, z): the product exact, the sum rounded once.  A product is
   fused only where every use of it is, so that it is never rounded on its
   own: then it has no statement, and each sum computes it again inside
   its fma (one instruction either way).  The printer (tree.c), the bound
   (bound.c), Gappa's scripts (gappa.c) and the FPCore (fpcore.c) all read
   this one plan, so that what is proved is what is printed. */
#ifndef AXISROT_GEN_FMA_H
#define AXISROT_GEN_FMA_H

#include "build.h"
#include "tree.h"

/* The plan of a printing whose uses[] (tree.c's count from the roots, an
   invariant operand of a loop's nodes counted twice) and variant[] (the
   nodes in a loop over points, or NULL) are given: side[i], for a sum or
   difference, is 1 where it fuses its first operand, a product, 2 its
   second, else 0; fused[m] is 1 for a product every use of which is fused.
   Products by a power of two (exact already), named nodes (which the code
   declares) and the roots are not fused. */
void fma_plan(const tree_t *t, const int *uses, const char *variant, signed char *side, char *fused);
/* The products fused in c's code as emit.c prints it (fused[] holds a
   byte a node): where c->fma, the plan of the plain printing, of every
   output, or of a fast derivative's plain outputs (its double-word part
   prints none: a node of it, fused[] 0 in that part, is one the plain
   part does not compute); a batch's around its loop.  None in the
   double-word styles. */
void fma_fused(const fn_ctx_t *c, char *fused);
/* The same for the code of output e alone: none where e is of a fast
   derivative's double-word part (as emit.c prints it). */
void fma_fused_output(const fn_ctx_t *c, int e, char *fused);

#endif
