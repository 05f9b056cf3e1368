/* emit -- C text: each function of the catalog, built and proved by
   build.c, printed with its checks in the library's conventions or in the
   caller's */
#include "emit.h"

#include <ctype.h>
#include <stdlib.h>
#include <string.h>

#include "dd.h"
#include "util.h"

static const char *kind_signature(kind_t k)
{
	switch (k) {
	case K_LINE_MATRIX: return "T m[4][4], T a, T b, T c, T u, T v, T w, T theta";
	case K_LINE_POINT: return "T p[3], T x, T y, T z, T a, T b, T c, T u, T v, T w, T theta";
	case K_AXIS_MATRIX: return "T m[3][3], T u, T v, T w, T theta";
	case K_AXIS_POINT: return "T p[3], T x, T y, T z, T u, T v, T w, T theta";
	case K_TWO_POINT: return "T m[4][4], T a, T b, T c, T d, T e, T f, T theta";
	case K_RX: return "T m[4][4], T alpha";
	case K_RY: return "T m[4][4], T beta";
	case K_RZ: return "T m[4][4], T gamma";
	case K_XYZ: case K_ZYX: return "T m[4][4], T alpha, T beta, T gamma";
	case K_T_P1: return "T m[4][4], T a, T b, T c";
	case K_T_XZ: case K_T_Z: return "T m[4][4], T u, T v, T w";
	}
	return "";
}

/* The signature with T replaced by the type. */
static void print_params(FILE *out, const char *sig, const char *type, int col)
{
	for (const char *p = sig; *p; p++) {
		if (*p == 'T' && (p == sig || p[-1] == ' ') && p[1] == ' ') {
			fputs(type, out);
			col += (int)strlen(type);
		} else if (*p == ' ' && p[-1] == ',' && col > 64) {
			fputs("\n\t", out);
			col = 8;
		} else {
			fputc(*p, out);
			col++;
		}
	}
}

/* The names of the scalar parameters, for the finiteness test. */
static int scalar_params(const char *sig, char names[12][8])
{
	int n = 0;
	for (const char *p = strchr(sig, ','); p; p = strchr(p + 1, ',')) {
		const char *s = p + 4;   /* ", T " */
		size_t len = strcspn(s, ",");
		if (len >= 8)
			fatal("internal: parameter name too long");
		memcpy(names[n], s, len);
		names[n++][len] = 0;
	}
	return n;
}

void emit_opts_library(emit_opts_t *o)
{
	memset(o, 0, sizeof *o);
	o->library = 1;
	o->prefix = "axisrot_";
	o->types = 1 << PREC_DOUBLE;
	o->styles = 1 << STYLE_ACCURATE | 1 << STYLE_PAPER;
}

void emit_opts_user(emit_opts_t *o)
{
	memset(o, 0, sizeof *o);
	o->prefix = "axisrot_";
	o->types = 1 << PREC_DOUBLE;
	o->styles = 1 << STYLE_ACCURATE;
}

const char *emit_check_only(const emit_opts_t *o)
{
	for (int k = 0; k < o->nonly; k++) {
		int found = 0;
		for (int i = 0; i < fn_count; i++)
			found |= strcmp(fn_catalog[i].base, o->only[k]) == 0;
		if (!found)
			return o->only[k];
	}
	return NULL;
}

int emit_selects(const emit_opts_t *o, const fn_spec_t *fn)
{
	if (o->nonly) {
		int named = 0;
		for (int k = 0; k < o->nonly; k++)
			named |= strcmp(fn->base, o->only[k]) == 0;
		if (!named)
			return 0;
	}
	if (o->forms) {
		/* --form selects among the rotations about a line or an axis */
		if (fn->kind > K_TWO_POINT)
			return o->nonly > 0;
		return (o->forms >> (fn->unit ? 1 : 0)) & 1;
	}
	return 1;
}

/* The storage cell of entry (i, j) of the article's matrix (forward map,
   used to print).  Row vectors store the transpose; column-major swaps the
   indices of what is stored. */
static int cell_of(const emit_opts_t *o, int i, int j, int n)
{
	int r = i, c = j, t;
	if (o->row_vectors)
		t = r, r = c, c = t;
	if (o->column_major)
		t = r, r = c, c = t;
	return r * n + c;
}

