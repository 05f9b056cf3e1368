/* SPDX-License-Identifier: MIT */
/* article -- the step matrices and products of the article, read from the
   data file (gen/murray.txt) */
#define _POSIX_C_SOURCE 200809L   /* getline */
#include "article.h"

#include <ctype.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "parse.h"
#include "util.h"

static const char *const angle_names[NANGLES] = {"theta", "alpha", "beta", "gamma"};

void angle_vars(int angle, int *cos_var, int *sin_var)
{
	static const int vars[NANGLES][2] = {
		{V_C, V_S}, {V_Ca, V_Sa}, {V_Cb, V_Sb}, {V_Cg, V_Sg},
	};
	*cos_var = vars[angle][0];
	*sin_var = vars[angle][1];
}

const char *angle_name(int angle)
{
	return angle_names[angle];
}

int angle_lookup(const char *name)
{
	for (int a = 0; a < NANGLES; a++)
		if (strcmp(name, angle_names[a]) == 0)
			return a;
	return -1;
}

void matrix_init(rat_t m[4][4])
{
	for (int i = 0; i < 4; i++)
		for (int j = 0; j < 4; j++)
			rat_init(m[i][j]);
}

void matrix_clear(rat_t m[4][4])
{
	for (int i = 0; i < 4; i++)
		for (int j = 0; j < 4; j++)
			rat_clear(m[i][j]);
}

int article_find_matrix(const article_t *art, const char *name)
{
	for (int i = 0; i < art->nmatrices; i++)
		if (strcmp(art->matrix[i].name, name) == 0)
			return i;
	return -1;
}

int article_find_product(const article_t *art, const char *name)
{
	for (int i = 0; i < art->nproducts; i++)
		if (strcmp(art->product[i].name, name) == 0)
			return i;
	return -1;
}

/* Split s at white space into words: an array to free, of *n. */
static char **split(char *s, int *n)
{
	char **word = NULL;
	*n = 0;
	for (char *p = strtok(s, " \t\r\n"); p; p = strtok(NULL, " \t\r\n")) {
		word = xrealloc(word, (size_t)(*n + 1) * sizeof *word);
		word[(*n)++] = p;
	}
	return word;
}

static int read_factor(article_t *art, art_factor_t *f, char *word, int line)
{
	char *paren = strchr(word, '(');
	f->angle = -1;
	f->matrix = -1;
	if (paren) {
		char *close = strchr(paren, ')');
		if (!close || close[1]) {
			error_at(art->file, line, "expected NAME(angle), got '%s'", word);
			return 0;
		}
		*paren = *close = 0;
		f->angle = angle_lookup(paren + 1);
		if (f->angle < 0) {
			error_at(art->file, line, "unknown angle '%s' (theta, alpha, beta or gamma)", paren + 1);
			return 0;
		}
	}
	f->matrix = article_find_matrix(art, word);
	if (f->matrix < 0) {
		error_at(art->file, line, "unknown matrix '%s'", word);
		return 0;
	}
	return 1;
}

/* The symbols a matrix of the data file may use: not those the generator
   makes for itself (X = x - a, sh = sin(theta/2), the scale sigma, t). */
static void check_symbols(rat_srcptr r, const char *text, const char *file, int line)
{
	static const int own[] = {V_X, V_Y, V_Z, V_sh, V_ch, V_sigma, V_tau, V_kappa, V_t};
	for (size_t k = 0; k < sizeof own / sizeof own[0]; k++) {
		int used = r->den.e[own[k]] != 0;
		for (size_t t = 0; t < r->num->n; t++)
			used |= r->num->t[t].m.e[own[k]] != 0;
		if (used)
			error_at(file, line, "the symbol %s in '%s' is the generator's own; a matrix may use "
				 "x y z a b c d e f u v w r l C S Ca Sa Cb Sb Cg Sg Ct St", var_name(own[k]), text);
	}
}

