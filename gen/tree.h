/* SPDX-License-Identifier: MIT */
/* tree -- the code the generator emits: an expression graph, hash-consed
   so that common subexpressions are one node; beside it, each node's exact
   symbolic value, which the proofs read; and the print context that turns
   the graph into C and never writes back into it */
#ifndef AXISROT_GEN_TREE_H
#define AXISROT_GEN_TREE_H

/* the most pairs of sin and cos a printing declares (one per angle) */
#define TREE_MAX_TRIG 8

#include <stdio.h>

#include "catalog.h"
#include "rat.h"

typedef enum {
	N_PARAM,    /* a function parameter; value: its symbol, if any */
	N_CONST,    /* a dyadic rational */
	N_ADD, N_SUB, N_MUL, N_DIV, N_NEG,
	N_CALL,     /* a libm call with one argument: sqrt, sin, cos, fabs */
	N_CALL2,    /* a libm call with two arguments: hypot */
	N_SCALE     /* 2^-e for e the binary exponent of max(|a|,|b|,|c|), clamped to
		       the type's least: value a positive symbol, sigma or tau */
} node_op;

/* A node of the graph: an operation on earlier nodes. */
typedef struct {
	node_op op;
	int a, b, c;          /* operands, -1 if none; always earlier nodes */
	char *text;           /* N_PARAM: its C name; N_CALL: the function */
	mpq_t q;              /* N_CONST */
	char *name;           /* the builder's name for it ("K", "L"), or NULL */
} node_t;

/* What the proofs know of a node: its exact value, normalized modulo the
   relations. */
typedef struct {
	int known;
	rat_t value;
} value_t;

typedef struct {
	node_t *n;            /* the graph, in the order the nodes were made */
	value_t *v;           /* v[i]: the value of node i */
	int count, alloc;
	int *slot;            /* the interning hash table: node ids, -1 empty */
	size_t nslots;
	const rel_t *rel;
	int failed;           /* a declared value could not be proved */
} tree_t;

void tree_init(tree_t *t, const rel_t *rel);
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
/* fn(a, b) with no value: fmax, where only the scale it feeds is used. */
int tree_call2(tree_t *t, const char *fn, int a, int b);
/* fn(a) whose value is declared, unchecked: for sin and cos, whose value is
   a symbol of its own (the caller has matched the argument). */
int tree_call_declared(tree_t *t, const char *fn, int a, rat_srcptr value);
/* The power of two that scales (a, b, c), whose value is the positive
   symbol var (sigma, tau): it must cancel from what is proved. */
int tree_scale(tree_t *t, int a, int b, int c, int var);
/* The same, but never below 1: it scales tiny positions up, and leaves the
   others as they are (printed as the helper scale_up). */
int tree_scale_up(tree_t *t, int a, int b, int c, int var);
/* Declare a node's value to be the given expression (checked: it must
   equal the computed value); used to name L as l^2.  Returns the node. */
int tree_declare(tree_t *t, int node, rat_srcptr value);
void tree_name(tree_t *t, int node, const char *name);
/* The node's value, or NULL if it has none. */
rat_srcptr tree_value(const tree_t *t, int node);
/* Do nodes x of s and y of t compute the same expression of the same
   parameters?  (Structure, not value: for calls whose value is declared.) */
int tree_same(const tree_t *s, int x, const tree_t *t, int y);
/* The nodes root depends on, root included: an array of t->count flags,
   which the caller frees.  trig_args 0: not through the arguments of sin
   and cos (what sees an angle only through them). */
unsigned char *tree_cone(const tree_t *t, int root, int trig_args);
/* Is n a scale or a constant +-2^k: is a product by it exact (barring
   overflow and underflow)? */
int tree_is_power_of_two(const node_t *n);
/* Is fn sin_deg or vers_deg, the pair of one degree helper call? */
int tree_is_degree_pair(const char *fn);
/* Is n a sine or cosine of an angle: in radians (sin, cos), in degrees
   (sind, cosd, and sinvers_deg's sin_deg and vers_deg, 1 - cos)? */
int tree_is_trig(const node_t *n);
/* Is node i component k (0, 1, 2) of the direction of the line through
   two points, P2 - P1 (d - a, e - b, f - c)?  k, or -1. */
int tree_direction_difference(const tree_t *t, int i);
/* Does node i read an operand whose flag[] is set (a double-word, for a
   plain operation: which no code printed does)? */