/* The entry of the article's matrix that storage cell k must hold (the
   inverse map, written from the conventions' definitions, used to prove). */
static int entry_of(const emit_opts_t *o, int k, int n)
{
	int first = k / n, second = k % n;
	/* column-major: m[first][second] is row second, column first of the
	   stored matrix S */
	int srow = o->column_major ? second : first, scol = o->column_major ? first : second;
	/* row vectors: S = M^T, so S(srow, scol) = M(scol, srow) */
	int mi = o->row_vectors ? scol : srow, mj = o->row_vectors ? srow : scol;
	return mi * n + mj;
}

/* Each printed cell holds the value of the entry its conventions define. */
static int prove_cells(fn_ctx_t *c, const emit_opts_t *o, const int *printed, proof_log_t *log)
{
	int bad = 0;
	rat_t want, diff;
	if (!c->cols || (!o->column_major && !o->row_vectors))
		return 1;    /* nothing moved: fn_prove covered it */
	rat_init(want);
	rat_init(diff);
	for (int k = 0; k < c->nout; k++) {
		int e = entry_of(o, k, c->cols);
		if (c->style == STYLE_ACCURATE && c->fn->kind <= K_TWO_POINT)
			to_half_angle(want, c->goal[e], c->rel);
		else
			rat_set(want, c->goal[e]);
		rat_sub(diff, c->t.n[c->root[printed[k]]].value, want);
		rat_normalize(diff, c->rel);
		bad |= !poly_is_zero(diff->num);
	}
	if (log) {
		char what[200];
		snprintf(what, sizeof what, "emitted %s stores the entries of %s in %s order",
			 c->name, o->row_vectors ? "M^T (row vectors)" : "M", o->column_major ? "column-major" : "row-major");
		if (bad)
			log->failed++;
		else
			log->proved++;
		if (log->out)
			fprintf(log->out, "%s: %s\n", bad ? "NOT PROVED" : "proved", what);
	}
	rat_clear(want);
	rat_clear(diff);
	return !bad;
}

/* Names derived from the prefix: helpers and status codes. */
typedef struct {
	char helper[72];        /* "sim__" */
	char status[72];        /* "SIM_" */
} names_t;

static void make_names(names_t *nm, const emit_opts_t *o)
{
	size_t k = 0;
	snprintf(nm->helper, sizeof nm->helper, "%s_", o->prefix);
	for (const char *p = o->prefix; *p && k + 1 < sizeof nm->status; p++)
		nm->status[k++] = (char)toupper((unsigned char)*p);
	nm->status[k] = 0;
	if (k == 0 || nm->status[k - 1] != '_')
		snprintf(nm->status + k, sizeof nm->status - k, "_");
}

/* The accurate style of the rotations about an axis or line is evaluated
   in double-word arithmetic, but for float (evaluated in double) and with
   --plain. */
static int uses_dd(const emit_opts_t *o, const fn_spec_t *fn, style_t style, prec_id prec)
{
	return style == STYLE_ACCURATE && fn->kind <= K_TWO_POINT && prec != PREC_FLOAT && !o->plain;
}

/* Does any function the options select use the double-word type of prec? */
static int any_uses_dd(const emit_opts_t *o, prec_id prec)
{
	if (!((o->types >> prec) & 1))
		return 0;
	for (int i = 0; i < fn_count; i++)
		if (emit_selects(o, &fn_catalog[i]) && uses_dd(o, &fn_catalog[i], STYLE_ACCURATE, prec)
		    && ((o->styles >> STYLE_ACCURATE) & 1))
			return 1;
	return 0;
}

static void print_dd_helpers(FILE *out, const emit_opts_t *o, const char *helper)
{
	static const prec_id ps[2] = {PREC_DOUBLE, PREC_LONG_DOUBLE};
	for (int k = 0; k < 2; k++) {
		char prefix[80], qual[96];
		if (!any_uses_dd(o, ps[k]))
			continue;
		snprintf(prefix, sizeof prefix, "%sdd%s", helper, prec_suffix(ps[k]));
		snprintf(qual, sizeof qual, "%s%s", o->qualifier ? o->qualifier : "", o->qualifier ? " " : "");
		dd_print_helpers(out, prefix, prec_type(ps[k]), qual);
	}
}

