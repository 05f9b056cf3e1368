/* article -- the step matrices and products of the article, read from the
   data file (gen/murray.txt) */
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

/* Split s at white space into at most max words; returns the count. */
static int split(char *s, char **word, int max)
{
	int n = 0;
	for (char *p = strtok(s, " \t\r\n"); p; p = strtok(NULL, " \t\r\n")) {
		if (n == max)
			return max + 1;
		word[n++] = p;
	}
	return n;
}

static int read_factor(article_t *art, art_factor_t *f, char *word, int line)
{
	char *paren = strchr(word, '(');
	f->angle = -1;
	if (paren) {
		char *close = strchr(paren, ')');
		if (!close || close[1]) {
			error_at(art->file, line, "expected NAME(angle), got '%s'", word);
			return 0;
		}
		*paren = *close = 0;
		for (int a = 0; a < NANGLES; a++)
			if (strcmp(paren + 1, angle_names[a]) == 0)
				f->angle = a;
		if (f->angle < 0) {
			error_at(art->file, line, "unknown angle '%s'", paren + 1);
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

int article_read(article_t *art, const char *file)
{
	FILE *in = fopen(file, "r");
	char buf[1024];
	int line = 0, start_errors = error_count();
	art_matrix_t *cur = NULL;
	int row = 0;
	memset(art, 0, sizeof *art);
	art->file = file;
	if (!in) {
		error_at(NULL, 0, "cannot open %s", file);
		return 0;
	}
	while (fgets(buf, sizeof buf, in)) {
		char *word[ART_MAX + 4], *hash = strchr(buf, '#');
		int n;
		line++;
		if (hash)
			*hash = 0;
		n = split(buf, word, ART_MAX + 3);
		if (n == 0)
			continue;
		if (cur) {
			if (strcmp(word[0], "end") == 0) {
				if (row != 4)
					error_at(file, line, "matrix %s has %d rows, expected 4", cur->name, row);
				cur = NULL;
				continue;
			}
			if (n != 4 || row == 4) {
				error_at(file, line, "expected a row of 4 entries or 'end'");
				continue;
			}
			for (int j = 0; j < 4; j++)
				parse_expr(cur->m[row][j], word[j], file, line);
			row++;
		} else if (strcmp(word[0], "matrix") == 0 && n >= 2) {
			if (art->nmatrices == ART_MAX)
				fatal("%s:%d: too many matrices", file, line);
			if (article_find_matrix(art, word[1]) >= 0)
				error_at(file, line, "matrix %s defined twice", word[1]);
			cur = &art->matrix[art->nmatrices++];
			cur->name = xstrdup(word[1]);
			cur->line = line;
			cur->section = xstrdup("");
			if (n > 2 && word[2][0] == '"') {
				/* the section label: the quoted words, rejoined */
				size_t len = 0;
				char label[256] = "";
				for (int k = 2; k < n; k++) {
					len += strlen(word[k]) + 1;
					if (len >= sizeof label)
						break;
					if (k > 2)
						strcat(label, " ");
					strcat(label, word[k]);
				}
				free(cur->section);
				label[strcspn(label + 1, "\"") + 1] = 0;
				cur->section = xstrdup(label + 1);
			}
			matrix_init(cur->m);
			row = 0;
		} else if (strcmp(word[0], "inverse") == 0 && n == 3) {
			int a = article_find_matrix(art, word[1]);
			int b = article_find_matrix(art, word[2]);
			if (a < 0 || b < 0) {
				error_at(file, line, "unknown matrix '%s'", a < 0 ? word[1] : word[2]);
				continue;
			}
			art->inverse[art->ninverses][0] = a;
			art->inverse[art->ninverses][1] = b;
			art->inverse_line[art->ninverses++] = line;
		} else if (strcmp(word[0], "product") == 0 && n >= 4 && strcmp(word[2], "=") == 0) {
			art_product_t *p;
			if (art->nproducts == ART_MAX)
				fatal("%s:%d: too many products", file, line);
			if (article_find_product(art, word[1]) >= 0) {
				error_at(file, line, "product %s defined twice (first at line %d)", word[1],
					 art->product[article_find_product(art, word[1])].line);
				continue;
			}
			p = &art->product[art->nproducts++];
			p->name = xstrdup(word[1]);
			p->line = line;
			if (n - 3 > ART_MAX) {
				error_at(file, line, "too many factors");
				continue;
			}
			for (int k = 3; k < n; k++)
				read_factor(art, &p->f[p->nfactors++], word[k], line);
		} else {
			error_at(file, line, "expected 'matrix NAME', 'inverse A B' or 'product NAME = ...'");
		}
	}
	if (cur)
		error_at(file, line, "matrix %s has no 'end'", cur->name);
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
	for (int i = 0; i < art->nproducts; i++)
		free(art->product[i].name);
	art->nmatrices = art->nproducts = 0;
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
