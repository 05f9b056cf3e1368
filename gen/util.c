/* SPDX-License-Identifier: MIT */
/* util -- allocation and diagnostics shared by the generator */
#include "util.h"

#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static int errors;
static const char *context_file, *context_what;
static int context_line;

void error_context(const char *file, int line, const char *what)
{
	context_file = file;
	context_line = line;
	context_what = what;
}

static void out_of_memory(void)
{
	fputs("axisrot-gen: out of memory\n", stderr);
	exit(EXIT_FAILURE);
}

void *xmalloc(size_t n)
{
	void *p = malloc(n ? n : 1);
	if (!p)
		out_of_memory();
	return p;
}

void *xcalloc(size_t n, size_t size)
{
	void *p = calloc(n ? n : 1, size ? size : 1);
	if (!p)
		out_of_memory();
	return p;
}

void *xrealloc(void *p, size_t n)
{
	p = realloc(p, n ? n : 1);
	if (!p)
		out_of_memory();
	return p;
}

char *xstrdup(const char *s)
{
	size_t n = strlen(s) + 1;
	return memcpy(xmalloc(n), s, n);
}

void error_at(const char *file, int line, const char *fmt, ...)
{
	va_list ap;
	if (file)
		fprintf(stderr, "%s:%d: ", file, line);
	else
		fputs("axisrot-gen: ", stderr);
	va_start(ap, fmt);
	vfprintf(stderr, fmt, ap);
	va_end(ap);
	fputc('\n', stderr);
	errors++;
}

void fatal(const char *fmt, ...)
{
	va_list ap;
	if (context_file)
		fprintf(stderr, "%s:%d: ", context_file, context_line);
	else
		fputs("axisrot-gen: ", stderr);
	if (context_what)
		fprintf(stderr, "%s: ", context_what);
	va_start(ap, fmt);
	vfprintf(stderr, fmt, ap);
	va_end(ap);
	fputc('\n', stderr);
	exit(EXIT_FAILURE);
}

int error_count(void)
{
	return errors;
}
