/* SPDX-License-Identifier: MIT */
/* bound -- a rigorous bound on the rounding error of a function's code:
   the expression graph it prints, each operation rounded to nearest in the
   type it is evaluated in, the libm calls within their stated error, over
   every input of the contract (scaled, exactly, so that the problem's scale
   is in [1, 2)); by first-order error terms kept apart per rounding, so that
   errors that cancel do, and a second-order remainder, both enclosed in
   affine arithmetic on boxes that a branch and bound refines until the
   bound is within a stated factor of what is attained at a box's centre */
#ifndef AXISROT_GEN_BOUND_H
#define AXISROT_GEN_BOUND_H

#include "build.h"

typedef struct {
	double libm_ulps[NPRECS];   /* the error of sin and cos of each type, in
				       ulps of the exact value: glibc's published
				       maxima on x86-64 by default */
	double hypot_ulps[NPRECS];  /* hypot's, the same way */
	int max_boxes;              /* the branch and bound's budget */
	double tolerance;           /* stop when the bound is within this factor of
				       the largest value found at a centre */
	double unit_tolerance;      /* the unit forms: |u^2 + v^2 + w^2 - 1| at most
				       this (2^-20) */
} bound_opts_t;

void bound_opts_default(bound_opts_t *o);

/* The tolerance and the budget the branch and bound takes in double-word
   (the accurate style in double and long double), where the bound is half
   an ulp and a few hundredths: a tenth of the tolerance's excess over 1,
   four times the budget */
double bound_dd_tolerance(const bound_opts_t *o);
long bound_dd_budget(const bound_opts_t *o);
/* the budget where the outputs depend on no position: a box costs less */
long bound_no_position_budget(const bound_opts_t *o);
/* The most the boxes of a function may cost in all, each its evaluations
   times the nodes evaluated times the noises: the Jacobians' budget is
   smaller. */
double bound_work_budget(void);

typedef struct {
	int supported;              /* 0: no bound (why says why) */
	const char *why;
	double norm;                /* proved normwise bound, ulps of the scale */
	double attained;            /* the first-order error at the worst centre:
				       the bound is at most this far from tight */
	int worst;                  /* the output it is attained at */
	double entry[FN_MAX_OUT];   /* each output's bound, ulps of its scale */
	int boxes;                  /* boxes evaluated */
} bound_t;

/* Where an output depends on the positions, its last rounding is counted
   apart: after an error of b ulps of the scale before it, in a format of
   p bits, it is at most bound_last_rounding(b, p) more (bound.c says why);
   bound_before_last(B, p) is the largest b with b + that at most B. */
double bound_last_rounding(double b, int p);
double bound_before_last(double B, int p);

/* The bound of c's code (built and proved). */
void fn_bound(const fn_ctx_t *c, const bound_opts_t *o, bound_t *b);
/* Can c's code be bounded?  If not, why says why. */
int fn_bound_supported(const fn_ctx_t *c, const bound_opts_t *o, const char **why);

#endif
