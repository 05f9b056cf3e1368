/* SPDX-License-Identifier: MIT */
/* doc -- the derivation written out, in the order of the article, as
   Markdown or LaTeX: every matrix and result below is computed */
#ifndef AXISROT_GEN_DOC_H
#define AXISROT_GEN_DOC_H

#include <stdio.h>

#include "derive.h"

typedef enum { DOC_MARKDOWN, DOC_LATEX, DOC_LATEX_BODY } doc_format_t;

/* Write the derivation; banner is the command for the first line.
   Returns the number of identities that failed (0 on success). */
int doc_write(FILE *out, derivation_t *d, doc_format_t format, const char *published,
	      const char *banner);

#endif
