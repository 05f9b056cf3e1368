/* SPDX-License-Identifier: MIT */
/* article -- the step matrices and products of the article, read from the
   data file (gen/murray.txt) */
#ifndef AXISROT_GEN_ARTICLE_H
#define AXISROT_GEN_ARTICLE_H

#include "rat.h"

typedef struct {
	char *name, *section;
	int line;
	rat_t m[4][4];
} art_matrix_t;

/* One factor of a product: a matrix, and for R_x, R_y, R_z the angle that
   replaces the parameter t (-1 for none). */
typedef struct {
	int matrix, angle;
} art_factor_t;

typedef struct {
	char *name;
	int line, nfactors;
	art_factor_t *f;
} art_product_t;

/* The data file; every list grows as it is read (no fixed limit). */
typedef struct {
	const char *file;
	int lines;             /* the file's last line, for what is missing */
	int nmatrices, nproducts, ninverses;
	art_matrix_t *matrix;
	art_product_t *product;
	int (*inverse)[2], *inverse_line;
} article_t;

enum { ANGLE_THETA, ANGLE_ALPHA, ANGLE_BETA, ANGLE_GAMMA, NANGLES };

/* Read the data file; on error report file:line and return 0. */
int article_read(article_t *art, const char *file);
void article_clear(article_t *art);
int article_find_matrix(const article_t *art, const char *name);
int article_find_product(const article_t *art, const char *name);
/* The cosine and sine symbols of an angle. */
void angle_vars(int angle, int *cos_var, int *sin_var);
const char *angle_name(int angle);
/* The angle named name ("alpha"); -1 if none. */
int angle_lookup(const char *name);

/* out = the product, every entry normalized modulo rel. */
void article_multiply(rat_t out[4][4], const article_t *art, int product, const rel_t *rel);
/* out = the product of the last k factors of a product (k = nfactors: the
   whole product), normalized modulo rel: the article's partial products. */
void article_partial(rat_t out[4][4], const article_t *art, int product, int k, const rel_t *rel);
/* out = a * b, normalized. */
void matrix_mul(rat_t out[4][4], rat_t a[4][4], rat_t b[4][4], const rel_t *rel);
/* out = the matrix with t instantiated at angle (angle < 0: a copy). */
void matrix_at_angle(rat_t out[4][4], rat_t m[4][4], int angle);
void matrix_init(rat_t m[4][4]);
void matrix_clear(rat_t m[4][4]);

#endif