/* Build and prove a function under the name and helpers of the options. */
static void build_named(fn_ctx_t *c, derivation_t *d, const fn_spec_t *fn, style_t style, prec_id prec,
			const emit_opts_t *o, const names_t *nm, proof_log_t *log, int *failures)
{
	fn_build(c, d, fn, style, prec);
	snprintf(c->name, sizeof c->name, "%s%s%s%s", o->prefix,
		 o->library && style == STYLE_PAPER ? "paper_" : "", fn->base, prec_suffix(prec));
	c->t.helper = o->library ? "axisrot__" : nm->helper;
	c->t.fma = o->fma && style == STYLE_ACCURATE;
	if (uses_dd(o, fn, style, prec)) {
		snprintf(c->dd, sizeof c->dd, "%sdd%s", c->t.helper, prec_suffix(prec));
		c->t.dd = c->t.ddtype = c->dd;
	}
	if (!fn_prove(c, log))
		(*failures)++;
}

static void emit_function(FILE *out, derivation_t *d, const fn_spec_t *fn, style_t style,
			  prec_id prec, const emit_opts_t *o, const names_t *nm, proof_log_t *log,
			  int *failures)
{
	fn_ctx_t c;
	char lhs_buf[16][16], *lhs[16], names[12][8];
	const char *type = prec_type(prec), *sig = kind_signature(fn->kind);
	const char *eval = prec_eval(prec, style);
	const char *target_var = fn->kind == K_LINE_POINT || fn->kind == K_AXIS_POINT ? "p" : "m";
	const char *ok = o->library ? "AXISROT_" : nm->status;
	int nparams, printed[16], roots[16];
	/* the accurate style writes its output directly (see below); the
	   paper style computes into a local first, to check its range */
	int direct = fn->status && (style == STYLE_ACCURATE || fn->kind >= K_RX);
	build_named(&c, d, fn, style, prec, o, nm, log, failures);
	/* entry e goes to cell cell_of(e) */
	for (int e = 0; e < c.nout; e++) {
		int k = c.cols ? cell_of(o, e / c.cols, e % c.cols, c.cols) : e;
		printed[k] = e;
	}
	for (int k = 0; k < c.nout; k++)
		roots[k] = c.root[printed[k]];
	if (!prove_cells(&c, o, printed, log))
		(*failures)++;

	fprintf(out, "\n/* %s -- %s style.\n   %s.\n   Article %s; derivation: docs/derivation.md#%s */\n",
		c.name, style == STYLE_PAPER ? "paper" : "accurate", fn->summary, fn->section, fn->anchor);
	if (!o->library && (o->column_major || o->row_vectors) && c.cols)
		fprintf(out, "/* %s: m[%s] is row i, column j of %s. */\n", c.name,
			o->column_major ? "j][i" : "i][j", o->row_vectors ? "the transpose (row vectors, v' = v m)" : "the matrix (column vectors, v' = m v)");
	if (o->qualifier)
		fprintf(out, "%s ", o->qualifier);
	if (o->header_only)
		fputs("static inline ", out);
	if (o->library && c.t.dd && prec == PREC_DOUBLE)
		fputs("AXISROT__CLONES ", out);    /* fma in hardware, where the CPU has it */
	fprintf(out, "%s %s(", fn->status ? "int" : "void", c.name);
	print_params(out, sig, type, (int)strlen(c.name) + 6);
	fputs(")\n{\n", out);
	nparams = scalar_params(sig, names);
	if (fn->status) {
		fputs("\tif (!(", out);
		for (int i = 0; i < nparams; i++)
			fprintf(out, "%sisfinite(%s)", i ? " && " : "", names[i]);
		fprintf(out, "))\n\t\treturn %sEINVAL;\n", ok);
		if (fn->kind == K_TWO_POINT)
			fprintf(out, "\tif (a == d && b == e && c == f)\n\t\treturn %sEZERO;\n", ok);
		else if (fn->kind == K_T_XZ || fn->kind == K_T_Z)
			fprintf(out, "\tif (u == 0 && v == 0)\n\t\treturn w == 0 ? %sEZERO : %sEPARALLEL;\n", ok, ok);
		else
			fprintf(out, "\tif (u == 0 && v == 0 && w == 0)\n\t\treturn %sEZERO;\n", ok);
		if (direct) {
			/* no result can overflow while every position is below
			   MAX/32: R - I has norm at most 2 and the direction is
			   normalized; so nothing is checked after the computation */
			int first = 1;
			for (int i = 0; i < nparams; i++)
				if (strchr("abcdefxyz", names[i][0]) && names[i][1] == 0) {
					if (first)
						fprintf(out, "\tconst %s lim = %s / 32;\n\tif (!(", type,
							!strcmp(type, "float") ? "FLT_MAX" : !strcmp(type, "double") ? "DBL_MAX" : "LDBL_MAX");
					fprintf(out, "%sfabs%s(%s) <= lim", first ? "" : " && ", prec_suffix(prec), names[i]);
					first = 0;
				}
			if (!first)
				fprintf(out, "))\n\t\treturn %sERANGE;\n", ok);
		} else {
			fprintf(out, "\t%s res[%d]", type, c.rows);
			if (c.cols)
				fprintf(out, "[%d]", c.cols);
			fputs(";\n", out);
		}
	}
	for (int k = 0; k < c.nout; k++) {
		const char *dst = fn->status && !direct ? "res" : target_var;
		if (c.cols)
			snprintf(lhs_buf[k], sizeof lhs_buf[k], "%s[%d][%d]", dst, k / c.cols, k % c.cols);
		else
			snprintf(lhs_buf[k], sizeof lhs_buf[k], "%s[%d]", dst, k);
		lhs[k] = lhs_buf[k];
	}
	tree_print(out, &c.t, roots, lhs, c.nout, "\t", strcmp(eval, type) != 0 ? type : NULL);
	if (style == STYLE_PAPER && fn->status && !fn->unit && fn->kind <= K_TWO_POINT && !c.unsimplified) {
		/* the article's L = u^2 + v^2 + w^2, unscaled: below MIN/EPSILON its
		   squares lose bits to underflow, above MAX it is infinite */
		const char *p = strcmp(eval, "float") == 0 ? "FLT" : strcmp(eval, "double") == 0 ? "DBL" : "LDBL";
		fprintf(out, "\tif (!(L >= %s_MIN / %s_EPSILON && L <= %s_MAX))\n\t\treturn %sERANGE;\n",
			p, p, p, ok);
	}
	if (fn->status && direct) {
		fprintf(out, "\treturn %sOK;\n", ok);
	} else if (fn->status) {
		const char *cell = c.cols ? "&res[0][0]" : "res", *dst = c.cols ? "&m[0][0]" : "p";
		fprintf(out, "\tif (!%sfinite%s(%s, %d))\n\t\treturn %sERANGE;\n",
			o->library ? "axisrot__" : nm->helper, prec_suffix(prec), cell, c.nout, ok);
		fprintf(out, "\tfor (int i = 0; i < %d; i++)\n\t\t(%s)[i] = (%s)[i];\n\treturn %sOK;\n",
			c.nout, dst, cell, ok);
	}
	fputs("}\n", out);
	fn_release(&c);
}