/* Does the quoted label that begins at word 2 end at the last word? */
static int label_closed(char **word, int n)
{
	size_t len = strlen(word[n - 1]);
	return word[n - 1][len - 1] == '"' && (n > 3 || len > 1);
}

/* The section label: the quoted words after the name, rejoined. */
static char *section_label(char **word, int n)
{
	size_t len = 1;
	char *label, *end;
	for (int k = 2; k < n; k++)
		len += strlen(word[k]) + 1;
	label = xcalloc(len, 1);
	for (int k = 2; k < n; k++) {
		if (k > 2)
			strcat(label, " ");
		strcat(label, word[k]);
	}
	memmove(label, label + 1, strlen(label));    /* the opening quote */
	end = strchr(label, '"');
	if (end)
		*end = 0;
	return label;
}

int article_read(article_t *art, const char *file)
{
	FILE *in = fopen(file, "r");
	char *buf = NULL;
	size_t cap = 0;
	int line = 0, start_errors = error_count();
	int cur = -1, row = 0;
	memset(art, 0, sizeof *art);
	art->file = file;
	if (!in) {
		error_at(NULL, 0, "cannot open %s", file);
		return 0;
	}
	while (getline(&buf, &cap, in) >= 0) {
		char **word, *hash = strchr(buf, '#');
		int n;
		line++;
		if (hash)
			*hash = 0;
		word = split(buf, &n);
		if (n == 0) {
			free(word);
			continue;
		}
		if (cur >= 0) {
			art_matrix_t *m = &art->matrix[cur];
			if (strcmp(word[0], "end") == 0) {
				if (row != 4)
					error_at(file, line, "matrix %s has %d rows, expected 4", m->name, row);
				cur = -1;
			} else if (n != 4 || row == 4) {
				error_at(file, line, "expected a row of 4 entries or 'end', got %d %s", n,
					 row == 4 ? "after 4 rows" : "entries");
			} else {
				for (int j = 0; j < 4; j++)
					if (parse_expr(m->m[row][j], word[j], file, line))
						check_symbols(m->m[row][j], word[j], file, line);
				row++;
			}
		} else if (strcmp(word[0], "matrix") == 0 && n >= 2) {
			art_matrix_t *m;
			if (article_find_matrix(art, word[1]) >= 0)
				error_at(file, line, "matrix %s defined twice (first at line %d)", word[1],
					 art->matrix[article_find_matrix(art, word[1])].line);
			art->matrix = xrealloc(art->matrix, (size_t)(art->nmatrices + 1) * sizeof *art->matrix);
			cur = art->nmatrices++;
			m = &art->matrix[cur];
			m->name = xstrdup(word[1]);
			m->line = line;
			m->section = n > 2 && word[2][0] == '"' ? section_label(word, n) : xstrdup("");
			if (n > 2 && (word[2][0] != '"' || !label_closed(word, n)))
				error_at(file, line, "matrix %s: the section label must be one quoted text, "
					 "as in \"section 2\"", word[1]);
			matrix_init(m->m);
			row = 0;
		} else if (strcmp(word[0], "inverse") == 0 && n == 3) {
			int a = article_find_matrix(art, word[1]);
			int b = article_find_matrix(art, word[2]);
			if (a < 0 || b < 0) {
				error_at(file, line, "unknown matrix '%s'", a < 0 ? word[1] : word[2]);
			} else {
				art->inverse = xrealloc(art->inverse, (size_t)(art->ninverses + 1) * sizeof *art->inverse);
				art->inverse_line = xrealloc(art->inverse_line,
							     (size_t)(art->ninverses + 1) * sizeof *art->inverse_line);
				art->inverse[art->ninverses][0] = a;
				art->inverse[art->ninverses][1] = b;
				art->inverse_line[art->ninverses++] = line;
			}
		} else if (strcmp(word[0], "product") == 0 && n >= 4 && strcmp(word[2], "=") == 0) {
			art_product_t *p;
			if (article_find_product(art, word[1]) >= 0) {
				error_at(file, line, "product %s defined twice (first at line %d)", word[1],
					 art->product[article_find_product(art, word[1])].line);
			} else {
				art->product = xrealloc(art->product, (size_t)(art->nproducts + 1) * sizeof *art->product);
				p = &art->product[art->nproducts++];
				p->name = xstrdup(word[1]);
				p->line = line;
				p->nfactors = 0;
				p->f = xcalloc((size_t)(n - 3), sizeof *p->f);
				for (int k = 3; k < n; k++)
					if (read_factor(art, &p->f[p->nfactors], word[k], line))
						p->nfactors++;
			}
		} else {
			error_at(file, line, "expected 'matrix NAME', 'inverse A B' or 'product NAME = ...', got '%s'",
				 word[0]);
		}
		free(word);
	}
	art->lines = line;
	if (cur >= 0)
		error_at(file, line, "matrix %s (line %d) has no 'end'", art->matrix[cur].name, art->matrix[cur].line);
	free(buf);
	fclose(in);
	return error_count() == start_errors;
}

