/* SPDX-License-Identifier: MIT */
/* catalog -- the library's functions as data: one row per function, read
   by everything that lists them (the emitters, the header, the docs, the
   tests' and the benchmark's tables); and the precisions they come in */
#ifndef AXISROT_GEN_CATALOG_H
#define AXISROT_GEN_CATALOG_H

#include <stdio.h>

#include "article.h"

/* accurate: double-word, about half an ulp; paper: the article's formulas
   as published; fast: the accurate style's rewrites in plain arithmetic */
typedef enum { STYLE_ACCURATE, STYLE_PAPER, STYLE_FAST, NSTYLES } style_t;
#define STYLE_BIT(s) (1u << (s))
#define STYLES_BOTH (STYLE_BIT(STYLE_ACCURATE) | STYLE_BIT(STYLE_PAPER))
#define STYLES_ALL (STYLES_BOTH | STYLE_BIT(STYLE_FAST))

typedef enum { PREC_DOUBLE, PREC_FLOAT, PREC_LONG_DOUBLE, NPRECS } prec_id;

typedef struct {
	const char *option;     /* on the command line: "long-double" */
	const char *type;       /* in C: "long double" */
	const char *suffix;     /* of libm's and the library's names: "l" */
	const char *csuffix;    /* of constants: "L" */
	const char *limits;     /* the prefix of its <float.h> macros: "LDBL" */
	prec_id accurate_eval;  /* the type the accurate style evaluates in */
	int bits;               /* of the significand */
	int scale_min;          /* the least exponent the direction scale takes */
	int double_word;        /* the accurate style is double-word arithmetic */
} prec_t;

extern const prec_t precs[NPRECS];
/* The precision named on the command line; NULL if none. */
const prec_t *prec_by_option(const char *option);
/* The type a style evaluates in. */
const prec_t *prec_eval(prec_id p, style_t style);
const char *style_name(style_t s);        /* "accurate" */
/* The style of a name ("accurate", "paper", "fast"); -1 if none. */
int style_by_name(const char *name);
/* The infix of a style's names: "", "paper_", "fast_". */
const char *style_infix(style_t s);

/* How a function's code is built from its product. */
typedef enum {
	BUILD_ROTATION,   /* about a line or an axis: the two styles' forms on
			     1 - cos theta and sin theta */
	BUILD_ENTRIES     /* each entry as its polynomial over its denominator */
} build_t;

typedef enum { FORM_NONE, FORM_GENERAL, FORM_UNIT } form_t;
/* SHAPE_JACOBIAN: the point p[3] and its derivatives J[3][n] in its n
   scalar parameters, in their order */
/* SHAPE_MATRIX_DERIV: a matrix m and its derivatives D[n] in its n
   parameters (axisrot-gen c --jacobian) */
typedef enum { SHAPE_MATRIX4, SHAPE_MATRIX3, SHAPE_POINT, SHAPE_JACOBIAN, SHAPE_MATRIX_DERIV } shape_t;
typedef enum { BATCH_NONE, BATCH_AOS, BATCH_SOA } batch_t;

/* The input checks of a function that returns a status. */
typedef enum {
	CHECK_NONE,        /* void: the caller is trusted */
	CHECK_DIRECTION,   /* finite inputs; <u,v,w> = 0: EZERO */
	CHECK_TWO_POINTS,  /* finite inputs; P1 = P2: EZERO */
	CHECK_XZ           /* finite inputs; u = v = 0: EPARALLEL (EZERO if w = 0) */
} check_t;

/* The roles of parameters, by name: x y z (the point), a b c (P1), d e f
   (P2), u v w (the direction), theta alpha beta gamma (angles). */
typedef enum { ROLE_POINT, ROLE_LINE_POINT, ROLE_SECOND_POINT, ROLE_DIRECTION, ROLE_ANGLE } role_t;

typedef struct {
	const char *name;
	role_t role;
	int var;            /* its symbol; for an angle, its cosine's */
} param_t;

/* The parameter named name; NULL if none. */
const param_t *param_by_name(const char *name);

#define FN_MAX_PARAMS 16