/* A batch function: the point function's proved expressions, with what
   does not depend on the point computed once before the loop. */
static void emit_batch(FILE *out, derivation_t *d, const fn_spec_t *fn, style_t style,
		       prec_id prec, const emit_opts_t *o, const names_t *nm, proof_log_t *log,
		       int *failures)
{
	static const char *const loop[] = {"px", "py", "pz", NULL};
	static const char *const scalars[] = {"a", "b", "c", "u", "v", "w", "theta"};
	fn_ctx_t c;
	const char *type = prec_type(prec), *eval = prec_eval(prec, style);
	const char *ok = o->library ? "AXISROT_" : nm->status;
	const char *cast = strcmp(eval, type) != 0 ? type : NULL;
	const char *big = strcmp(type, "float") == 0 ? "FLT_MAX" : strcmp(type, "double") == 0 ? "DBL_MAX" : "LDBL_MAX";
	const char *s = prec_suffix(prec);
	int soa = fn->batch == 2;
	char *lhs[3], lhs_buf[3][16];
	build_named(&c, d, fn, style, prec, o, nm, log, failures);
	fprintf(out, "\n/* %s -- %s style.\n   %s.\n   Each point as %s; article %s; derivation: docs/derivation.md#%s */\n",
		c.name, style == STYLE_PAPER ? "paper" : "accurate", fn->summary,
		fn->unit ? "axisrot_line_point_unit" : "axisrot_line_point", fn->section, fn->anchor);
	if (o->qualifier)
		fprintf(out, "%s ", o->qualifier);
	if (o->header_only)
		fputs("static inline ", out);
	else if (o->library)
		fputs("AXISROT__CLONES ", out);    /* vector units, where the CPU has them */
	fprintf(out, "%s %s(", fn->status ? "int" : "void", c.name);
	print_params(out, soa ? "T *x, T *y, T *z, size_t n, T a, T b, T c, T u, T v, T w, T theta"
			      : "T (*out)[3], const T (*in)[3], size_t n, T a, T b, T c, T u, T v, T w, T theta",
		     type, (int)strlen(c.name) + 6);
	fputs(")\n{\n", out);
	if (fn->status) {
		/* all input, every point included, is checked before anything is
		   written: a rotation keeps the distance to the line, so no result
		   overflows while every magnitude stays below MAX/32.  The scan is
		   comparisons only, so that it vectorizes; NaN fails them too. */
		const char *X = soa ? "x[i]" : "in[i][0]", *Y = soa ? "y[i]" : "in[i][1]", *Z = soa ? "z[i]" : "in[i][2]";
		fputs("\tif (!(", out);
		for (int i = 0; i < 7; i++)
			fprintf(out, "%sisfinite(%s)", i ? " && " : "", scalars[i]);
		fprintf(out, "))\n\t\treturn %sEINVAL;\n", ok);
		fprintf(out, "\tif (u == 0 && v == 0 && w == 0)\n\t\treturn %sEZERO;\n", ok);
		fprintf(out, "\tconst %s lim = %s / 32;\n", type, big);
		fprintf(out, "\tint out_of_range = !(fabs%s(a) <= lim && fabs%s(b) <= lim && fabs%s(c) <= lim);\n", s, s, s);
		/* in blocks of 8, a fixed count, so that it vectorizes at -O2 */
		fprintf(out, "\tsize_t k = 0;\n\tfor (; k + 8 <= n; k += 8) {\n\t\tint bad = 0;\n"
			"\t\tfor (size_t i = k; i < k + 8; i++)\n"
			"\t\t\tbad |= !(fabs%s(%s) <= lim) | !(fabs%s(%s) <= lim) | !(fabs%s(%s) <= lim);\n"
			"\t\tout_of_range |= bad;\n\t}\n"
			"\tfor (size_t i = k; i < n; i++)\n"
			"\t\tout_of_range |= !(fabs%s(%s) <= lim) | !(fabs%s(%s) <= lim) | !(fabs%s(%s) <= lim);\n",
			s, X, s, Y, s, Z, s, X, s, Y, s, Z);
		fprintf(out, "\tif (out_of_range) {\n"
			"\t\tfor (size_t i = 0; i < n; i++)\n"
			"\t\t\tif (!(isfinite(%s) && isfinite(%s) && isfinite(%s)))\n"
			"\t\t\t\treturn %sEINVAL;\n"
			"\t\treturn %sERANGE;\n\t}\n", X, Y, Z, ok, ok);
	}
	tree_print_part(out, &c.t, c.root, NULL, 3, "\t", cast, loop, PRINT_INVARIANT);
	if (style == STYLE_PAPER && fn->status && !c.unsimplified) {
		const char *p = strcmp(eval, "float") == 0 ? "FLT" : strcmp(eval, "double") == 0 ? "DBL" : "LDBL";
		fprintf(out, "\tif (!(L >= %s_MIN / %s_EPSILON && L <= %s_MAX))\n\t\treturn %sERANGE;\n",
			p, p, p, ok);
	}
	/* Blocks of 8 points, read into a local block and computed into a
	   local result, then copied out: the loops have a fixed count and no
	   stores through the caller's pointers, so the compiler's cheapest
	   vector cost model (-O2) vectorizes them, and out may equal in. */
	fputs("\tsize_t i = 0;\n\tfor (; i + 8 <= n; i += 8) {\n", out);
	if (soa)    /* three unit-stride blocks */
		fprintf(out, "\t\t%s bx[8], by[8], bz[8], rx[8], ry[8], rz[8];\n"
			"\t\tfor (int j = 0; j < 8; j++) {\n\t\t\tbx[j] = x[i + j];\n"
			"\t\t\tby[j] = y[i + j];\n\t\t\tbz[j] = z[i + j];\n\t\t}\n", type);
	else
		fprintf(out, "\t\t%s blk[8][3], res[8][3];\n"
			"\t\tfor (int j = 0; j < 8; j++) {\n\t\t\tblk[j][0] = in[i + j][0];\n"
			"\t\t\tblk[j][1] = in[i + j][1];\n\t\t\tblk[j][2] = in[i + j][2];\n\t\t}\n", type);
	fputs("\t\tfor (int j = 0; j < 8; j++) {\n", out);
	if (soa)
		fprintf(out, "\t\t\tconst %s px = bx[j], py = by[j], pz = bz[j];\n", type);
	else
		fprintf(out, "\t\t\tconst %s px = blk[j][0], py = blk[j][1], pz = blk[j][2];\n", type);
	for (int k = 0; k < 3; k++) {
		if (soa)
			snprintf(lhs_buf[k], sizeof lhs_buf[k], "r%c[j]", "xyz"[k]);
		else
			snprintf(lhs_buf[k], sizeof lhs_buf[k], "res[j][%d]", k);
		lhs[k] = lhs_buf[k];
	}
	tree_print_part(out, &c.t, c.root, lhs, 3, "\t\t\t", cast, loop, PRINT_VARIANT);
	fputs("\t\t}\n", out);
	if (soa)
		fputs("\t\tfor (int j = 0; j < 8; j++) {\n\t\t\tx[i + j] = rx[j];\n"
		      "\t\t\ty[i + j] = ry[j];\n\t\t\tz[i + j] = rz[j];\n\t\t}\n", out);
	else
		fputs("\t\tfor (int j = 0; j < 8; j++) {\n\t\t\tout[i + j][0] = res[j][0];\n"
		      "\t\t\tout[i + j][1] = res[j][1];\n\t\t\tout[i + j][2] = res[j][2];\n\t\t}\n", out);
	fputs("\t}\n", out);
	/* the last n mod 8 points, the same expressions */
	fputs("\tfor (; i < n; i++) {\n", out);
	if (soa)
		fprintf(out, "\t\tconst %s px = x[i], py = y[i], pz = z[i];\n", type);
	else
		fprintf(out, "\t\tconst %s px = in[i][0], py = in[i][1], pz = in[i][2];\n", type);
	for (int k = 0; k < 3; k++) {
		if (soa)
			snprintf(lhs_buf[k], sizeof lhs_buf[k], "%c[i]", "xyz"[k]);
		else
			snprintf(lhs_buf[k], sizeof lhs_buf[k], "out[i][%d]", k);
		lhs[k] = lhs_buf[k];
	}
	tree_print_part(out, &c.t, c.root, lhs, 3, "\t\t", cast, loop, PRINT_VARIANT);
	fputs("\t}\n", out);
	if (fn->status)
		fprintf(out, "\treturn %sOK;\n", ok);
	fputs("}\n", out);
	fn_release(&c);
}

