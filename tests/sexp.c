/* SPDX-License-Identifier: MIT */
/* sexp.c -- the s-expression reader (sexp.h) */
#include "sexp.h"

#include <ctype.h>
#include <stdlib.h>
#include <string.h>

typedef struct {
	const char *s;
	size_t at, len;
	int line;
	const char *file;
	char *err;
	size_t errsize;
} reader_t;

static void *grow(void *p, size_t n)
{
	void *q = realloc(p, n);
	if (!q) {
		fputs("sexp: out of memory\n", stderr);
		exit(2);
	}
	return q;
}

static void skip_space(reader_t *r)
{
	while (r->at < r->len) {
		char c = r->s[r->at];
		if (c == ';') {
			while (r->at < r->len && r->s[r->at] != '\n')
				r->at++;
		} else if (isspace((unsigned char)c)) {
			r->line += c == '\n';
			r->at++;
		} else {
			break;
		}
	}
}

static sexp_t *fail(reader_t *r, const char *msg)
{
	snprintf(r->err, r->errsize, "%s:%d: %s", r->file, r->line, msg);
	return NULL;
}

static sexp_t *read_one(reader_t *r)
{
	sexp_t *s;
	char c;
	skip_space(r);
	if (r->at == r->len)
		return fail(r, "unexpected end of file");
	s = calloc(1, sizeof *s);
	if (!s)
		return fail(r, "out of memory");
	s->line = r->line;
	c = r->s[r->at];
	if (c == '(' || c == '[') {
		char close = c == '(' ? ')' : ']';
		s->kind = SEXP_LIST;
		r->at++;
		for (;;) {
			sexp_t *item;
			skip_space(r);
			if (r->at == r->len) {
				sexp_free(s);
				return fail(r, "a list is not closed");
			}
			if (r->s[r->at] == ')' || r->s[r->at] == ']') {
				if (r->s[r->at] != close) {
					sexp_free(s);
					return fail(r, "a list closed by the wrong bracket");
				}
				r->at++;
				return s;
			}
			if (!(item = read_one(r))) {
				sexp_free(s);
				return NULL;
			}
			s->item = grow(s->item, (size_t)(s->n + 1) * sizeof *s->item);
			s->item[s->n++] = item;
		}
	}
	if (c == ')' || c == ']') {
		free(s);
		return fail(r, "a closing bracket with nothing open");
	}
	if (c == '"') {
		size_t start = ++r->at;
		while (r->at < r->len && r->s[r->at] != '"')
			r->line += r->s[r->at++] == '\n';
		if (r->at == r->len) {
			free(s);
			return fail(r, "a string is not closed");
		}
		s->kind = SEXP_STRING;
		s->text = grow(NULL, r->at - start + 1);
		memcpy(s->text, r->s + start, r->at - start);
		s->text[r->at - start] = 0;
		r->at++;
		return s;
	}
	{
		size_t start = r->at;
		while (r->at < r->len && !isspace((unsigned char)r->s[r->at]) && !strchr("()[]\";", r->s[r->at]))
			r->at++;
		s->kind = SEXP_ATOM;
		s->text = grow(NULL, r->at - start + 1);
		memcpy(s->text, r->s + start, r->at - start);
		s->text[r->at - start] = 0;
		return s;
	}
}

int sexp_read_file(const char *file, sexp_t ***out, char *err, size_t errsize)
{
	FILE *f = fopen(file, "r");
	reader_t r = {0};
	char *buf = NULL;
	size_t len = 0, got;
	char chunk[65536];
	sexp_t **all = NULL;
	int n = 0;
	if (!f) {
		snprintf(err, errsize, "%s: cannot read it", file);
		return -1;
	}
	while ((got = fread(chunk, 1, sizeof chunk, f)) > 0) {
		buf = grow(buf, len + got + 1);
		memcpy(buf + len, chunk, got);
		len += got;
	}
	fclose(f);
	r.s = buf ? buf : "";
	r.len = len;
	r.line = 1;
	r.file = file;
	r.err = err;
	r.errsize = errsize;
	for (;;) {
		sexp_t *s;
		skip_space(&r);
		if (r.at == r.len)
			break;
		if (!(s = read_one(&r))) {
			for (int i = 0; i < n; i++)
				sexp_free(all[i]);
			free(all);
			free(buf);
			return -1;
		}
		all = grow(all, (size_t)(n + 2) * sizeof *all);
		all[n++] = s;
		all[n] = NULL;
	}
	free(buf);
	*out = all;
	return n;
}

void sexp_free(sexp_t *s)
{
	if (!s)
		return;
	for (int i = 0; i < s->n; i++)
		sexp_free(s->item[i]);
	free(s->item);
	free(s->text);
	free(s);
}

int sexp_is(const sexp_t *s, const char *name)
{
	return s && s->kind == SEXP_ATOM && strcmp(s->text, name) == 0;
}
