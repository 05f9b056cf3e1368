/* SPDX-License-Identifier: MIT */
/* search.h -- the worst-input search and its corpus (search.c) */
#ifndef AXISROT_AUDIT_SEARCH_H
#define AXISROT_AUDIT_SEARCH_H

#include "subjects.h"

/* axisrot-audit search [--seed S] [--starts N] [--steps N] [--threads T]
   [--only NAME] [--from FILE] -o FILE: for every function, type and
   style, a hill climb from random samples (and from its row of the
   corpus FILE) to the input of its largest normwise error; writes the
   corpus (one row each).  Returns the exit status. */
int cmd_search(int argc, char **argv);

/* Reads a corpus file into *rows (malloc'd), *n of them; on an error,
   says file:line: what and returns 0. */
int corpus_read(const char *path, sample_t **rows, long *n);

#endif
