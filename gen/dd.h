/* SPDX-License-Identifier: MIT */
/* dd -- the double-word arithmetic that the compensated evaluation of the
   accurate style prints its nodes with */
#ifndef AXISROT_GEN_DD_H
#define AXISROT_GEN_DD_H

#include <stdio.h>

#include <gmp.h>
#include <mpfr.h>

#include "dd-bound.h"

/* Print the type and helpers named prefix ("axisrot__dd") for type
   ("double": exact products by fma; "long double": by Dekker's split),
   each function preceded by qualifier ("" or "__host__ __device__ "). */
void dd_print_helpers(FILE *out, const char *prefix, const char *type, const char *qualifier);

/* pi/n as a double-word of p-bit parts hi + lo (initialized to p bits),
   from pi/n to 4p bits */
void pi_over_split(long n, int p, mpfr_t hi, mpfr_t lo);

/* pi/n as the high (lo = 0) or low part of that double-word, exactly, with
   the constants' suffix */
void print_pi_over(FILE *out, long n, int p, int lo, const char *suffix);

/* The sine and cosine helpers' error, for a type of p bits (53, 64): for
   every finite x, the double-words they return are within *err of sin x
   and cos x, their lo parts at most *lo; 0 (why says why) if the helpers
   are not the ones the analysis was written for. */
int dd_kernel_bound(int p, double *err, double *lo, const char **why);

/* The kernel, sincos_table, on a double-word y + yl, |y + yl| <= R <= 1,
   |yl| <= l (the degrees' helpers' argument, no quarter turn): its sine
   and cosine, each within its e of the exact sin and cos of y + yl (m
   bounds that, l its lo part); 0 if the kernel's conditions fail. */
int dd_table_bound(double R, double l, int p, ddq_t *sin_r, ddq_t *cos_r);

#endif
