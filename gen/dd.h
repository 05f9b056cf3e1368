/* SPDX-License-Identifier: MIT */
/* dd -- the double-word arithmetic that the compensated evaluation of the
   accurate style prints its nodes with */
#ifndef AXISROT_GEN_DD_H
#define AXISROT_GEN_DD_H

#include <stdio.h>

/* Print the type and helpers named prefix ("axisrot__dd") for type
   ("double": exact products by fma; "long double": by Dekker's split),
   each function preceded by qualifier ("" or "__host__ __device__ "). */
void dd_print_helpers(FILE *out, const char *prefix, const char *type, const char *qualifier);

/* pi/n as the high (lo = 0) or low part of a double-word of p-bit parts,
   exactly, with the constants' suffix */
void print_pi_over(FILE *out, long n, int p, int lo, const char *suffix);

/* The sine and cosine helpers' error, for a type of p bits (53, 64): for
   every finite x, the double-words they return are within *err of sin x
   and cos x, their lo parts at most *lo; 0 (why says why) if the helpers
   are not the ones the analysis was written for. */
int dd_kernel_bound(int p, double *err, double *lo, const char **why);

#endif
