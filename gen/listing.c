/* SPDX-License-Identifier: MIT */
/* listing -- the catalog written out for its readers: the declarations of
   src/axisrot.h, the table the tests, the audit and the benchmark are
   built from, and the function list of the docs */
#define _POSIX_C_SOURCE 200809L   /* getline */
#include "listing.h"

#include <stdlib.h>
#include <string.h>

#include "util.h"
#include "version.h"

/* The library's name of a function in a style and precision. */
static void symbol(char *buf, size_t size, const fn_spec_t *fn, style_t s, prec_id p)
{
	snprintf(buf, size, "axisrot_%s%s%s", style_infix(s), fn->name, precs[p].suffix);
}

/* One declaration, broken after a comma before column 96. */
static void declare(FILE *out, const fn_spec_t *fn, style_t s, prec_id p)
{
	const char *type = precs[p].type, *names[FN_MAX_PARAMS];
	int n = fn_params(fn, names), col;
	char name[96], part[96];
	symbol(name, sizeof name, fn, s, p);
	col = fprintf(out, "%s %s(", fn->check != CHECK_NONE ? "int" : "void", name);
	for (int i = -1; i < n; i++) {
		if (i < 0 && fn->batch == BATCH_AOS)
			snprintf(part, sizeof part, "%s (*out)[3], const %s (*in)[3], size_t n", type, type);
		else if (i < 0 && fn->batch == BATCH_SOA)
			snprintf(part, sizeof part, "%s *x, %s *y, %s *z, size_t n", type, type, type);
		else if (i < 0)
			fn_outputs(fn, type, part, sizeof part);
		else
			snprintf(part, sizeof part, "%s %s", type, names[i]);
		if (i >= 0 && col + (int)strlen(part) + 3 > 96) {
			fputs(",\n\t", out);
			col = 8;
		} else if (i >= 0) {
			col += fprintf(out, ", ");
		}
		col += fprintf(out, "%s", part);
	}
	fputs(");\n", out);
}

/* Expand "@functions STYLE GROUP@": the declarations of the group's
   functions in the style (GROUP * : every function), in every precision.
   declared[i] counts the styles function i was declared in. */
static int expand(FILE *out, const char *line, const char *file, int lineno, unsigned *declared)
{
	char style[32], group[32];
	int s, any = 0, comments;
	if (sscanf(line, "@functions %31s %31[^@]@", style, group) != 2 || style_by_name(style) < 0) {
		error_at(file, lineno, "expected '@functions accurate|paper|fast GROUP@'");
		return 0;
	}
	s = style_by_name(style);
	comments = strcmp(group, "*") != 0;
	for (int i = 0; i < fn_count; i++) {
		const fn_spec_t *fn = &fn_catalog[i];
		if (!(fn->styles & STYLE_BIT(s)) || (comments && strcmp(fn->group, group)))
			continue;
		if (declared[i] & STYLE_BIT(s)) {
			error_at(file, lineno, "%s (%s style) is declared twice", fn->name, style);
			return 0;
		}
		declared[i] |= STYLE_BIT(s);
		if (comments)
			fprintf(out, "%s/* %s. */\n", any ? "\n" : "", fn->summary);
		for (int p = 0; p < NPRECS; p++)
			declare(out, fn, (style_t)s, (prec_id)p);
		any = 1;
	}
	if (!any) {
		error_at(file, lineno, "no function of the catalog is in group %s, %s style", group, style);
		return 0;
	}
	return 1;
}

/* The bounds of a tsv table (docs/bounds.tsv: column 5; docs/gappa.tsv:
   column 4) as a table of the header's comment: a row per function, the
   paper then the fast style (or, accurate, the accurate style alone),
   double, float and long double.  Returns 0 if the file cannot be read. */