void article_clear(article_t *art)
{
	for (int i = 0; i < art->nmatrices; i++) {
		free(art->matrix[i].name);
		free(art->matrix[i].section);
		matrix_clear(art->matrix[i].m);
	}
	for (int i = 0; i < art->nproducts; i++) {
		free(art->product[i].name);
		free(art->product[i].f);
	}
	free(art->matrix);
	free(art->product);
	free(art->inverse);
	free(art->inverse_line);
	memset(art, 0, sizeof *art);
}

void matrix_mul(rat_t out[4][4], rat_t a[4][4], rat_t b[4][4], const rel_t *rel)
{
	rat_t r[4][4], t;
	matrix_init(r);
	rat_init(t);
	for (int i = 0; i < 4; i++)
		for (int j = 0; j < 4; j++) {
			rat_set_si(r[i][j], 0);
			for (int k = 0; k < 4; k++) {
				rat_mul(t, a[i][k], b[k][j]);
				rat_add(r[i][j], r[i][j], t);
			}
			rat_normalize(r[i][j], rel);
		}
	for (int i = 0; i < 4; i++)
		for (int j = 0; j < 4; j++)
			rat_swap(out[i][j], r[i][j]);
	matrix_clear(r);
	rat_clear(t);
}

void matrix_at_angle(rat_t out[4][4], rat_t m[4][4], int angle)
{
	rat_t c, s;
	int cv, sv;
	if (angle < 0) {
		for (int i = 0; i < 4; i++)
			for (int j = 0; j < 4; j++)
				rat_set(out[i][j], m[i][j]);
		return;
	}
	angle_vars(angle, &cv, &sv);
	rat_init(c);
	rat_init(s);
	rat_set_var(c, cv);
	rat_set_var(s, sv);
	for (int i = 0; i < 4; i++)
		for (int j = 0; j < 4; j++) {
			rat_subst(out[i][j], m[i][j], V_Ct, c);
			rat_subst(out[i][j], out[i][j], V_St, s);
		}
	rat_clear(c);
	rat_clear(s);
}

void article_partial(rat_t out[4][4], const article_t *art, int product, int k, const rel_t *rel)
{
	const art_product_t *p = &art->product[product];
	rat_t f[4][4];
	int last = p->nfactors - 1;
	matrix_init(f);
	/* rightmost factor first: it is applied to the point first */
	matrix_at_angle(out, (rat_t (*)[4])art->matrix[p->f[last].matrix].m, p->f[last].angle);
	for (int i = last - 1; i > last - k; i--) {
		matrix_at_angle(f, (rat_t (*)[4])art->matrix[p->f[i].matrix].m, p->f[i].angle);
		matrix_mul(out, f, out, rel);
	}
	for (int i = 0; i < 4; i++)
		for (int j = 0; j < 4; j++)
			rat_normalize(out[i][j], rel);
	matrix_clear(f);
}

void article_multiply(rat_t out[4][4], const article_t *art, int product, const rel_t *rel)
{
	article_partial(out, art, product, art->product[product].nfactors, rel);
}