/* The helpers a caller's file needs, in place of axisrot-internal.h. */
static void emit_helpers(FILE *out, const emit_opts_t *o, const names_t *nm)
{
	const char *q = o->qualifier ? o->qualifier : "";
	const char *sp = o->qualifier ? " " : "";
	static const char *const codes[] = {"OK 0", "EZERO 1", "EINVAL 2", "ERANGE 3", "EPARALLEL 4"};
	fputs("\n/* Status: 0 on success; on an error the output is left untouched. */\n", out);
	for (size_t i = 0; i < sizeof codes / sizeof codes[0]; i++) {
		char name[64];
		snprintf(name, sizeof name, "%s%s", nm->status, codes[i]);
		*strchr(name, ' ') = 0;
		fprintf(out, "#ifndef %s\n#define %s%s\n#endif\n", name, nm->status, codes[i]);
	}
	for (int p = 0; p < NPRECS; p++) {
		const char *t = prec_type((prec_id)p), *s = prec_suffix((prec_id)p);
		/* the double helpers serve float, evaluated in double */
		if (!((o->types >> p) & 1) && !(p == PREC_DOUBLE && (o->types & (1 << PREC_FLOAT))))
			continue;
		int low = p == PREC_LONG_DOUBLE ? -16380 : -1020;
		if (p != PREC_FLOAT)
			fprintf(out, "\n/* 2^-e, e the binary exponent of max(|u|, |v|, |w|), at least\n"
				"   %d: it scales the direction exactly, its largest component into\n"
				"   [0.5, 1) */\n"
				"%s%sstatic inline %s %sscale%s(%s u, %s v, %s w)\n{\n"
				"\t%s m = fabs%s(u) > fabs%s(v) ? fabs%s(u) : fabs%s(v);\n\tint e;\n"
				"\tm = m > fabs%s(w) ? m : fabs%s(w);\n"
				"\t(void)frexp%s(m, &e);\n\te = e < %d ? %d : e;\n"
				"\treturn ldexp%s(1, -e);\n}\n", low,
				q, sp, t, nm->helper, s, t, t, t, t, s, s, s, s, s, s, s, low, low, s);
		if ((o->types >> p) & 1)
			fprintf(out, "\n%s%sstatic inline int %sfinite%s(const %s *x, int n)\n{\n"
				"\tfor (int i = 0; i < n; i++)\n\t\tif (!isfinite(x[i]))\n\t\t\treturn 0;\n\treturn 1;\n}\n",
				q, sp, nm->helper, s, t);
	}
}