static int bounds_rows(FILE *out, const char *file, int column, const char *indent, int accurate)
{
	FILE *f = fopen(file, "r");
	char line[512], names[64][64];
	double v[64][2][NPRECS] = {{{0}}};
	int n = 0, width = 14;
	if (!f) {
		error_at(file, 0, "cannot read it");
		return 0;
	}
	while (fgets(line, sizeof line, f)) {
		char name[64], type[32], style[32];
		double b;
		const prec_t *p;
		int k = 0, st;
		if (line[0] == '#'
		    || sscanf(line, column == 5 ? "%63s %31s %31s %*s %lf" : "%63s %31s %31s %lf", name, type, style, &b) != 4
		    || !(p = prec_by_option(type)) || (st = style_by_name(style)) < 0
		    || (st == STYLE_ACCURATE) != accurate)
			continue;
		while (k < n && strcmp(names[k], name))
			k++;
		if (k == n && n < 64)
			snprintf(names[n++], sizeof names[0], "%s", name);
		if (k < 64)
			v[k][st == STYLE_FAST][p - precs] = b;
	}
	fclose(f);
	for (int k = 0; k < n; k++)    /* the names' column: as wide as the longest */
		width = (int)strlen(names[k]) > width ? (int)strlen(names[k]) : width;
	if (accurate) {
		fprintf(out, "%s%-*s %s\n", indent, width, "", "accurate");
		fprintf(out, "%s%-*s %-8s %-8s %s\n", indent, width, "", "double", "float", "long d.");
	} else {
		fprintf(out, "%s%-*s %-26s %s\n", indent, width, "", "paper", "fast");
		fprintf(out, "%s%-*s %-8s %-8s %-8s %-8s %-8s %s\n", indent, width, "", "double", "float", "long d.",
			"double", "float", "long d.");
	}
	for (int k = 0; k < n; k++) {
		char row[160];
		size_t len = (size_t)snprintf(row, sizeof row, "%s%-*s", indent, width, names[k]);
		for (int st = 0; st < (accurate ? 1 : 2); st++)
			for (int p = 0; p < NPRECS; p++) {
				static const int order[NPRECS] = {PREC_DOUBLE, PREC_FLOAT, PREC_LONG_DOUBLE};
				double b = v[k][st][order[p]];
				char cell[16];
				if (b > 0 && b < 1e-300)    /* exact: the analysis's own rounding */
					snprintf(cell, sizeof cell, "0");
				else if (b > 0)
					snprintf(cell, sizeof cell, "%.4g", b);
				else
					snprintf(cell, sizeof cell, "-");
				len += (size_t)snprintf(row + len, sizeof row - len, " %-8s", cell);
			}
		while (len && row[len - 1] == ' ')
			row[--len] = 0;
		fprintf(out, "%s\n", row);
	}
	return 1;
}

/* The @bounds@ line: the proved bounds, and Gappa's. */
static int expand_bounds(FILE *out, const char *bounds, const char *certified, const char *template_file,
			 int lineno)
{
	int ok = 1;
	if (!bounds || !certified) {
		error_at(template_file, lineno, "@bounds@ needs --bounds FILE and --certified FILE");
		return 0;
	}
	fputs("   - Proved, over every input (docs/bounds.md, axisrot-gen bounds): the\n"
	      "     normwise rounding error of the paper and fast styles, in ulps of the\n"
	      "     problem's scale (1 in the 3x3 block, the positions' largest coordinate\n"
	      "     in the translation and for points; a Jacobian's column in its unit,\n"
	      "     as \"Derivatives\" below measures it), is at most (libm's sin and cos\n"
	      "     within 1 ulp, 2 in long double; no result subnormal; the paper\n"
	      "     style's unit forms against the article's formula at <u,v,w> as given,\n"
	      "     whose own error where |<u,v,w>| is not 1 comes on top):\n", out);
	ok &= bounds_rows(out, bounds, 5, "       ", 0);
	fputs("     and of the accurate style (in double and long double in double-word,\n"
	      "     its own sin and cos proved too; float computed in double):\n", out);
	ok &= bounds_rows(out, bounds, 5, "       ", 1);
	fputs("     and an independent prover, Gappa, certifies from the scripts the\n"
	      "     generator writes for the same code (make prove-bounds):\n", out);
	ok &= bounds_rows(out, certified, 4, "       ", 0);
	fputs("     and for the accurate style (each double-word helper within its own\n"
	      "     proved error, as above):\n", out);
	ok &= bounds_rows(out, certified, 4, "       ", 1);
	fputs("     The other functions' figures are measured, not proved.\n", out);
	return ok;
}

int listing_header(FILE *out, const char *template_file, const char *banner, const char *bounds,
		   const char *certified)
{
	FILE *in = fopen(template_file, "r");
	unsigned *declared = xcalloc((size_t)fn_count, sizeof *declared);
	char *line = NULL;
	size_t cap = 0;
	int lineno = 0, ok = 1;
	if (!in) {
		error_at(NULL, 0, "cannot open %s", template_file);
		free(declared);
		return 0;
	}
	fprintf(out, "/* Generated by `%s` from the catalog (gen/catalog.c);\n"
		"   do not edit: the prose is %s's. */\n", banner, template_file);
	while (getline(&line, &cap, in) > 0) {
		lineno++;
		char *at = strstr(line, "@version@");
		if (strncmp(line, "@functions", 10) == 0)
			ok &= expand(out, line, template_file, lineno, declared);
		else if (strcmp(line, "@bounds@\n") == 0)
			ok &= expand_bounds(out, bounds, certified, template_file, lineno);
		else if (at)    /* the version, from gen/version.h */
			fprintf(out, "%.*s%s%s", (int)(at - line), line, AXISROT_VERSION_STRING, at + 9);
		else
			fputs(line, out);
	}
	for (int i = 0; i < fn_count && ok; i++)
		if (declared[i] != fn_catalog[i].styles) {
			error_at(template_file, lineno, "%s is not declared in every style: add its group "
				 "%s to an @functions line", fn_catalog[i].name, fn_catalog[i].group);
			ok = 0;
		}
	free(line);
	free(declared);
	fclose(in);
	return ok;
}

