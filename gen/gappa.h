/* SPDX-License-Identifier: MIT */
/* gappa -- a function's code as a Gappa script: the expression graph it
   prints, each operation rounded to nearest in its type, beside the same
   graph in exact arithmetic, and the goal that every output is within a
   bound of its exact value; so that an independent prover (Gappa,
   https://gappa.gitlabpages.inria.fr) certifies the bound, or finds one */
#ifndef AXISROT_GEN_GAPPA_H
#define AXISROT_GEN_GAPPA_H

#include <stdio.h>

#include "build.h"

typedef struct {
	double libm_ulps[NPRECS];   /* the error of sin and cos, as the bound's */
	double hypot_ulps[NPRECS];  /* hypot's */
	int split;                  /* pieces each direction component is split in */
	double unit_tolerance;      /* the unit forms: |u^2 + v^2 + w^2 - 1| at most
				       this (the bound's, bound.h) */
	int derivative_types;       /* bit p: the derivatives' scripts in precision
				       p; 0: in every one (--derivative-types) */
} gappa_opts_t;

void gappa_opts_default(gappa_opts_t *o);

/* The pieces a function's domain is cut in: the faces of the direction
   (its largest component in +-[1, 2]: u, v or w, and where the code is not
   symmetric in the direction, its sign: 3 or 6), or one if it has none or is a unit
   form (its direction about the unit sphere); 0 if it has no script (why
   says why). */
int gappa_faces(const fn_ctx_t *c, const gappa_opts_t *o, const char **why);
/* The face's name in file names: "u+", "w-", "v", or "" for the only one. */
const char *gappa_face_name(const fn_ctx_t *c, int face);
/* Is output e exact, a constant or a parameter (no script)? */
int gappa_entry_exact(const fn_ctx_t *c, int e);
/* The output's name in file names: "m01", "p2". */
void gappa_entry_name(const fn_ctx_t *c, int e, char *buf, size_t size);
/* Write the script of output e on one face: the nodes it depends on, and
   the goal that it is within bound ulps of its scale (the normwise bound),
   or, bound <= 0, Gappa's own enclosure ("in ?").  One output a script:
   Gappa's search is then both faster and tighter.  banner: the command,
   for the first line. */
void gappa_script(FILE *out, const fn_ctx_t *c, const gappa_opts_t *o, int face, int e, double bound,
		  const char *banner);

#endif
