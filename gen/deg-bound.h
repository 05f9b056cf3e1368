/* SPDX-License-Identifier: MIT */
/* deg-bound -- the error of the helpers of angles in degrees, for every
   finite angle x, as the bound engine (bound.c) takes them: sinvers_deg's
   sin x and 1 - cos x, in double-word (dd.c) or in plain arithmetic
   (emit.c, print_degree_helpers), and sind's and cosd's sin x and cos x
   before their one rounding.  p is the significand's bits of the type
   they evaluate in (24, 53, 64); every bound is rounded up. */
#ifndef AXISROT_GEN_DEG_BOUND_H
#define AXISROT_GEN_DEG_BOUND_H

typedef struct {
	double s, v;    /* sinvers_deg: |s~ - sin x| <= s, |v~ - (1 - cos x)| <= v */
	double lo;      /* in double-word: their lo parts at most lo */
	double sc;      /* sind, cosd: sin x and cos x within sc before rounding
			   (the double-word ones), or the argument of libm's
			   sin and cos within sc of the exact one (the plain ones) */
	double sc_lo;   /* the double-word ones' lo parts at most sc_lo */
} deg_bound_t;

/* The double-word helpers; 0 (why says why) if they are not the ones the
   analysis was written for */
int deg_bound_dd(int p, deg_bound_t *b, const char **why);

/* The plain helpers, libm's sin and cos within libm_ulps ulps */
void deg_bound_plain(int p, double libm_ulps, deg_bound_t *b);

/* The fast style's sinvers_deg in double (fast-trig.c's), whose sin and
   cos of half the reduced angle are within half_err of the exact ones:
   into b->s and b->v, the rest of b as it was */
void deg_bound_fast_sinvers(double half_err, deg_bound_t *b);

/* The helpers as emit.c prints them for code that evaluates in p bits:
   sinvers_deg in double-word where dd_sinvers (the accurate style's
   double-word evaluation), else plain; sind and cosd the double-word ones
   where dd_sc (the type has them), else plain; 0 as deg_bound_dd */
int deg_bound_printed(int p, double libm_ulps, int dd_sinvers, int dd_sc, deg_bound_t *b, const char **why);

#endif