typedef struct fn_spec {
	const char *name;      /* line_matrix: axisrot_[paper_]line_matrix[f|l] */
	const char *product;   /* the data file's product it computes ("line"), */
	const char *matrix;    /* or one of its matrices ("T_xz", "R_x") */
	const char *angle;     /* the angle that R_x's t becomes ("alpha") */
	build_t build;
	form_t form;
	shape_t shape;
	batch_t batch;         /* n points at once: shape is a point's */
	const char *params;    /* the scalar parameters, in order: "a b c u v w theta" */
	unsigned styles;       /* STYLE_BIT()s */
	check_t check;
	const char *section;   /* of the article: "section 6" */
	const char *anchor;    /* of docs/derivation.md, or NULL */
	const char *group;     /* where src/axisrot.h.in declares it */
	const char *summary;   /* one sentence, for comments and docs */
	int degrees;           /* its angles in degrees, reduced exactly */
	const char *derivative; /* a matrix's derivative in this parameter ("theta") */
	const struct fn_spec *jacobian_of;   /* --jacobian: the function differentiated */
	int user;              /* a product of the data file outside the catalog */
} fn_spec_t;

extern const fn_spec_t fn_catalog[];
extern const int fn_count;

/* A derivative: a Jacobian, a matrix's derivatives, or dM/dtheta? */
int fn_is_derivative(const fn_spec_t *fn);
/* Does it compute a point (a point, or a point and its Jacobian)? */
int fn_is_point(const fn_spec_t *fn);
/* Is its style in prec evaluated in double-word arithmetic, each output
   rounded once?  The accurate style of the rotations about an axis or a
   line, and of R_x, R_y, R_z (in radians), their products (xyz, zyx)
   and T_xz, in a type that has a double-word form (double, long
   double). */
int fn_double_word(const fn_spec_t *fn, style_t style, prec_id prec);
/* Does the code of a style in prec fuse products into the sums that read
   them, as fma (fma.h), unless the caller says otherwise?  The fast style
   evaluated in double (float's too): one instruction from x86-64-v3 and
   ARMv8 on, libm's fma where there is none, the same bits either way.
   Not long double, where no x86-64 has it. */
int fn_fma(style_t style, prec_id prec);
/* Is it a fast derivative whose outputs but the rotation's entries and the
   point are computed from the same graph in double-word, printed apart
   (emit.c), in a type that has a double-word form? */
int fn_fast_double_word_part(const fn_spec_t *fn, style_t style, prec_id prec);
/* Its outputs as C parameters, each of type type ("T" in a signature
   template): "double m[4][4]", "double p[3], double J[3][10]"; type NULL:
   "m[4][4]". */
void fn_outputs(const fn_spec_t *fn, const char *type, char *buf, size_t size);

/* The function named name ("line_matrix_unit"), or NULL. */
const fn_spec_t *fn_by_name(const char *name);
/* The first function whose derivation anchor is anchor, or NULL. */
const fn_spec_t *fn_by_anchor(const char *anchor);
/* Its scalar parameters' names, split: returns the count. */
int fn_params(const fn_spec_t *fn, const char *names[FN_MAX_PARAMS]);
/* Does it take a parameter of this role? */
int fn_has_role(const fn_spec_t *fn, role_t role);
/* The signature's code for the tests' tables: the shape, then a letter a
   group of parameters: X point, L P1, Q P2, D direction, A angle, G angle
   in degrees ("M4_LDA", "P3_XLDA", "AOS_LDA", "M4_LDG").  buf holds at least 24 bytes. */
void fn_signature(const fn_spec_t *fn, char *buf);
/* The catalog's names, separated by sep (for messages and help). */
void fn_print_names(FILE *out, const char *sep);
/* The same, separated by commas, in lines of at most width columns. */
void fn_print_names_wrapped(FILE *out, const char *indent, int width);

/* A product of the data file that no row computes becomes a function of
   its own, named after it: its free parameters in alphabetical order,
   angles first (alpha, beta, gamma, theta; a, b, c, ...).  Returns 0 with
   a file:line error when the product cannot be a function. */
struct derivation;
int fn_user_products(struct derivation *d, fn_spec_t **out, int *count);
void fn_user_products_free(fn_spec_t *fns, int count);

#endif
