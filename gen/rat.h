/* SPDX-License-Identifier: MIT */
/* rat -- rational expressions over a monomial, and their normal forms
   modulo the side relations of the derivation */
#ifndef AXISROT_GEN_RAT_H
#define AXISROT_GEN_RAT_H

#include "poly.h"

/* num / den, where den is a monomial in symbols that are never zero where
   the expression is used (sqrt(u^2+v^2), sqrt(L), a scale factor). */
typedef struct {
	poly_t num;
	mono_t den;
} rat_struct;
typedef rat_struct rat_t[1];
typedef rat_struct *rat_ptr;
typedef const rat_struct *rat_srcptr;

/* Side relations: first each substitution var -> value, then each rule
   var^2 -> rhs, in order.  The rules' left sides are pure squares that are
   leading terms for one lexicographic order, so the result is a normal form:
   two expressions are equal modulo the relations iff their difference
   reduces to zero. */
#define REL_MAX 16
typedef struct {
	const char *name;
	int nsubst, nrules;
	int subst_var[REL_MAX];
	poly_t subst_val[REL_MAX];
	int rule_var[REL_MAX];
	poly_t rule_rhs[REL_MAX];
} rel_t;

/* The relations of the general form: cos^2 + sin^2 = 1 for every angle,
   r^2 = u^2 + v^2, l^2 = L = u^2 + v^2 + w^2. */
void rel_init_general(rel_t *rel);
/* The general relations with l = 1 and u^2 + v^2 + w^2 = 1. */
void rel_init_unit(rel_t *rel);
/* The general relations for the line through two points, where
   <u,v,w> = <d-a, e-b, f-c>. */
void rel_init_two_point(rel_t *rel);
void rel_clear(rel_t *rel);

void rat_init(rat_ptr r);
void rat_clear(rat_ptr r);
void rat_set(rat_ptr r, rat_srcptr a);
void rat_swap(rat_ptr r, rat_ptr a);
void rat_set_si(rat_ptr r, long n);
void rat_set_var(rat_ptr r, int var);
void rat_set_poly(rat_ptr r, poly_srcptr p);

void rat_add(rat_ptr r, rat_srcptr a, rat_srcptr b);
void rat_sub(rat_ptr r, rat_srcptr a, rat_srcptr b);
void rat_neg(rat_ptr r, rat_srcptr a);
void rat_mul(rat_ptr r, rat_srcptr a, rat_srcptr b);
/* r = a / b; b's numerator must be a single term.  Returns 0 (r unchanged)
   when it is not. */
int rat_div(rat_ptr r, rat_srcptr a, rat_srcptr b);
/* Substitute var by the expression s (whose denominator may be any
   monomial). */
void rat_subst(rat_ptr r, rat_srcptr a, int var, rat_srcptr s);

/* Reduce the numerator modulo rel and cancel common factors with the
   denominator: common variables, and squares of rule variables whose right
   side divides the numerator exactly. */
void rat_normalize(rat_ptr r, const rel_t *rel);
int rat_is_zero_mod(rat_srcptr a, const rel_t *rel);
int rat_equal_mod(rat_srcptr a, rat_srcptr b, const rel_t *rel);
int rat_is_const(rat_srcptr a);

void rat_fprint(FILE *out, rat_srcptr r);
/* The same, cut after max characters with the count of terms, for
   messages. */
void rat_fprint_short(FILE *out, rat_srcptr r, size_t max);

#endif
