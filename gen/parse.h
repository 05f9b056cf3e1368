/* SPDX-License-Identifier: MIT */
/* parse -- expressions of the data files: rationals, symbols, + - * / ^ */
#ifndef AXISROT_GEN_PARSE_H
#define AXISROT_GEN_PARSE_H

#include "rat.h"

/* Parse text (one expression, nothing after it) into r.  On error report
   "file:line: message" and return 0.  A divisor must be a single term. */
int parse_expr(rat_ptr r, const char *text, const char *file, int line);

/* Names that expand to an expression (for the published formulas'
   K = 1 - C, L = l^2), looked up before the symbols; at most 16. */
void parse_define(const char *name, rat_srcptr value);
void parse_clear_defines(void);

#endif
