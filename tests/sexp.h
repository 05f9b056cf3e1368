/* SPDX-License-Identifier: MIT */
/* sexp.h -- a small s-expression reader, for the FPCore the generator
   writes: lists in ( ) or [ ], atoms, "strings", ; comments */
#ifndef AXISROT_TESTS_SEXP_H
#define AXISROT_TESTS_SEXP_H

#include <stdio.h>

typedef struct sexp {
	enum { SEXP_LIST, SEXP_ATOM, SEXP_STRING } kind;
	char *text;             /* an atom's or a string's characters */
	struct sexp **item;     /* a list's */
	int n;
	int line;               /* where it begins */
} sexp_t;

/* Read every expression of the file, NULL-terminated, into *out; returns
   their number, or -1 after writing "file:line: message" into err. */
int sexp_read_file(const char *file, sexp_t ***out, char *err, size_t errsize);
void sexp_free(sexp_t *s);
/* Is s the atom name? */
int sexp_is(const sexp_t *s, const char *name);

#endif
