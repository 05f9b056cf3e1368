/* SPDX-License-Identifier: MIT */
/* display -- expressions for people: the derivation's rational expressions
   (expanded) and the emitted code's trees (collected, as computed), in
   LaTeX or plain text */
#ifndef AXISROT_GEN_DISPLAY_H
#define AXISROT_GEN_DISPLAY_H

#include <stdio.h>

#include "rat.h"
#include "tree.h"

typedef enum { FMT_TEXT, FMT_LATEX } fmt_t;

/* An expression into a buffer, so that it can be measured and broken. */
typedef struct {
	char *s;
	size_t n, alloc;
} text_t;

void text_init(text_t *b);
void text_clear(text_t *b);
void text_add(text_t *b, const char *fmt, ...) __attribute__((format(printf, 2, 3)));

/* num / den with the numerator expanded (terms in the monomial order). */
void display_rat(text_t *b, rat_srcptr r, fmt_t fmt);
/* A tree node with every unnamed node inlined and every named node as its
   symbol; sym(name) gives the symbol's spelling for a name ("K" -> "K"). */
typedef const char *(*symbol_fn)(const char *name, fmt_t fmt);
void display_node(text_t *b, tree_t *t, int node, fmt_t fmt, symbol_fn sym);
/* The spelling of the code's named values (K, U, sh, ...): the name in
   text, its symbol in LaTeX. */
const char *display_symbol(const char *name, fmt_t fmt);
/* The named nodes the roots depend on, in the order they are computed:
   an array to free, of *count. */
int *display_named_deps(tree_t *t, const int *roots, int nroots, int *count);

/* Print "lhs = rhs" as LaTeX lines of an aligned block, breaking the right
   side at its top-level + and - signs where it is longer than width. */
void print_aligned_latex(FILE *out, const char *lhs, const char *rhs, int width);

#endif
