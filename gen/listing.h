/* SPDX-License-Identifier: MIT */
/* listing -- the catalog written out for its readers: the declarations of
   src/axisrot.h, the table the tests, the audit and the benchmark are
   built from, and the function list of the docs */
#ifndef AXISROT_GEN_LISTING_H
#define AXISROT_GEN_LISTING_H

#include <stdio.h>

#include "catalog.h"

/* The header: template_file with each "@functions STYLE GROUP@" line
   replaced by the declarations of that group's functions.  Every function
   of the catalog must be declared once in each of its styles.  Returns 0
   after file:line errors. */
int listing_header(FILE *out, const char *template_file, const char *banner, const char *bounds,
		   const char *certified);
/* tests/catalog.h: the X-macro table AXISROT_CATALOG(X). */
void listing_table(FILE *out, const char *banner);
/* docs/functions.md: the table of functions. */
void listing_markdown(FILE *out, const char *banner);

#endif
