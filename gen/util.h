/* SPDX-License-Identifier: MIT */
/* util -- allocation and diagnostics shared by the generator */
#ifndef AXISROT_GEN_UTIL_H
#define AXISROT_GEN_UTIL_H

#include <stddef.h>

/* Allocation that cannot fail: on out-of-memory it reports and exits. */
void *xmalloc(size_t n);
void *xcalloc(size_t n, size_t size);
void *xrealloc(void *p, size_t n);
char *xstrdup(const char *s);

/* Compiler-style diagnostics: "file:line: message" on stderr.  Each call
   counts one error; the program exits non-zero at the end if any occurred. */
void error_at(const char *file, int line, const char *fmt, ...)
	__attribute__((format(printf, 3, 4)));
/* What the generator is doing, for fatal()'s message: the data file's line
   it comes from and a phrase ("function line_matrix"); NULLs to clear. */
void error_context(const char *file, int line, const char *what);
/* A failure the generator cannot continue from: the message, after the
   context's file:line if one is set; the program exits (an output file
   being written is removed). */
void fatal(const char *fmt, ...) __attribute__((format(printf, 1, 2), noreturn));
int error_count(void);

#endif
