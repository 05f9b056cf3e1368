/* tree -- the code the generator emits, as a hash-consed expression DAG in
   which every node also carries its exact symbolic value, so that what is
   printed is what is proved */
#ifndef AXISROT_GEN_TREE_H
#define AXISROT_GEN_TREE_H

#include <stdio.h>

#include "rat.h"

typedef enum {
	N_PARAM,    /* a function parameter; value: its symbol, if any */
	N_CONST,    /* a dyadic rational */
	N_ADD, N_SUB, N_MUL, N_DIV, N_NEG,
	N_CALL,     /* a libm call with one argument: sqrt, sin, cos, fabs */
	N_CALL2,    /* a libm call with two arguments: hypot */
	N_SCALE     /* 2^-e for e the binary exponent of max(|a|,|b|,|c|), clamped to
		       [-1020, 1020]: value sigma, a positive symbol */
} node_op;

typedef struct {
	node_op op;
	int a, b, c;          /* operands, -1 if none */
	char *text;           /* N_PARAM: its C name; N_CALL: the function */
	mpq_t q;              /* N_CONST */
	int has_value;
	rat_t value;          /* the exact value, normalized modulo the relations */
	char *name;           /* a name for the temporary, or NULL */
	int uses;             /* set by tree_print */
} node_t;

typedef struct {
	node_t *n;
	int count, alloc;
	const rel_t *rel;
	const char *ftype;    /* the evaluation type: "double", "long double" */
	const char *fsuffix;  /* libm suffix: "", "l" */
	const char *csuffix;  /* constant suffix: "", "L" */
	const char *cast;     /* NULL, or the type parameters are cast to */
	const char *helper;   /* prefix of the helper functions: "axisrot__" */
	int fma;              /* print x*y + z as fma(x, y, z) */
	/* compensated evaluation: NULL, or the prefix of the double-word type
	   and its helpers ("axisrot__dd", helpers "axisrot__dd_mul_qq"): every
	   node but the parameters, constants, libm calls and exact scalings
	   is computed as an unevaluated sum hi + lo, rounded once at the end */
	const char *dd;
	const char *ddtype;   /* its type: "axisrot__dd" */
	const char *variant;  /* while printing: the nodes that depend on the loop */
	int sincos_of;        /* while printing: the angle whose sincos is printed, or -1 */
	int failed;
} tree_t;

void tree_init(tree_t *t, const rel_t *rel, const char *ftype);
void tree_clear(tree_t *t);

int tree_param(tree_t *t, const char *cname, int var);     /* var < 0: no value */
int tree_const_si(tree_t *t, long n);
int tree_const_q(tree_t *t, const mpq_t q);
int tree_add(tree_t *t, int a, int b);
int tree_sub(tree_t *t, int a, int b);
int tree_mul(tree_t *t, int a, int b);
int tree_div(tree_t *t, int a, int b);
int tree_neg(tree_t *t, int a);
/* fn(a), whose value is declared: a symbol (var >= 0) that the caller
   defines, such as sin(theta/2) = sh.  For sqrt the declaration is checked:
   the square of the symbol must equal the argument. */
int tree_call(tree_t *t, const char *fn, int a, int var);
/* sqrt or hypot whose result is declared to be value: checked as above. */
int tree_call_valued(tree_t *t, const char *fn, int a, int b, rat_srcptr value);
int tree_scale(tree_t *t, int a, int b, int c);
/* Declare a node's value to be the given expression (checked: it must
   equal the computed value); used to name L as l^2.  Returns the node. */
int tree_declare(tree_t *t, int node, rat_srcptr value);
void tree_name(tree_t *t, int node, const char *name);

/* Print the statements that compute the roots: temporaries first, then
   "lhs[k] = expr;" for each root.  cast_out: NULL, or the type the result
   is rounded to. */
void tree_print(FILE *out, tree_t *t, const int *roots, char *const *lhs, int nroots,
		const char *indent, const char *cast_out);
/* The same in two parts, around a loop over points whose coordinates are
   the parameters named in loop[] (NULL-terminated): PRINT_INVARIANT prints
   the temporaries that do not depend on them (every one a per-point
   expression uses is made a temporary, so nothing invariant is left in the
   loop); PRINT_VARIANT prints the rest and the assignments. */
typedef enum { PRINT_INVARIANT, PRINT_VARIANT } print_part_t;
void tree_print_part(FILE *out, tree_t *t, const int *roots, char *const *lhs, int nroots,
		     const char *indent, const char *cast_out, const char *const *loop, print_part_t part);

#endif