int tree_reads(const tree_t *t, int i, const char *flag);
/* Is node i a * a + b * b, a and b parameters or parameters scaled by
   powers of two (exact, barring overflow and underflow)?  Its a and b. */
int tree_sum_of_squares(const tree_t *t, int i, int *a, int *b);
/* A batch's point, the parameters its loop reads (NULL-terminated) */
extern const char *const tree_batch_loop[];
/* The nodes that depend on the parameters named in loop[] (NULL-
   terminated): a loop's per-point part, 1 each, which the caller frees */
char *tree_loop_variant(const tree_t *t, const char *const *loop);

/* How a tree is printed as C, and what printing needs to remember between
   its parts: the names of temporaries, the uses of nodes. */
typedef struct {
	const prec_t *eval;   /* the type the expressions are evaluated in */
	const char *cast;     /* NULL, or the type parameters are cast to */
	const char *helper;   /* prefix of the helper functions: "axisrot__" */
	int fma;              /* print x*y + z as fma(x, y, z), as fma.h plans */
	/* compensated evaluation: NULL, or the prefix of the double-word type
	   and its helpers ("axisrot__dd", helpers "axisrot__dd_mul_qq"): every
	   node but the parameters, constants, libm calls and exact scalings
	   is computed as an unevaluated sum hi + lo, rounded once at the end */
	const char *dd;
	/* with dd: sin and cos plain (libm's, or fast_trig's), the rest in
	   double-word */
	int plain_trig;
	/* sin and cos of radians, plain, by the helper HELPERsincos, one
	   reduction for both (the fast style in double: fast-trig.c), its
	   polynomials by fma or not (fast_trig_name) */
	int fast_trig, fast_trig_fma;
	/* NULL, or for each node the name another printing of the same tree
	   gave it, in the same function before this one (NULL: none), from
	   tree_reused_names: those this printing reads as they are */
	char **reuse;
	const char *suffix;   /* appended to the names of this printing's named temporaries */
	/* the state of one function's printing */
	const tree_t *t;
	char **names;         /* each temporary's name */
	int *uses;
	signed char *side;    /* with fma: fma.h's plan of the part printed */
	char *fused;
	int temps;            /* t0, t1, ... given so far */
	/* while printing: the angles whose sincos is printed, one pair each
	   (trig, trig2, trig3, ...) */
	int trig_of[TREE_MAX_TRIG], ntrig;
} print_ctx_t;

void print_ctx_init(print_ctx_t *p, const tree_t *t, const prec_t *eval);
/* The name of the k-th pair of sin and cos printed: "trig", "trig2", ...
   (buf holds 16 bytes). */
const char *tree_trig_name(int k, char *buf);
/* The temporaries that printing from declared and that to, of the same
   tree, would compute in the same plain arithmetic (parameters, exact
   scalings, libm's calls): to's reuse, freed by print_ctx_clear. */
char **tree_reused_names(const print_ctx_t *from, const print_ctx_t *to);
/* Is node id a double-word value where the accurate style evaluates in
   double-word and there is no loop over points? */
int tree_dd_node(const tree_t *t, int id);
/* The same where sin and cos are libm's, plain (a fast derivative's
   double-word part). */
int tree_dd_node_plain_trig(const tree_t *t, int id);
void print_ctx_clear(print_ctx_t *p);
/* The plan (fma.h) of a printing with fma of the roots, plain (not in
   double-word), around a loop over the points whose coordinates loop[]
   names (NULL-terminated; none: {NULL}): what the bound, Gappa and the
   FPCore read of it. */
void tree_fma_plan(const tree_t *t, const int *roots, int nroots, const char *const *loop, signed char *side,
		   char *fused);

/* Print the statements that compute the roots: temporaries first, then
   "lhs[k] = expr;" for each root, one statement a line.  cast_out: NULL,
   or the type the result is rounded to. */
void tree_print(FILE *out, print_ctx_t *p, const int *roots, char *const *lhs, int nroots,
		const char *indent, const char *cast_out);
/* The same in two parts, around a loop over points whose coordinates are
   the parameters named in loop[] (NULL-terminated): PRINT_INVARIANT prints
   the temporaries that do not depend on them (every one a per-point
   expression uses is made a temporary, so nothing invariant is left in the
   loop); PRINT_VARIANT prints the rest and the assignments. */
typedef enum { PRINT_INVARIANT, PRINT_VARIANT } print_part_t;
void tree_print_part(FILE *out, print_ctx_t *p, const int *roots, char *const *lhs, int nroots,
		     const char *indent, const char *cast_out, const char *const *loop, print_part_t part);

#endif
