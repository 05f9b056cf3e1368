/* SPDX-License-Identifier: MIT */
/* poly -- sparse multivariate polynomials with exact rational coefficients */
#ifndef AXISROT_GEN_POLY_H
#define AXISROT_GEN_POLY_H

#include <stdio.h>
#include <gmp.h>

#include "vars.h"

typedef struct {
	unsigned char e[NVARS];   /* exponent of each variable */
} mono_t;

typedef struct {
	mono_t m;
	mpq_t q;
} term_t;

/* Terms are kept sorted, largest monomial first (lexicographic in the
   order of enum var), with no zero coefficient and no repeated monomial. */
typedef struct {
	term_t *t;
	size_t n, alloc;
} poly_struct;
typedef poly_struct poly_t[1];
typedef poly_struct *poly_ptr;
typedef const poly_struct *poly_srcptr;

int mono_cmp(const mono_t *a, const mono_t *b);
int mono_divides(const mono_t *d, const mono_t *m);
int mono_is_one(const mono_t *m);

void poly_init(poly_ptr p);
void poly_clear(poly_ptr p);
void poly_set(poly_ptr p, poly_srcptr a);
void poly_swap(poly_ptr p, poly_ptr a);
void poly_zero(poly_ptr p);
void poly_set_si(poly_ptr p, long n);
void poly_set_q(poly_ptr p, const mpq_t q);
void poly_set_var(poly_ptr p, int var);
void poly_set_term(poly_ptr p, const mono_t *m, const mpq_t q);

void poly_add(poly_ptr p, poly_srcptr a, poly_srcptr b);
void poly_sub(poly_ptr p, poly_srcptr a, poly_srcptr b);
void poly_neg(poly_ptr p, poly_srcptr a);
void poly_mul(poly_ptr p, poly_srcptr a, poly_srcptr b);
/* The partial derivative in var. */
void poly_diff(poly_ptr p, poly_srcptr a, int var);
void poly_mul_q(poly_ptr p, poly_srcptr a, const mpq_t q);
void poly_mul_si(poly_ptr p, poly_srcptr a, long n);
void poly_mul_mono(poly_ptr p, poly_srcptr a, const mono_t *m);
void poly_pow_ui(poly_ptr p, poly_srcptr a, unsigned long k);

int poly_is_zero(poly_srcptr p);
int poly_is_const(poly_srcptr p);
int poly_equal(poly_srcptr a, poly_srcptr b);
int poly_deg(poly_srcptr p, int var);
/* Does variable var occur in p? */
int poly_has_var(poly_srcptr p, int var);

/* p = a with var replaced by s. */
void poly_subst(poly_ptr p, poly_srcptr a, int var, poly_srcptr s);
/* p = coefficient of var^k in a (a polynomial free of var). */
void poly_coeff(poly_ptr p, poly_srcptr a, int var, int k);
/* Rewrite var^2 as rhs until var occurs at most to the first power.  rhs
   must not contain var. */
void poly_reduce_square(poly_ptr p, poly_srcptr a, int var, poly_srcptr rhs);
/* If d divides a exactly, set q = a / d and return 1; else return 0 and
   leave q unspecified.  d must be non-zero. */
int poly_divexact(poly_ptr q, poly_srcptr a, poly_srcptr d);
/* Largest monomial dividing every term (the zero polynomial gives one). */
void poly_mono_gcd(mono_t *g, poly_srcptr p);
/* Divide every monomial by m, which must divide them all. */
void poly_div_mono(poly_ptr p, poly_srcptr a, const mono_t *m);

/* A hash of the terms, for memo tables. */
unsigned long poly_hash(poly_srcptr p);

/* Plain text: 2*u*v - w^2 + 1/3. */
void poly_fprint(FILE *out, poly_srcptr p);

#endif