int emit_c(FILE *out, derivation_t *d, const emit_opts_t *o, const char *banner, proof_log_t *log)
{
	int failures = 0;
	names_t nm;
	char guard[80];
	make_names(&nm, o);
	snprintf(guard, sizeof guard, "%sROTATIONS_H", nm.status);
	fprintf(out, "/* Generated by `%s`; do not edit. */\n", banner);
	if (o->library) {
		fprintf(out, "/* axisrot, %s precision: the rotations of G. Murray, \"Rotation About an\n"
			"   Arbitrary Axis in 3 Dimensions\", derived from gen/murray.txt.  Every\n"
			"   expression below was proved equal to the product of the article's step\n"
			"   matrices when it was generated. */\n", prec_type(PREC_DOUBLE + __builtin_ctz((unsigned)o->types)));
		fputs("#include <float.h>\n#include <math.h>\n\n#include \"axisrot.h\"\n#include \"axisrot-internal.h\"\n", out);
		print_dd_helpers(out, o, "axisrot__");
	} else {
		fputs("/* Rotations about an arbitrary axis or line, after G. Murray, \"Rotation\n"
		      "   About an Arbitrary Axis in 3 Dimensions\", generated by axisrot-gen.\n"
		      "   Every expression below was proved equal to the product of the\n"
		      "   article's step matrices when it was generated.  Points are columns\n"
		      "   (x, y, z, 1) unless stated; theta in radians, right-handed. */\n", out);
		if (o->header_only)
			fprintf(out, "#ifndef %s\n#define %s\n\n", guard, guard);
		fputs("#include <float.h>\n#include <math.h>\n#include <stddef.h>\n", out);
		emit_helpers(out, o, &nm);
		print_dd_helpers(out, o, nm.helper);
	}
	for (int p = 0; p < NPRECS; p++) {
		if (!((o->types >> p) & 1))
			continue;
		for (int i = 0; i < fn_count; i++) {
			if (!emit_selects(o, &fn_catalog[i]))
				continue;
			for (int s = 0; s < 2; s++) {
				if (!((o->styles >> s) & 1) || (s != STYLE_ACCURATE && !fn_catalog[i].both_styles))
					continue;
				if (fn_catalog[i].batch)
					emit_batch(out, d, &fn_catalog[i], (style_t)s, (prec_id)p, o, &nm, log, &failures);
				else
					emit_function(out, d, &fn_catalog[i], (style_t)s, (prec_id)p, o, &nm, log, &failures);
			}
		}
	}
	if (o->header_only)
		fprintf(out, "\n#endif /* %s */\n", guard);
	return failures;
}