void listing_table(FILE *out, const char *banner)
{
	fprintf(out, "/* Generated by `%s`; do not edit. */\n/* SPDX-License-Identifier: MIT */\n", banner);
	fputs("/* The library's functions, from the catalog of axisrot-gen (gen/catalog.c):\n"
	      "   AXISROT_CATALOG(X) is X(NAME, STYLE, SYMBOL, SIG, RET, FORM) once per\n"
	      "   function and style, so that a table built from it has every function.\n"
	      "     NAME    the function without prefix, style and type suffix: line_matrix\n"
	      "     STYLE   accurate or paper\n"
	      "     SYMBOL  its double name (axisrot_paper_line_matrix); float's and long\n"
	      "             double's add f and l\n"
	      "     SIG     the signature: the output (M4 a 4x4 matrix, M3 a 3x3 one, P3 a\n"
	      "             point, AOS or SOA n points), then one letter a parameter group:\n"
	      "             X the point (x,y,z), L P1 (a,b,c), Q P2 (d,e,f), D the direction\n"
	      "             (u,v,w), A an angle\n"
	      "     RET     int (it returns a status) or void\n"
	      "     FORM    general, unit, or none (not a rotation about a line or axis) */\n"
	      "#ifndef AXISROT_CATALOG_H\n#define AXISROT_CATALOG_H\n\n"
	      "#define AXISROT_CATALOG(X) \\\n", out);
	for (int i = 0; i < fn_count; i++) {
		const fn_spec_t *fn = &fn_catalog[i];
		char sig[24], name[96];
		fn_signature(fn, sig);
		for (int s = 0; s < NSTYLES; s++) {
			if (!(fn->styles & STYLE_BIT(s)))
				continue;
			symbol(name, sizeof name, fn, (style_t)s, PREC_DOUBLE);
			fprintf(out, "\tX(%s, %s, %s, %s, %s, %s) \\\n", fn->name, style_name((style_t)s), name, sig,
				fn->check != CHECK_NONE ? "int" : "void",
				fn->form == FORM_GENERAL ? "general" : fn->form == FORM_UNIT ? "unit" : "none");
		}
	}
	fputs("\t/* end */\n\n#endif\n", out);
}

void listing_markdown(FILE *out, const char *banner)
{
	fprintf(out, "<!-- Generated by `%s`; do not edit. -->\n", banner);
	fputs("# The functions\n\n"
	      "Every function of the library, from the catalog of `axisrot-gen` "
	      "(`gen/catalog.c`). Each comes in double, float (suffix `f`) and long double "
	      "(suffix `l`); the accurate style has the plain name, the paper style "
	      "`axisrot_paper_`, the fast style `axisrot_fast_`. The names are those of `axisrot-gen c --only` and "
	      "`expr --matrix`. `int` functions return a status and leave their output "
	      "untouched on error; `void` ones trust their caller.\n\n"
	      "| function | parameters | returns | styles | form | article | derivation |\n"
	      "|---|---|---|---|---|---|---|\n", out);
	for (int i = 0; i < fn_count; i++) {
		const fn_spec_t *fn = &fn_catalog[i];
		char outputs[64], styles[32] = "";
		const char *out_param = fn->batch == BATCH_AOS ? "out, in, n" : fn->batch == BATCH_SOA ? "x, y, z, n"
					: outputs;
		fn_outputs(fn, NULL, outputs, sizeof outputs);
		for (int st = 0; st < NSTYLES; st++)
			if (fn->styles & STYLE_BIT(st))
				snprintf(styles + strlen(styles), sizeof styles - strlen(styles), "%s%s",
					 *styles ? ", " : "", style_name((style_t)st));
		fprintf(out, "| `axisrot_%s` | %s, %s | %s | %s | %s | %s | ", fn->name, out_param, fn->params,
			fn->check != CHECK_NONE ? "status" : "void",
			styles,
			fn->form == FORM_GENERAL ? "general" : fn->form == FORM_UNIT ? "unit" : "—",
			fn->section ? fn->section : "—");
		if (fn->anchor)
			fprintf(out, "[%s](derivation.md#%s) |\n", fn->anchor, fn->anchor);
		else
			fputs("— |\n", out);
	}
}
