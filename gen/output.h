/* SPDX-License-Identifier: MIT */
/* output -- the files the generator writes (-o): written whole or not at
   all, only when their contents change, through a symlink, keeping the
   target's mode, never over anything but a regular file */
#ifndef AXISROT_GEN_OUTPUT_H
#define AXISROT_GEN_OUTPUT_H

#include <stdio.h>

typedef struct {
	const char *path;       /* as the user gave it, for messages; NULL: stdout */
	char *target;           /* the file written: path, or what its symlink names */
	char *tmp;              /* the temporary file beside it */
	FILE *f;
	int exists;
	unsigned mode;          /* the target's permissions, kept */
} output_t;

/* Open path for writing (NULL: standard output): checks that the target is
   a regular file the user may write, or a new file in a directory they may
   write, and creates a unique temporary file beside it.  Returns the
   stream, or NULL after an error naming path. */
FILE *output_open(output_t *o, const char *path);
/* Finish: if ok, put the contents in place (unless they are the same
   already); else, and on any error, remove the temporary file.  Returns 1
   on success. */
int output_close(output_t *o, int ok);

#endif
