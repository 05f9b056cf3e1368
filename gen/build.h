/* SPDX-License-Identifier: MIT */
/* build -- each function's code, as a tree built from the derivation and
   proved equal to its product */
#ifndef AXISROT_GEN_BUILD_H
#define AXISROT_GEN_BUILD_H

#include "catalog.h"
#include "derive.h"
#include "prove.h"
#include "tree.h"

/* outputs: a 4x4 matrix, or a point and its 3 x 10 Jacobian */
#define FN_MAX_OUT 128

typedef struct {
	derivation_t *d;
	const fn_spec_t *fn;
	style_t style;
	prec_id prec;
	const rel_t *rel;       /* general, unit or two-point */
	tree_t t;
	int bind[NVARS];
	int nout, rows, cols;   /* outputs: rows x cols matrix, or 3 (cols 0) */
	rat_t target[FN_MAX_OUT];   /* the product the code is built from */
	rat_t goal[FN_MAX_OUT];     /* what it must equal: the target, but for
				       the two-point form, where u = d - a, ... */
	int root[FN_MAX_OUT];
	int unsimplified;       /* built by build_unsimplified */
	int fma;                /* printed with fma (fma.h): fn_fma's default, or
				   the caller's choice */
	int cos_node;           /* the fast style's cos theta (-1: none) */
	int raw_K, raw_S;       /* 1 - cos theta and sin theta, unnormalized */
	int sigma, tau;         /* the direction's scales (-1: none) */
	int l_node;             /* sqrt(L) of the scaled direction (-1: none) */
	char *name;             /* axisrot_paper_line_matrixf */
} fn_ctx_t;

/* Build the code of fn in a style and precision, named name (NULL: the
   library's name); fn_release frees it. */
void fn_build(fn_ctx_t *c, derivation_t *d, const fn_spec_t *fn, style_t style, prec_id prec,
	      const char *name);
/* The value output e must have: its product's, in the style's terms (the
   accurate style's rotations are in sin and cos of theta/2). */
void fn_goal(rat_ptr want, const fn_ctx_t *c, int e);
void fn_release(fn_ctx_t *c);
/* Is output e a derivative that is not an entry of the rotation: an
   entry of dM/dtheta or of a matrix's derivative, or a column of a point's
   Jacobian but those in the point and P1 (entries of R and I - R)? */
int fn_output_derived(const fn_ctx_t *c, int e);
/* The role of the parameter a Jacobian's output e is a derivative in, or
   -1 (the point itself, or not a Jacobian) */
int fn_output_role(const fn_ctx_t *c, int e);
/* Output e's name in the emitted C: m[i][j], p[i], J[i][k] or D[k][i][j]. */
void fn_output_name(const fn_ctx_t *c, int e, char *buf, size_t size);
/* The output of that name, or -1. */
int fn_output_by_name(const fn_ctx_t *c, const char *name);
/* The data file's line of the product or matrix the function computes. */
int fn_data_line(const fn_ctx_t *c);
/* Every output's value must equal its product; one line in log (or NULL).
   Returns 1 if proved. */
int fn_prove(fn_ctx_t *c, proof_log_t *log);

#endif
