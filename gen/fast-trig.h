/* SPDX-License-Identifier: MIT */
/* fast-trig -- the fast style's sine and cosine in double, of radians and
   of degrees: one reduction for both, in plain arithmetic, printed and
   proved here */
#ifndef AXISROT_GEN_FAST_TRIG_H
#define AXISROT_GEN_FAST_TRIG_H

#include <stdio.h>

/* Print the helper HELPER + fast_trig_name(fma) (and its type HELPERsc
   and its rare arguments' HELPERsincos_rare), guarded; its polynomials
   by fma (as the fast style computes where fma is an instruction) or by
   products and sums apart (--no-fma): the two can be in one file.
   qualifier is "" or, say, "__host__ __device__ ", inline_word "static
   inline " or "static ". */
void fast_trig_print(FILE *out, const char *helper, const char *qualifier, const char *inline_word, int fma);
const char *fast_trig_name(int fma);    /* "sincos", "sincos_nofma" */

/* Its error, with fma or without, for 2^-27 <= |x| <= 2^19
   (FAST_TRIG_XMAX), where it computes them itself: its sine and cosine
   within the returned number of units 2^-53 of sin x and cos x; below,
   (x, 1), within 2^-55; beyond, and for infinities and NaN, libm's sin
   and cos.  Rounded up. */
double fast_trig_bound(int fma);

#define FAST_TRIG_XMAX 524288.0

/* The same for x in degrees: HELPER + fast_trig_deg_name(fma), which
   takes the sc type and rare helper the radians' print (guarded, so that
   both print them), and its error: its sine and cosine within the
   returned number of units 2^-53 of sin x and cos x (x in degrees), for
   every finite x; for infinities and NaN, NaN.  Rounded up. */
void fast_trig_deg_print(FILE *out, const char *helper, const char *qualifier, const char *inline_word, int fma);
const char *fast_trig_deg_name(int fma);    /* "fast_sincosd", "fast_sincosd_nofma" */
double fast_trig_deg_bound(int fma);

/* sin x and 1 - cos x for x in degrees, as HELPERsinvers_deg's type
   HELPERsv (which must be declared before): HELPER +
   fast_trig_sinvers_name(fma), from sin and cos of half the reduced
   angle, within fast_trig_half_deg_bound(fma) units 2^-53 each (the
   double angle and the quarter turns are deg-bound.c's to bound) */
void fast_trig_sinvers_print(FILE *out, const char *helper, const char *qualifier, const char *inline_word, int fma);
const char *fast_trig_sinvers_name(int fma);    /* "fast_sinvers_deg", "fast_sinvers_deg_nofma" */
double fast_trig_half_deg_bound(int fma);

/* beyond it, the helpers in degrees reduce x by fmod(x, 360) first */
#define FAST_TRIG_DMAX 33554432.0

#endif
