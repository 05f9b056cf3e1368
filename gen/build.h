/* build -- the catalog of library functions, and each one's code as a
   tree built from the derivation and proved equal to its product */
#ifndef AXISROT_GEN_BUILD_H
#define AXISROT_GEN_BUILD_H

#include "derive.h"
#include "prove.h"
#include "tree.h"

typedef enum { STYLE_ACCURATE, STYLE_PAPER } style_t;
typedef enum { PREC_DOUBLE, PREC_FLOAT, PREC_LONG_DOUBLE, NPRECS } prec_id;

typedef enum {
	K_LINE_MATRIX, K_LINE_POINT, K_AXIS_MATRIX, K_AXIS_POINT, K_TWO_POINT,
	K_RX, K_RY, K_RZ, K_XYZ, K_ZYX, K_T_P1, K_T_XZ, K_T_Z
} kind_t;

typedef struct {
	const char *base;
	kind_t kind;
	int unit, status, both_styles;
	const char *section, *anchor, *summary;
	int batch;              /* 0; 1: n points as xyz triples; 2: three arrays */
} fn_spec_t;

extern const fn_spec_t fn_catalog[];
extern const int fn_count;
/* The function whose docs anchor is name ("unit-line-matrix"), or NULL. */
const fn_spec_t *fn_by_anchor(const char *name);

/* Parse "double", "float", "long-double"; -1 if none. */
int prec_lookup(const char *name);
const char *prec_type(prec_id p);       /* "long double" */
const char *prec_suffix(prec_id p);     /* "l" */
/* The type the style evaluates in: float's accurate style is double. */
const char *prec_eval(prec_id p, style_t style);

typedef struct {
	derivation_t *d;
	const fn_spec_t *fn;
	style_t style;
	prec_id prec;
	const rel_t *rel;       /* general, unit or two-point */
	tree_t t;
	int bind[NVARS];
	int nout, rows, cols;   /* outputs: rows x cols matrix, or 3 (cols 0) */
	rat_t target[16];       /* the product the code is built from */
	rat_t goal[16];         /* what it must equal: the target, but for the
				   two-point form, where u = d - a, ... */
	int root[16];
	int unsimplified;       /* built by build_unsimplified */
	char name[64];          /* axisrot_paper_line_matrixf */
	char dd[80];            /* the double-word prefix, if compensated */
} fn_ctx_t;

/* Build the code of fn in a style and precision; fn_release frees it. */
void fn_build(fn_ctx_t *c, derivation_t *d, const fn_spec_t *fn, style_t style, prec_id prec);
void fn_release(fn_ctx_t *c);
/* Every output's value must equal its product; one line in log (or NULL).
   Returns 1 if proved. */
int fn_prove(fn_ctx_t *c, proof_log_t *log);

#endif
