/* SPDX-License-Identifier: MIT */
#define _POSIX_C_SOURCE 200809L   /* open_memstream */
/* emit -- C text: each function of the catalog, built and proved by
   build.c, printed with its checks in the library's conventions or in the
   caller's */
#include "emit.h"

#include <ctype.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>

#include "bound-table.h"
#include "dd.h"
#include "fast-trig.h"
#include "gappa-table.h"
#include "reparse.h"
#include "util.h"

/* The signature, with T for the type: the output, then the parameters. */
static char *signature(const fn_spec_t *fn)
{
	const char *names[FN_MAX_PARAMS];
	int n = fn_params(fn, names);
	size_t size = 64;
	char *sig, outputs[64];
	fn_outputs(fn, "T", outputs, sizeof outputs);
	for (int i = 0; i < n; i++)
		size += strlen(names[i]) + 4;
	sig = xmalloc(size);
	strcpy(sig, fn->batch == BATCH_AOS ? "T (*out)[3], const T (*in)[3], size_t n"
		    : fn->batch == BATCH_SOA ? "T *x, T *y, T *z, size_t n" : outputs);
	for (int i = 0; i < n; i++) {
		strcat(sig, ", T ");
		strcat(sig, names[i]);
	}
	return sig;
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

void emit_opts_library(emit_opts_t *o)
{
	memset(o, 0, sizeof *o);
	o->library = 1;
	o->prefix = "axisrot_";
	o->types = 1 << PREC_DOUBLE;
	o->styles = STYLES_ALL;
}

void emit_opts_user(emit_opts_t *o)
{
	memset(o, 0, sizeof *o);
	o->prefix = "axisrot_";
	o->types = 1 << PREC_DOUBLE;
	o->styles = STYLE_BIT(STYLE_ACCURATE);
}

int emit_selects(const emit_opts_t *o, const fn_spec_t *fn)
{
	if (o->library && fn->user)
		return 0;
	if (o->nonly) {
		int named = 0;
		for (int k = 0; k < o->nonly; k++)
			named |= strcmp(fn->name, o->only[k]) == 0;
		if (!named)
			return 0;
	}
	if (o->forms) {
		/* --form selects among the rotations about a line or an axis */
		if (fn->form == FORM_NONE)
			return o->nonly > 0;
		return (o->forms >> (fn->form == FORM_UNIT ? 1 : 0)) & 1;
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

/* The storage cell of output e: a matrix's entry by cell_of; a matrix's
   derivatives (m, then each D[k]) each r x r slab so, as m is stored; a
   point and its Jacobian as they are (p is no matrix, J[i][k] = dp_i/dq_k
   in every convention). */
static int out_cell(const fn_ctx_t *c, const emit_opts_t *o, int e)
{
	int r = c->rows;
	if (c->cols)
		return cell_of(o, e / c->cols, e % c->cols, c->cols);
	if (c->fn->shape == SHAPE_MATRIX_DERIV)
		return e / (r * r) * r * r + cell_of(o, e % (r * r) / r, e % r, r);
	return e;
}

/* The output that storage cell k must hold: out_cell's inverse, from
   entry_of. */
static int out_entry(const fn_ctx_t *c, const emit_opts_t *o, int k)
{
	int r = c->rows;
	if (c->cols)
		return entry_of(o, k, c->cols);
	if (c->fn->shape == SHAPE_MATRIX_DERIV)
		return k / (r * r) * r * r + entry_of(o, k % (r * r), r);
	return k;
}

static void log_line(proof_log_t *log, const fn_ctx_t *c, int bad, const char *fmt, ...)
	__attribute__((format(printf, 4, 5)));

static void log_line(proof_log_t *log, const fn_ctx_t *c, int bad, const char *fmt, ...)
{
	va_list ap;
	char what[320];
	if (!log)
		return;
	va_start(ap, fmt);
	vsnprintf(what, sizeof what, fmt, ap);
	va_end(ap);
	if (bad)
		proof_log_fail(log, c->d->art.file, fn_data_line(c), what);
	log->proved += !bad;
	if (log->out)
		fprintf(log->out, "%s%s\n", bad ? "NOT PROVED: " : "proved: ", what);
}

/* Each printed cell holds the value of the entry its conventions define. */
static int prove_cells(fn_ctx_t *c, const emit_opts_t *o, const int *printed, proof_log_t *log)
{
	int bad = 0;
	rat_t want, diff;
	if ((!c->cols && c->fn->shape != SHAPE_MATRIX_DERIV) || (!o->column_major && !o->row_vectors))
		return 1;    /* nothing moved: fn_prove covered it */
	rat_init(want);
	rat_init(diff);
	for (int k = 0; k < c->nout; k++) {
		fn_goal(want, c, out_entry(c, o, k));
		rat_sub(diff, tree_value(&c->t, c->root[printed[k]]), want);
		rat_normalize(diff, c->rel);
		bad |= !poly_is_zero(diff->num);
	}
	log_line(log, c, bad, "emitted %s stores the entries of %s%s in %s order", c->name,
		 o->row_vectors ? "M^T (row vectors)" : "M", c->cols ? "" : " and of each dM/dq",
		 o->column_major ? "column-major" : "row-major");
	rat_clear(want);
	rat_clear(diff);
	return !bad;
}

/* Names derived from the prefix: helpers and status codes. */
typedef struct {
	char *helper;           /* "sim__" */
	char *status;           /* "SIM_" */
	const char *ok;         /* the status codes' prefix in this file */
} names_t;

static void make_names(names_t *nm, const emit_opts_t *o)
{
	size_t n = strlen(o->prefix), k = 0;
	nm->helper = xmalloc(n + 2);
	sprintf(nm->helper, "%s_", o->prefix);
	nm->status = xmalloc(n + 2);
	for (const char *p = o->prefix; *p; p++)
		nm->status[k++] = (char)toupper((unsigned char)*p);
	if (k == 0 || nm->status[k - 1] != '_')
		nm->status[k++] = '_';
	nm->status[k] = 0;
	nm->ok = o->library ? "AXISROT_" : nm->status;
	if (o->library) {
		free(nm->helper);
		nm->helper = xstrdup("axisrot__");
	}
}

static void free_names(names_t *nm)
{
	free(nm->helper);
	free(nm->status);
}

/* Double-word arithmetic where fn_double_word says so, but with --plain. */
static int uses_dd(const emit_opts_t *o, const fn_spec_t *fn, style_t style, prec_id prec)
{
	return fn_double_word(fn, style, prec) && !o->plain;
}

/* The fast style's derivatives: the point and its derivatives in the
   point and P1 (entries of R and I - R) in plain arithmetic, as the point
   function computes them; the other derivatives, polynomials of degree up
   to five whose plain evaluation loses some 6 ulps, in double-word
   arithmetic from the same plain sin and cos (print_fast_derived).  Not
   --plain's, which changes the accurate style only: their tree is built,
   and its fmas planned (fma.c), for that split, and printed whole in
   plain arithmetic it was not the tree proved ("the printed C is not the
   proved tree", and nothing written). */
static int fast_derived_dd(const fn_spec_t *fn, style_t style, prec_id prec)
{
	return fn_fast_double_word_part(fn, style, prec);
}

/* Does the function take sin and cos of radians from the helper of
   fast-trig.c: the fast style evaluated in double (a derivative's
   double-word part reads them plain, as its plain part), but with
   --libm-trig */
static int uses_fast_trig(const emit_opts_t *o, style_t style, prec_id prec)
{
	return style == STYLE_FAST && prec_eval(prec, style) == &precs[PREC_DOUBLE] && !o->libm_trig;
}

/* Does a function of the selection (the catalog's, or the data file's:
   user, nuser) take them? */
static int any_fast_trig(const emit_opts_t *o, const fn_spec_t *user, int nuser)
{
	for (int p = 0; p < NPRECS; p++) {
		if (!((o->types >> p) & 1))
			continue;
		for (int i = 0; i < fn_count + nuser; i++) {
			const fn_spec_t *fn = i < fn_count ? &fn_catalog[i] : &user[i - fn_count];
			if (emit_selects(o, fn) && (o->styles & fn->styles & STYLE_BIT(STYLE_FAST))
			    && uses_fast_trig(o, STYLE_FAST, (prec_id)p))
				return 1;
		}
		if (o->njacobian && (o->styles & STYLE_BIT(STYLE_FAST)) && uses_fast_trig(o, STYLE_FAST, (prec_id)p))
			return 1;
	}
	return 0;
}

/* Does a function of the selection take sin and cos of degrees from the
   fast style's helper of degrees (fast-trig.c), as uses_fast_trig: with
   entries, an elementary rotation's (the article's entries: sind and
   cosd), else the others' (sin and 1 - cos, sinvers_deg)? */
static int any_fast_trig_deg(const emit_opts_t *o, const fn_spec_t *user, int nuser, int entries)
{
	for (int p = 0; p < NPRECS; p++) {
		if (!((o->types >> p) & 1) || !uses_fast_trig(o, STYLE_FAST, (prec_id)p))
			continue;
		for (int i = 0; i < fn_count + nuser; i++) {
			const fn_spec_t *fn = i < fn_count ? &fn_catalog[i] : &user[i - fn_count];
			if (fn->degrees && (fn->build == BUILD_ENTRIES) == entries && emit_selects(o, fn)
			    && (o->styles & fn->styles & STYLE_BIT(STYLE_FAST)))
				return 1;
		}
	}
	return 0;
}

/* "static inline ", or "static " where the qualifier says inline
   (__forceinline__). */
static const char *inline_word(const emit_opts_t *o)
{
	return o->qualifier && strstr(o->qualifier, "inline") ? "static " : "static inline ";
}

/* HELPER_UNUSED, once: a helper a file does not call is no warning */
static void print_unused_macro(FILE *out, const char *helper)
{
	fprintf(out, "\n#ifndef %sUNUSED\n#if defined(__GNUC__)\n#define %sUNUSED __attribute__((unused))\n#else\n"
		"#define %sUNUSED\n#endif\n#endif\n", helper, helper, helper);
}

/* Does the options' selection take an angle in degrees in a type
   evaluated in prec (double: double's and float's)? */
static int any_degrees(const emit_opts_t *o, prec_id prec)
{
	int types = 0;
	for (int q = 0; q < NPRECS; q++)
		if (((o->types >> q) & 1) && precs[q].accurate_eval == prec)
			types = 1;
	if (!types || precs[prec].accurate_eval != prec)
		return 0;
	for (int i = 0; i < fn_count; i++)
		if (fn_catalog[i].degrees && emit_selects(o, &fn_catalog[i]) && (o->styles & fn_catalog[i].styles))
			return 1;
	return 0;
}

/* Does uses_dd say so for one of the functions the options select? */
static int selected_uses_dd(const emit_opts_t *o, const fn_spec_t *fn, prec_id prec)
{
	return emit_selects(o, fn)
	       && (((o->styles & fn->styles & STYLE_BIT(STYLE_ACCURATE)) && uses_dd(o, fn, STYLE_ACCURATE, prec))
		   || ((o->styles & fn->styles & STYLE_BIT(STYLE_FAST)) && fast_derived_dd(fn, STYLE_FAST, prec)));
}

/* Does any function the options select, of the catalog or of the data
   file (user, nuser), use the double-word type of prec?  The sine and
   cosine of degrees (rx_deg, ...) take it wherever there is one, in every
   style, so that they are the same whatever else is emitted. */
static int any_uses_dd(const emit_opts_t *o, prec_id prec, const fn_spec_t *user, int nuser)
{
	if (!o->plain && precs[prec].double_word && any_degrees(o, prec))
		return 1;
	if (!((o->types >> prec) & 1))
		return 0;
	/* --jacobian's functions are the catalog's or the data file's */
	if ((o->styles & STYLE_BIT(STYLE_FAST)) && o->njacobian && precs[prec].double_word)
		return 1;
	for (int i = 0; i < fn_count; i++)
		if (selected_uses_dd(o, &fn_catalog[i], prec))
			return 1;
	for (int i = 0; i < nuser; i++)
		if (selected_uses_dd(o, &user[i], prec))
			return 1;
	return 0;
}

/* sin and cos of x degrees, each the double-word one rounded, from one
   evaluation of both: where the compiler can be told (GCC's and clang's
   attribute const, in C: a complex return is a value it can reuse; not in
   C++ or CUDA), a rotation's sind and cosd of one angle are one call.
   It is const: it reads and writes no memory, and calls fmod only on a
   finite x, which sets no errno.  Not inlined, it is compiled for a
   target of its own: where clones is set (the library's double), the
   clones'; without them its double-word products called libm's fma even
   from a caller's fma clone (R_x in degrees took 29 ns, not 21). */
static void print_sincosd_pair(FILE *out, const char *q, const char *sp, const char *helper, const char *s,
	const char *t, int clones)
{
	fprintf(out, "\n#if defined(__GNUC__) && !defined(__cplusplus) && !defined(__CUDACC__) "
		"&& !defined(__STDC_NO_COMPLEX__)\n#define %ssincosd%s_PAIR 1\n", helper, s);
	fprintf(out, "/* sin x and cos x, x in degrees, as the real and imaginary parts: one\n"
		"   evaluation, which the compiler reuses for every call of the same x */\n");
	fprintf(out, "%s%sstatic %s__attribute__((const, noinline, unused)) %s _Complex %ssincosd%s(%s x)\n{\n", q,
		sp, clones ? "AXISROT__CLONES " : "", t, helper, s, t);
	fprintf(out, "\t%s _Complex z;\n\t%sdd%s_sc sc;\n", t, helper, s);
	fprintf(out, "\tif (!isfinite(x)) {\n\t\t__real__ z = x - x;\n\t\t__imag__ z = x - x;\n\t\treturn z;\n\t}\n");
	fprintf(out, "\tsc = %sdd%s_sincos_deg(x);\n", helper, s);
	fprintf(out, "\t__real__ z = %sdd%s_round(sc.s) + (%s)0;\n\t__imag__ z = %sdd%s_round(sc.c) + (%s)0;\n"
		"\treturn z;\n}\n#endif\n", helper, s, t, helper, s, t);
}

/* Are the sine and cosine of degrees the double-word ones rounded?  Where
   the type has double-words and --plain is not given: in every style
   alike, whatever else is emitted (under --plain, the fast style's
   derivatives keep their double-word part, and the degrees are plain). */
static int degrees_dd(const emit_opts_t *o, prec_id prec)
{
	return !o->plain && precs[prec].double_word;
}

/* The helpers of angles in degrees, for each type that evaluates them:
   HELPER_sinvers_deg (sin and 1 - cos, in plain arithmetic, for the fast
   style and --plain), HELPER_sind and HELPER_cosd (the double-word ones
   rounded where there are double-words, degrees_dd; plain otherwise).
   Guarded. */
static void print_degree_helpers(FILE *out, const emit_opts_t *o, const char *helper)
{
	for (int p = 0; p < NPRECS; p++) {
		const char *t = precs[p].type, *s = precs[p].suffix, *L = precs[p].csuffix;
		const char *q = o->qualifier ? o->qualifier : "", *sp = o->qualifier ? " " : "";
		int bits = precs[p].bits;
		if (!any_degrees(o, (prec_id)p))
			continue;
		print_unused_macro(out, helper);
		fprintf(out, "\n#ifndef %ssinvers_deg%s_DEFINED\n#define %ssinvers_deg%s_DEFINED\n", helper, s, helper, s);
		fprintf(out, "/* sin x and 1 - cos x, x in degrees, in plain arithmetic: x reduced\n"
			"   exactly (by fmod, then to the nearest quarter turn: the rest r in\n"
			"   [-45, 45] is exact), sin and cos of r/2 in radians, then the quarter\n"
			"   turns, exactly: at a multiple of 90 both are exact */\n");
		fprintf(out, "typedef struct {\n\t%s s, v;\n} %ssv%s;\n\n", t, helper, s);
		fprintf(out, "%s%s%s%sUNUSED %ssv%s %ssinvers_deg%s(%s x)\n{\n", q, sp, inline_word(o), helper, helper, s,
			helper, s, t);
		fprintf(out, "\t%ssv%s out;\n\t%s d, k, h, sh, ch, sn, vs, cs;\n\tint quarter;\n", helper, s, t);
		fprintf(out, "\tif (!isfinite(x)) {\n\t\tout.s = out.v = x - x;\n\t\treturn out;\n\t}\n");
		fprintf(out, "\td = fmod%s(x, (%s)360);\n\tk = rint%s(d / (%s)90);\n\tquarter = ((int)k + 4) & 3;\n",
			s, t, s, t);
		/* deg-bound.c (deg_bound_plain) bounds these operations' error:
		   an edit here must be followed there */
		fprintf(out, "\th = (d - k * (%s)90) * ", t);
		print_pi_over(out, 360, bits, 0, L);
		fprintf(out, ";\n\tsh = sin%s(h);\n\tch = cos%s(h);\n", s, s);
		fprintf(out, "\tsn = 2 * sh * ch;\n\tvs = 2 * sh * sh;\n\tcs = 1 - vs;\n");
		fprintf(out, "\tswitch (quarter) {\n\tcase 0: out.s = sn; out.v = vs; break;\n"
			"\tcase 1: out.s = cs; out.v = 1 + sn; break;\n"
			"\tcase 2: out.s = -sn; out.v = 2 - vs; break;\n"
			"\tdefault: out.s = -cs; out.v = 1 - sn; break;\n\t}\n\treturn out;\n}\n");
		/* sind and cosd */
		if (degrees_dd(o, (prec_id)p))
			print_sincosd_pair(out, q, sp, helper, s, t, o->library && p == PREC_DOUBLE);
		for (int k = 0; k < 2; k++) {
			const char *fn = k ? "cosd" : "sind";
			if (degrees_dd(o, (prec_id)p)) {
				/* inlined as the double-word helpers are, into the caller's
				   clone; in C with GCC or clang, both parts of one call of
				   the pair above */
				fprintf(out, "\n%s%s%sdd%s_INLINE %s %s%s%s(%s x)\n{\n", q, sp, helper, s, t, helper, fn, s, t);
				fprintf(out, "#ifdef %ssincosd%s_PAIR\n\treturn __%s__ %ssincosd%s(x);\n#else\n", helper, s,
					k ? "imag" : "real", helper, s);
				fprintf(out, "\treturn %sdd%s_%s(x);\n#endif\n}\n", helper, s, fn);
			} else {
				fprintf(out, "\n%s%s%s%sUNUSED %s %s%s%s(%s x)\n{\n", q, sp, inline_word(o), helper, t, helper,
					fn, s, t);
				fprintf(out, "\t%s d, k, r;\n\tint quarter;\n\tif (!isfinite(x))\n\t\treturn x - x;\n", t);
				fprintf(out, "\td = fmod%s(x, (%s)360);\n\tk = rint%s(d / (%s)90);\n"
					"\tquarter = (((int)k + 4) & 3) + %d;\n\tr = (d - k * (%s)90) * ", s, t, s, t, k, t);
				print_pi_over(out, 180, bits, 0, L);
				/* a zero is +0 (cos 90, sin 180), as the double-word one's */
				fprintf(out, ";\n\tswitch (quarter & 3) {\n\tcase 0: return sin%s(r) + 0;\n"
					"\tcase 1: return cos%s(r);\n\tcase 2: return -sin%s(r) + 0;\n"
					"\tdefault: return -cos%s(r);\n\t}\n}\n", s, s, s, s);
			}
		}
		fputs("#endif\n", out);
	}
}

/* The qualifier and a space, or "", to free */
static char *qualifier_word(const emit_opts_t *o)
{
	char *qual = xmalloc((o->qualifier ? strlen(o->qualifier) : 0) + 2);
	sprintf(qual, "%s%s", o->qualifier ? o->qualifier : "", o->qualifier ? " " : "");
	return qual;
}

/* Are the fast style's sine and cosine by fma (fast_trig_name)?  Not with
   --no-fma: one helper for the file, as its functions' fma is. */
static int fast_trig_fma(const emit_opts_t *o)
{
	return o->fma >= 0;
}

/* The fast style's sine and cosine in double, once, where one takes them,
   and its helpers of degrees where one takes those */
static void print_fast_trig(FILE *out, const emit_opts_t *o, const char *helper, const fn_spec_t *user, int nuser)
{
	char *qual, *word;
	if (!any_fast_trig(o, user, nuser))
		return;
	qual = qualifier_word(o);
	print_unused_macro(out, helper);
	if (o->qualifier && strstr(o->qualifier, "inline")) {
		word = xstrdup(inline_word(o));
	} else {
		/* inlined where it is called, as the double-word helpers are: a
		   function of its own would be compiled for the baseline, not
		   for the caller's clone (and GCC inlines only part of it) */
		word = xmalloc(strlen(helper) + 16);
		sprintf(word, "%ssincos_INLINE ", helper);
		fprintf(out, "\n#ifndef %ssincos_INLINE\n#if defined(__GNUC__)\n"
			"#define %ssincos_INLINE static inline __attribute__((always_inline))\n#else\n"
			"#define %ssincos_INLINE static inline\n#endif\n#endif\n", helper, helper, helper);
	}
	fast_trig_print(out, helper, qual, word, fast_trig_fma(o));
	if (any_fast_trig_deg(o, user, nuser, 1))
		fast_trig_deg_print(out, helper, qual, word, fast_trig_fma(o));
	if (any_fast_trig_deg(o, user, nuser, 0))
		fast_trig_sinvers_print(out, helper, qual, word, fast_trig_fma(o));
	free(word);
	free(qual);
}

static void print_dd_helpers(FILE *out, const emit_opts_t *o, const char *helper, const fn_spec_t *user, int nuser)
{
	for (int p = 0; p < NPRECS; p++) {
		char *prefix, *qual;
		if (!any_uses_dd(o, (prec_id)p, user, nuser))
			continue;
		prefix = xmalloc(strlen(helper) + 8);
		sprintf(prefix, "%sdd%s", helper, precs[p].suffix);
		qual = qualifier_word(o);
		/* once, however many headers of one prefix are included */
		fprintf(out, "\n#ifndef %s_DEFINED\n#define %s_DEFINED", prefix, prefix);
		dd_print_helpers(out, prefix, precs[p].type, qual);
		fputs("#endif\n", out);
		free(prefix);
		free(qual);
	}
}

/* A function being emitted: built, proved, and its print context. */
typedef struct {
	fn_ctx_t c;
	print_ctx_t pr;
	char *dd;               /* the double-word prefix, or NULL */
	const prec_t *type;     /* the argument type */
	const prec_t *eval;     /* the type it is evaluated in */
} emitted_t;

/* Build and prove a function under the name and helpers of the options. */
static void build_named(emitted_t *f, derivation_t *d, const fn_spec_t *fn, style_t style, prec_id prec,
			const emit_opts_t *o, const names_t *nm, proof_log_t *log, int *failures)
{
	size_t n = strlen(o->prefix) + strlen(fn->name) + 16;
	char *name = xmalloc(n);
	/* paper_ and fast_ tell the styles apart where more than one is
	   emitted */
	unsigned chosen = o->styles & fn->styles;
	int infix = style != STYLE_ACCURATE && (o->library || (chosen & (chosen - 1)) != 0);
	snprintf(name, n, "%s%s%s%s", o->prefix, infix ? style_infix(style) : "", fn->name, precs[prec].suffix);
	fn_build(&f->c, d, fn, style, prec, name);
	free(name);
	{
		/* a fatal error while printing names the function and its line */
		static char what[160];
		int line = fn->product && article_find_product(&d->art, fn->product) >= 0
				   ? d->art.product[article_find_product(&d->art, fn->product)].line : 0;
		snprintf(what, sizeof what, "function %.120s", f->c.name);
		error_context(d->art.file, line, what);
	}
	f->type = &precs[prec];
	f->eval = prec_eval(prec, style);
	print_ctx_init(&f->pr, &f->c.t, f->eval);
	if (f->eval != f->type)
		f->pr.cast = f->eval->type;
	f->pr.helper = nm->helper;
	if (o->fma)
		f->c.fma = o->fma > 0 && style != STYLE_PAPER;
	f->pr.fma = f->c.fma;
	f->pr.fast_trig = uses_fast_trig(o, style, prec);
	f->pr.fast_trig_fma = fast_trig_fma(o);
	f->dd = NULL;
	if (uses_dd(o, fn, style, prec) || fast_derived_dd(fn, style, prec)) {
		f->dd = xmalloc(strlen(nm->helper) + 8);
		sprintf(f->dd, "%sdd%s", nm->helper, precs[prec].suffix);
		/* the fast derivatives print their two parts apart */
		if (uses_dd(o, fn, style, prec))
			f->pr.dd = f->dd;
	}
	if (!fn_prove(&f->c, log))
		(*failures)++;
}

static void release_named(emitted_t *f)
{
	error_context(NULL, 0, NULL);
	print_ctx_clear(&f->pr);
	fn_release(&f->c);
	free(f->dd);
}

/* The statements of part of a tree, printed into a string. */
static char *print_part(print_ctx_t *p, const int *roots, char *const *lhs, int n, const char *indent,
			const char *cast, const char *const *loop, print_part_t part)
{
	char *text = NULL;
	size_t size = 0;
	FILE *mem = open_memstream(&text, &size);
	if (!mem)
		fatal("out of memory");
	tree_print_part(mem, p, roots, lhs, n, indent, cast, loop, part);
	if (fclose(mem) != 0)
		fatal("out of memory");
	return text;
}

/* The printed statements, read back as C, compute the roots: see reparse.c.
   text is the invariant part and then the part with the assignments. */
static int prove_printed(emitted_t *f, const print_ctx_t *pr, const char *invariant, const char *variant,
			 const int *roots, char *const *lhs, int n, proof_log_t *log, int *failures)
{
	size_t a = strlen(invariant), b = strlen(variant);
	char *text = xmalloc(a + b + 1), *why = NULL;
	int ok;
	memcpy(text, invariant, a);
	memcpy(text + a, variant, b + 1);
	ok = reparse_prove(text, pr, roots, lhs, n, &why);
	if (!ok) {
		error_at(f->c.d->art.file, fn_data_line(&f->c), "%s: the printed C is not the proved tree: %s",
			 f->c.name, why);
		(*failures)++;
	}
	if (log && !ok)
		log_line(log, &f->c, 1, "printed C of %s = its tree", f->c.name);
	free(why);
	free(text);
	return ok;
}

/* Does the code call libm's hypot (T_xz and T_z in float)? */
static int calls_hypot(const tree_t *t)
{
	for (int i = 0; i < t->count; i++)
		if (t->n[i].op == N_CALL2 && strcmp(t->n[i].text, "hypot") == 0)
			return 1;
	return 0;
}

/* Does the code take a sine or a cosine? */
static int calls_trig(const tree_t *t)
{
	for (int i = 0; i < t->count; i++)
		if (tree_is_trig(&t->n[i]))
			return 1;
	return 0;
}

/* Does the code take sin or cos of radians (the fast style's helper's in
   double)? */
static int calls_radian_trig(const tree_t *t)
{
	for (int i = 0; i < t->count; i++)
		if (t->n[i].op == N_CALL && (strcmp(t->n[i].text, "sin") == 0 || strcmp(t->n[i].text, "cos") == 0))
			return 1;
	return 0;
}

/* Where a table proves a bound for this very code: the sentence that
   states it (and Gappa's, if certified has one). */
static void print_bounds(FILE *out, const emitted_t *f, const emit_opts_t *o)
{
	double b, g = 0;
	bound_opts_t defaults;
	if (!o->bounds || !bound_table_lookup(o->bounds, &f->c, &b))
		return;
	bound_opts_default(&defaults);
	if (o->certified) {
		certified_t t;
		certified_row_t *r;
		if (certified_read(o->certified, &t) && (r = certified_find(&t, &f->c)))
			g = r->bound;
		certified_free(&t);
	}
	if (b < 1e-300)    /* exact: the analysis's own rounding, 2^-1074, is all */
		fputs("\n   Rounding error: none, proved over every input (no underflow;\n"
		      "   docs/bounds.md)", out);
	else if (fn_double_word(f->c.fn, f->c.style, f->c.prec) && !f->c.fn->degrees && calls_trig(&f->c.t))
		fprintf(out, "\n   Rounding error: at most %.4g ulps normwise over every input, proved\n"
			     "   (its double-word sin and cos proved too; no underflow; docs/bounds.md)", b);
	else if (fn_double_word(f->c.fn, f->c.style, f->c.prec) && !f->c.fn->degrees)
		fprintf(out, "\n   Rounding error: at most %.4g ulps normwise over every input, proved\n"
			     "   (in double-word arithmetic; no underflow; docs/bounds.md)", b);
	else if (f->pr.fast_trig && f->c.fn->degrees && f->c.fn->build == BUILD_ENTRIES)
		fprintf(out, "\n   Rounding error: at most %.4g ulps normwise over every input, proved\n"
			     "   (its sin and cos of degrees the helper's, proved within %.3g ulp\n"
			     "   of 1; no underflow; docs/bounds.md)", b, fast_trig_deg_bound(f->c.fma));
	else if (f->pr.fast_trig && f->c.fn->degrees)
		fprintf(out, "\n   Rounding error: at most %.4g ulps normwise over every input, proved\n"
			     "   (its sin and cos of half the angle the helper's, proved within\n"
			     "   %.3g ulp of 1; no underflow; docs/bounds.md)", b, fast_trig_half_deg_bound(f->c.fma));
	else if (f->c.fn->degrees && (fn_double_word(f->c.fn, f->c.style, f->c.prec)
				      || (f->c.fn->build == BUILD_ENTRIES && prec_eval(f->c.prec, f->c.style)->double_word)))
		fprintf(out, "\n   Rounding error: at most %.4g ulps normwise over every input, proved\n"
			     "   (its double-word sin and cos of degrees proved too; no underflow;\n"
			     "   docs/bounds.md)", b);
	else if (calls_hypot(&f->c.t))
		fprintf(out, "\n   Rounding error: at most %.4g ulps normwise over every input, proved\n"
			     "   (libm's hypot within %g ulp, no underflow; docs/bounds.md)", b,
			defaults.hypot_ulps[prec_eval(f->c.prec, f->c.style) - precs]);
	else if (f->pr.fast_trig && calls_radian_trig(&f->c.t))
		fprintf(out, "\n   Rounding error: at most %.4g ulps normwise over every input, proved\n"
			     "   (its sin and cos within %g ulp: the helper's, proved within %.3g for\n"
			     "   |theta/2| <= 2^19, libm's beyond; no underflow; docs/bounds.md)", b,
			defaults.libm_ulps[prec_eval(f->c.prec, f->c.style) - precs], fast_trig_bound(f->c.fma));
	else if (f->c.fn->form == FORM_UNIT && f->c.style == STYLE_PAPER)
		/* the formula takes the direction as unit: off the rotation by
		   what |<u,v,w>| - 1 makes, which is not a rounding */
		fprintf(out, "\n   Rounding error: at most %.4g ulps normwise against the article's unit\n"
			     "   formula at <u,v,w> as given, over every input, proved (libm's sin and\n"
			     "   cos within %g ulp, no underflow; docs/bounds.md); the formula's own\n"
			     "   error where |<u,v,w>| is not 1 comes on top (docs/accuracy.md, dir-share)", b,
			defaults.libm_ulps[prec_eval(f->c.prec, f->c.style) - precs]);
	else
		fprintf(out, "\n   Rounding error: at most %.4g ulps normwise over every input, proved\n"
			     "   (libm's sin and cos within %g ulp, no underflow; docs/bounds.md)", b,
			defaults.libm_ulps[prec_eval(f->c.prec, f->c.style) - precs]);
	if (g)
		fprintf(out, ";\n   Gappa certifies %.4g", g);
}

/* The comment and the line that opens the function. */
static void print_head(FILE *out, const emitted_t *f, const emit_opts_t *o, const char *each)
{
	const fn_spec_t *fn = f->c.fn;
	char *sig = signature(fn);
	/* the rows of one form say none; the entries in double-word say so */
	if (fn->build == BUILD_ROTATION)
		fprintf(out, "\n/* %s -- %s style.\n   %s.", f->c.name, style_name(f->c.style), fn->summary);
	else
		fprintf(out, "\n/* %s -- the article's entries%s.\n   %s.", f->c.name,
			f->pr.dd ? ", in double-word arithmetic" : "", fn->summary);
	if (each || fn->section || fn->anchor)
		fprintf(out, "\n   %s%s%s", each ? "Each point " : "", each ? each : "", each ? ".\n   Article " : "Article ");
	fputs(fn->section ? fn->section : "", out);
	if (fn->anchor)
		fprintf(out, "%sderivation: docs/derivation.md#%s", fn->section ? "; " : "", fn->anchor);
	print_bounds(out, f, o);
	fputs(" */\n", out);
	if (!o->library && (o->column_major || o->row_vectors) && (f->c.cols || fn->shape == SHAPE_MATRIX_DERIV))
		fprintf(out, "/* %s: m[%s] is row i, column j of %s%s. */\n", f->c.name,
			o->column_major ? "j][i" : "i][j", o->row_vectors ? "the transpose (row vectors, v' = v m)" : "the matrix (column vectors, v' = m v)",
			f->c.cols ? "" : o->column_major ? ", and D[k][j][i] of its derivative in q_k" : ", and D[k][i][j] of its derivative in q_k");
	if (!o->library && !o->header_only) {
		/* its declaration first, as a header would give it */
		if (o->qualifier)
			fprintf(out, "%s ", o->qualifier);
		fprintf(out, "%s %s(", fn->check != CHECK_NONE ? "int" : "void", f->c.name);
		print_params(out, sig, f->type->type, (int)strlen(f->c.name) + 6);
		fputs(");\n", out);
	}
	if (o->qualifier)
		fprintf(out, "%s ", o->qualifier);
	if (o->header_only)
		fputs(inline_word(o), out);
	else if (o->library && (fn->batch || (f->dd && f->c.prec == PREC_DOUBLE)
				 || (fn->degrees && f->c.prec != PREC_LONG_DOUBLE)
				 || (f->c.style == STYLE_FAST && f->c.prec != PREC_LONG_DOUBLE)))
		/* fma and vector units, where the CPU has them (the degrees' sin
		   and cos are double-word, the fast style's by fma: without the
		   clones its 17 fma are calls, R_x(alpha) took 2.1 times as long);
		   and the VEX encoding's three operands, fewer moves (the fast
		   rotations 3 to 10% faster measured; the paper style's line
		   matrix 7% slower) */
		fputs("AXISROT__CLONES ", out);
	fprintf(out, "%s %s(", fn->check != CHECK_NONE ? "int" : "void", f->c.name);
	print_params(out, sig, f->type->type, (int)strlen(f->c.name) + 6);
	fputs(")\n{\n", out);
	free(sig);
}

static int is_position(role_t r)
{
	return r == ROLE_POINT || r == ROLE_LINE_POINT || r == ROLE_SECOND_POINT;
}

/* terms[lo, hi) summed in pairs, so that the sums do not wait on each other */
static void print_balanced_sum(FILE *out, char terms[][40], int lo, int hi)
{
	int mid = lo + (hi - lo) / 2;
	if (hi - lo == 1) {
		fputs(terms[lo], out);
		return;
	}
	fputs(hi - lo > 2 ? "(" : "", out);
	print_balanced_sum(out, terms, lo, mid);
	fputs(hi - lo > 2 ? ") + (" : " + ", out);
	print_balanced_sum(out, terms, mid, hi);
	fputs(hi - lo > 2 ? ")" : "", out);
}

/* The checks' one test for the common case, before a function's checks one
   by one (print_checks), which then run only where it fails.  It passes
   only where every check would: ck, the sum of the positions' magnitudes
   (where positions_bounded) and of q - q for every other input, 0 or NaN,
   is at most MAX/32 only where every position is and every input is
   finite (a sum of magnitudes is at least each of them; it may exceed
   MAX/32 where no position does: then the checks one by one decide), and
   dz, a sum of magnitudes, is 0 exactly where each of them is.  No
   product: a compiler that contracts (GCC in C++ and its GNU modes,
   nvcc) would fuse 32 p + q into one fma, in which a q of the other sign
   takes 32 p's overflow back (x = 1.5 MAX/32, y = -MAX/32 passed such a
   test); no term that can cancel another, in excess precision either.
   Measured (fast_line_point), the checks one by one took 14% of the
   function's time, 42 operations and 18 branches; this test takes about
   7%. */
static void print_quick_test(FILE *out, const emitted_t *f, int positions_bounded)
{
	const fn_spec_t *fn = f->c.fn;
	const char *names[FN_MAX_PARAMS], *type = f->type->type, *s = f->type->suffix;
	char terms[FN_MAX_PARAMS + 1][40];
	int n = fn_params(fn, names), nterms = 0, xz = fn->check == CHECK_XZ;
	if (fn->check == CHECK_TWO_POINTS)
		fprintf(out, "\tconst %s dz = fabs%s(d - a) + fabs%s(e - b) + fabs%s(f - c);\n", type, s, s, s);
	else if (xz)
		fprintf(out, "\tconst %s dz = fabs%s(u) + fabs%s(v);\n", type, s, s);
	else
		fprintf(out, "\tconst %s dz = fabs%s(u) + fabs%s(v) + fabs%s(w);\n", type, s, s, s);
	for (int i = 0; i < n; i++) {
		const char *nm = names[i];
		role_t r = param_by_name(nm)->role;
		/* dz's terms: finite where it is */
		if (fn->check != CHECK_TWO_POINTS && r == ROLE_DIRECTION && !(xz && strcmp(nm, "w") == 0))
			continue;
		if (positions_bounded && is_position(r))
			snprintf(terms[nterms++], sizeof terms[0], "fabs%s(%s)", s, nm);
		else
			snprintf(terms[nterms++], sizeof terms[0], "(%s - %s)", nm, nm);
	}
	snprintf(terms[nterms++], sizeof terms[0], "(dz - dz)");
	fprintf(out, "\tconst %s ck = ", type);
	print_balanced_sum(out, terms, 0, nterms);
	fprintf(out, ";\n\tif (!(ck <= %s_MAX / 32) || dz == 0) {\n", f->type->limits);
}

/* The checks of the inputs, for a function that returns a status: every
   parameter finite, the direction not zero, and, where positions_bounded,
   every position at most MAX/32 (then no result overflows: R - I has norm
   at most 2 and the direction is normalized).  Every function but a
   batch runs them behind one test (print_quick_test).  A batch checks
   every point too, before anything is written; its scan is comparisons
   only, so that it vectorizes, and NaN fails them. */
static void print_checks(FILE *out, const emitted_t *f, const char *ok, int positions_bounded)
{
	const fn_spec_t *fn = f->c.fn;
	const char *names[FN_MAX_PARAMS], *type = f->type->type, *s = f->type->suffix;
	const char *in = fn->batch ? "\t" : "\t\t";
	int n = fn_params(fn, names), first = 1;
	if (fn->check == CHECK_NONE)
		return;
	if (!fn->batch)
		print_quick_test(out, f, positions_bounded);
	fprintf(out, "%sif (!(", in);
	for (int i = 0; i < n; i++)
		fprintf(out, "%sisfinite(%s)", i ? " && " : "", names[i]);
	fprintf(out, "))\n%s\treturn %sEINVAL;\n", in, ok);
	switch (fn->check) {
	case CHECK_TWO_POINTS:
		fprintf(out, "%sif (a == d && b == e && c == f)\n%s\treturn %sEZERO;\n", in, in, ok);
		break;
	case CHECK_XZ:
		if (fn_has_role(fn, ROLE_DIRECTION) && strstr(fn->params, "w"))
			fprintf(out, "%sif (u == 0 && v == 0)\n%s\treturn w == 0 ? %sEZERO : %sEPARALLEL;\n", in, in, ok, ok);
		else    /* a product of the data file's in u and v alone */
			fprintf(out, "%sif (u == 0 && v == 0)\n%s\treturn %sEZERO;\n", in, in, ok);
		break;
	default:
		fprintf(out, "%sif (u == 0 && v == 0 && w == 0)\n%s\treturn %sEZERO;\n", in, in, ok);
		break;
	}
	for (int i = 0; i < n && positions_bounded; i++) {
		if (!is_position(param_by_name(names[i])->role))
			continue;
		if (first && fn->batch)
			fprintf(out, "\tconst %s lim = %s_MAX / 32;\n\tint out_of_range = !(", type, f->type->limits);
		else if (first)
			fprintf(out, "\t\tconst %s lim = %s_MAX / 32;\n\t\tif (!(", type, f->type->limits);
		fprintf(out, "%sfabs%s(%s) <= lim", first ? "" : " && ", s, names[i]);
		first = 0;
	}
	if (!fn->batch) {
		if (!first)
			fprintf(out, "))\n\t\t\treturn %sERANGE;\n", ok);
		fputs("\t}\n", out);
		return;
	}
	if (first)
		return;
	{
		int soa = fn->batch == BATCH_SOA;
		const char *X = soa ? "x[i]" : "in[i][0]", *Y = soa ? "y[i]" : "in[i][1]", *Z = soa ? "z[i]" : "in[i][2]";
		fputs(");\n", out);
		if (!soa) {
			/* the 3n coordinates in a row, in blocks of 32, a fixed count,
			   so that it vectorizes at -O2, with no shuffles: a point's
			   three coordinates are checked alike */
			fprintf(out, "\tconst %s *coords = (const %s *)in;\n\tsize_t k = 0;\n"
				"\tfor (; k + 32 <= 3 * n; k += 32) {\n\t\tint bad = 0;\n"
				"\t\tfor (size_t i = k; i < k + 32; i++)\n"
				"\t\t\tbad |= !(fabs%s(coords[i]) <= lim);\n"
				"\t\tout_of_range |= bad;\n\t}\n"
				"\tfor (size_t i = k; i < 3 * n; i++)\n"
				"\t\tout_of_range |= !(fabs%s(coords[i]) <= lim);\n", type, type, s, s);
		} else {
			/* in blocks of 8, a fixed count, so that it vectorizes at -O2 */
			fprintf(out, "\tsize_t k = 0;\n\tfor (; k + 8 <= n; k += 8) {\n\t\tint bad = 0;\n"
				"\t\tfor (size_t i = k; i < k + 8; i++)\n"
				"\t\t\tbad |= !(fabs%s(%s) <= lim) | !(fabs%s(%s) <= lim) | !(fabs%s(%s) <= lim);\n"
				"\t\tout_of_range |= bad;\n\t}\n"
				"\tfor (size_t i = k; i < n; i++)\n"
				"\t\tout_of_range |= !(fabs%s(%s) <= lim) | !(fabs%s(%s) <= lim) | !(fabs%s(%s) <= lim);\n",
				s, X, s, Y, s, Z, s, X, s, Y, s, Z);
		}
		fprintf(out, "\tif (out_of_range) {\n"
			"\t\tfor (size_t i = 0; i < n; i++)\n"
			"\t\t\tif (!(isfinite(%s) && isfinite(%s) && isfinite(%s)))\n"
			"\t\t\t\treturn %sEINVAL;\n"
			"\t\treturn %sERANGE;\n\t}\n", X, Y, Z, ok, ok);
	}
}

/* The paper style's check after the computation: the article's L =
   u^2 + v^2 + w^2, unscaled, loses bits to underflow below MIN/EPSILON and
   is infinite above MAX. */
static void print_paper_range(FILE *out, const emitted_t *f, const char *ok)
{
	const char *p = f->eval->limits;
	fprintf(out, "\tif (!(L >= %s_MIN / %s_EPSILON && L <= %s_MAX))\n\t\treturn %sERANGE;\n", p, p, p, ok);
}

/* The paper style's batch: what it computes once, the article's matrix,
   is checked finite too (besides L, print_paper_range).  Unscaled, an
   entry can overflow where L does not (a (v^2 + w^2) near MAX), and the
   point function, which checks its result, then fails: so does the
   batch, before it writes anything.  The names checked are the
   invariant temporaries that the per-point expressions read. */
static void print_invariants_finite(FILE *out, const emitted_t *f, const char *const *loop, const char *ok)
{
	const tree_t *t = &f->c.t;
	char *variant = tree_loop_variant(t, loop), *seen = xcalloc((size_t)t->count, 1);
	const char *sep = "";
	fputs("	if (!(", out);
	for (int i = 0; i < t->count; i++) {
		const node_t *n = &t->n[i];
		int ops[3] = {n->a, n->b, n->c};
		if (!variant[i] || !f->pr.uses || !f->pr.uses[i])
			continue;
		for (int k = 0; k < 3; k++) {
			int o = ops[k];
			if (o < 0 || variant[o] || seen[o] || t->n[o].op == N_PARAM || t->n[o].op == N_CONST
			    || !f->pr.names[o])
				continue;
			seen[o] = 1;
			fprintf(out, "%sisfinite(%s)", sep, f->pr.names[o]);
			sep = " && ";
		}
	}
	if (!*sep)
		fputs("1", out);
	fprintf(out, "))\n\t\treturn %sERANGE;\n", ok);
	free(variant);
	free(seen);
}

/* A fast derivative's statements (fast_derived_dd): the outputs the
   rotation's entries give, and the point, in plain arithmetic; then the
   others from the same tree printed again in double-word arithmetic, with
   plain sin and cos (fast-trig.c's helper's in double), reading what the first part declared that it would
   compute the same (the scaled direction, sin and cos); its own named
   temporaries are K_dd, L_dd, ....  The two parts are proved together. */
static void print_fast_derived(FILE *out, emitted_t *f, const int *roots, const int *printed,
			       char *const *lhs, proof_log_t *log, int *failures)
{
	static const char *const none[] = {NULL};
	const fn_ctx_t *c = &f->c;
	int n = c->nout, nplain = 0, nwide = 0;
	int *order = xmalloc((size_t)n * sizeof *order), *ordered = xmalloc((size_t)n * sizeof *ordered);
	char **lhs_ordered = xmalloc((size_t)n * sizeof *lhs_ordered);
	char *text[4], *head, *tail;
	const char *cast = f->eval != f->type ? f->type->type : NULL;
	print_ctx_t wide;
	/* the printed outputs, plain ones first: printed output k is built
	   entry printed[k], whose flag says which part */
	for (int k = 0; k < n; k++)
		if (!fn_output_derived(c, printed[k]))
			order[nplain++] = k;
	for (int k = 0; k < n; k++)
		if (fn_output_derived(c, printed[k]))
			order[nplain + nwide++] = k;
	for (int k = 0; k < n; k++) {
		ordered[k] = roots[order[k]];
		lhs_ordered[k] = lhs[order[k]];
	}
	text[0] = print_part(&f->pr, ordered, lhs_ordered, nplain, "\t", cast, none, PRINT_INVARIANT);
	text[1] = print_part(&f->pr, ordered, lhs_ordered, nplain, "\t", cast, none, PRINT_VARIANT);
	print_ctx_init(&wide, &c->t, f->eval);
	wide.helper = f->pr.helper;
	wide.dd = f->dd;
	wide.plain_trig = 1;
	wide.fast_trig = f->pr.fast_trig;
	wide.fast_trig_fma = f->pr.fast_trig_fma;
	wide.suffix = nplain ? "_dd" : NULL;    /* apart from the plain part's names */
	wide.temps = f->pr.temps;    /* t0, t1, ... go on where the plain part stopped */
	wide.reuse = tree_reused_names(&f->pr, &wide);
	text[2] = print_part(&wide, ordered + nplain, lhs_ordered + nplain, nwide, "\t", cast, none,
			     PRINT_INVARIANT);
	text[3] = print_part(&wide, ordered + nplain, lhs_ordered + nplain, nwide, "\t", cast, none,
			     PRINT_VARIANT);
	head = xmalloc(strlen(text[0]) + strlen(text[1]) + strlen(text[2]) + 1);
	strcat(strcat(strcpy(head, text[0]), text[1]), text[2]);
	tail = text[3];
	/* read back with the double-word printing's names of the helpers */
	if (prove_printed(f, &wide, head, tail, ordered, lhs_ordered, n, log, failures))
		log_line(log, c, 0, "printed C of %s = its tree (%d outputs, %d in double-word)", c->name, n, nwide);
	fputs(head, out);
	fputs(tail, out);
	for (int i = 0; i < 4; i++)
		free(text[i]);
	free(head);
	print_ctx_clear(&wide);
	free(order);
	free(ordered);
	free(lhs_ordered);
}

static void emit_function(FILE *out, derivation_t *d, const fn_spec_t *fn, style_t style,
			  prec_id prec, const emit_opts_t *o, const names_t *nm, proof_log_t *log,
			  int *failures)
{
	emitted_t f;
	fn_ctx_t *c = &f.c;
	char lhs_buf[FN_MAX_OUT][48], *lhs[FN_MAX_OUT];
	const char *target_var = fn->shape == SHAPE_POINT ? "p" : "m", *ok = nm->ok;
	int printed[FN_MAX_OUT], roots[FN_MAX_OUT];
	/* the accurate style writes its output directly (see print_checks);
	   the paper style computes into a local first, to check its range, and
	   so do the derivatives, which overflow where |q| / |u| does */
	int flat = fn->shape == SHAPE_JACOBIAN || fn->shape == SHAPE_MATRIX_DERIV;
	int derived = flat || fn->derivative;
	int direct = fn->check != CHECK_NONE && !derived && (style != STYLE_PAPER || fn->build == BUILD_ENTRIES);
	build_named(&f, d, fn, style, prec, o, nm, log, failures);
	/* entry e goes to cell cell_of(e) */
	for (int e = 0; e < c->nout; e++)
		printed[out_cell(c, o, e)] = e;
	for (int k = 0; k < c->nout; k++)
		roots[k] = c->root[printed[k]];
	if (!prove_cells(c, o, printed, log))
		(*failures)++;
	print_head(out, &f, o, NULL);
	print_checks(out, &f, ok, direct);
	if (flat) {
		fprintf(out, "\t%s res[%d];\n", f.type->type, c->nout);
	} else if (fn->check != CHECK_NONE && !direct) {
		fprintf(out, "\t%s res[%d]", f.type->type, c->rows);
		if (c->cols)
			fprintf(out, "[%d]", c->cols);
		fputs(";\n", out);
	}
	for (int k = 0; k < c->nout; k++) {
		const char *dst = fn->check != CHECK_NONE && !direct ? "res" : target_var;
		if (flat)
			snprintf(lhs_buf[k], sizeof lhs_buf[k], "res[%d]", k);
		else if (c->cols)
			snprintf(lhs_buf[k], sizeof lhs_buf[k], "%s[%d][%d]", dst, k / c->cols, k % c->cols);
		else
			snprintf(lhs_buf[k], sizeof lhs_buf[k], "%s[%d]", dst, k);
		lhs[k] = lhs_buf[k];
	}
	if (fast_derived_dd(fn, style, prec))
		print_fast_derived(out, &f, roots, printed, lhs, log, failures);
	else {
		static const char *const none[] = {NULL};
		const char *cast = f.eval != f.type ? f.type->type : NULL;
		char *inv = print_part(&f.pr, roots, lhs, c->nout, "\t", cast, none, PRINT_INVARIANT);
		char *var = print_part(&f.pr, roots, lhs, c->nout, "\t", cast, none, PRINT_VARIANT);
		if (prove_printed(&f, &f.pr, inv, var, roots, lhs, c->nout, log, failures))
			log_line(log, c, 0, "printed C of %s = its tree (%d outputs)", c->name, c->nout);
		fputs(inv, out);
		fputs(var, out);
		free(inv);
		free(var);
	}
	if (style == STYLE_PAPER && fn->check != CHECK_NONE && fn->form != FORM_UNIT
	    && fn->build == BUILD_ROTATION && !c->unsimplified)
		print_paper_range(out, &f, ok);
	if (flat) {
		/* p, then J row by row; or m, then each D[k] */
		int head = fn->shape == SHAPE_JACOBIAN ? 3 : c->rows * c->rows;
		if (fn->check != CHECK_NONE)
			fprintf(out, "\tif (!%sfinite%s(res, %d))\n\t\treturn %sERANGE;\n", nm->helper,
				f.type->suffix, c->nout, ok);
		fprintf(out, "\tfor (int i = 0; i < %d; i++)\n\t\t(%s)[i] = res[i];\n", head,
			fn->shape == SHAPE_JACOBIAN ? "p" : "&m[0][0]");
		fprintf(out, "\tfor (int i = 0; i < %d; i++)\n\t\t(%s)[i] = res[%d + i];\n", c->nout - head,
			fn->shape == SHAPE_JACOBIAN ? "&J[0][0]" : "&D[0][0][0]", head);
		if (fn->check != CHECK_NONE)
			fprintf(out, "\treturn %sOK;\n", ok);
	} else if (fn->check != CHECK_NONE && direct) {
		fprintf(out, "\treturn %sOK;\n", ok);
	} else if (fn->check != CHECK_NONE) {
		const char *cell = c->cols ? "&res[0][0]" : "res", *dst = c->cols ? "&m[0][0]" : "p";
		fprintf(out, "\tif (!%sfinite%s(%s, %d))\n\t\treturn %sERANGE;\n",
			nm->helper, f.type->suffix, cell, c->nout, ok);
		fprintf(out, "\tfor (int i = 0; i < %d; i++)\n\t\t(%s)[i] = (%s)[i];\n\treturn %sOK;\n",
			c->nout, dst, cell, ok);
	}
	fputs("}\n", out);
	release_named(&f);
}

/* The three coordinates a batch's expressions assign: the caller's point
   i + j of a block (block set), or i */
static void point_lhs(char buf[3][32], char *lhs[3], int soa, int block)
{
	const char *at = block ? "i + j" : "i";
	for (int k = 0; k < 3; k++) {
		if (soa)
			snprintf(buf[k], sizeof buf[k], "%c[%s]", "xyz"[k], at);
		else
			snprintf(buf[k], sizeof buf[k], "out[%s][%d]", at, k);
		lhs[k] = buf[k];
	}
}

/* A point of a batch read, as px, py, pz: point i, or i + j of a block */
static void print_point_load(FILE *out, const char *type, int soa, int block)
{
	const char *at = block ? "i + j" : "i", *indent = block ? "\t\t\t" : "\t\t";
	if (soa)
		fprintf(out, "%sconst %s px = x[%s], py = y[%s], pz = z[%s];\n", indent, type, at, at, at);
	else
		fprintf(out, "%sconst %s px = in[%s][0], py = in[%s][1], pz = in[%s][2];\n", indent, type, at, at, at);
}

/* A batch function: the point function's proved expressions, with what
   does not depend on the point computed once before the loop. */
static void emit_batch(FILE *out, derivation_t *d, const fn_spec_t *fn, style_t style,
		       prec_id prec, const emit_opts_t *o, const names_t *nm, proof_log_t *log,
		       int *failures)
{
	const char *const *loop = tree_batch_loop;
	emitted_t f;
	fn_ctx_t *c = &f.c;
	const char *type, *cast, *ok = nm->ok;
	int soa = fn->batch == BATCH_SOA, proved, block = prec == PREC_FLOAT ? 16 : 8;
	char *lhs[3], lhs_buf[3][32], *tail_lhs[3], tail_buf[3][32], *inv, *var, *tail;
	build_named(&f, d, fn, style, prec, o, nm, log, failures);
	type = f.type->type;
	cast = f.eval != f.type ? type : NULL;
	print_head(out, &f, o, style == STYLE_PAPER ? "M (x, y, z, 1), M the article's matrix"
		   : f.dd ? "p + D (p - P1), D = R - I computed once, in double-word\n"
			    "   arithmetic, p - P1 exact, each point rounded once"
		   : style == STYLE_FAST || fn_double_word(fn, style, prec) ? "p + D (p - P1), D = R - I computed once"
		   : fn->form == FORM_UNIT ? "p + St (d x q) + (Kt d) x (d x q), q = p - P1, d = <u,v,w>"
		   : "p + St (d x q) + (Kt d) x (d x q), q = p - P1,\n   d = <u,v,w> scaled by a power of two");
	print_checks(out, &f, ok, 1);
	inv = print_part(&f.pr, c->root, NULL, 3, "\t", cast, loop, PRINT_INVARIANT);
	fputs(inv, out);
	if (style == STYLE_PAPER && fn->check != CHECK_NONE && !c->unsimplified) {
		print_paper_range(out, &f, ok);
		print_invariants_finite(out, &f, loop, ok);
	}
	/* Blocks of 8 points, 16 in float (16 floats fill a 64-byte vector,
	   and their doubles, where the style computes in double, two; 8 filled
	   half of one: with AVX-512, in L1, line_points_unitf took 0.88 ns a
	   point in blocks of 16 against 1.63 in blocks of 8,
	   fast_line_points_soa_unitf 0.44 against 0.67, the AVX2 clones the
	   same, the same bits), each read and written in place by a loop of
	   fixed count that GCC is told has no dependence from one point to
	   the next (ivdep: the point is read before it is written, and the
	   arrays do not overlap but where out is in), so that its cheapest
	   vector cost model (-O2), which versions no loop for aliasing,
	   vectorizes it; clang vectorizes it with its own checks.  Before,
	   the block was copied into a local block, computed into a local
	   result and copied out (no store through the caller's pointers but
	   the copy's): gcc 12's AVX2 clone, tuned generic, copied in 16-byte
	   moves, and its 32-byte loads of the copy waited on both, with no
	   store forwarding.  In L1 (n = 1000, this project's AVX-512
	   machine, each clone called directly), fast_line_points_soa_unit's
	   AVX2 clone took 1.93 ns a point, 0.82 without the copy in and
	   0.40 without either, its AVX-512 clone 0.29, 0.26 and 0.23;
	   fast_line_points_unit's AVX2 clone 1.14, 0.80 and 0.75; every
	   result the same bits. */
	fputs("\tsize_t i = 0;\n", out);
	/* the remainder's expressions, printed first for the points before
	   the first block */
	point_lhs(tail_buf, tail_lhs, soa, 0);
	tail = print_part(&f.pr, c->root, tail_lhs, 3, "\t\t", cast, loop, PRINT_VARIANT);
	/* Past 4096 points, points one by one until the blocks' input starts
	   on a 64-byte line: from memory, blocks that straddle lines took 1.6
	   times as long (fast_line_points_unit at n = 1e7 on this project's
	   AVX-512 machine, input at 16 mod 64 as malloc gives it: 1.7 ns a
	   point, 1.07 on a line; memcpy 1.03).  A point is 3 coordinates, so
	   at most 15 points go before (7 in double).  In L1, where lines cost
	   nothing, those points one by one took 2% (AoS) and 7% (SoA) more at
	   n = 1000. */
	fprintf(out, "\tfor (; n >= 4096 && i < n && ((uintptr_t)(const void *)%s & 63) != 0; i++) {\n",
		soa ? "(x + i)" : "in[i]");
	print_point_load(out, type, soa, 0);
	fputs(tail, out);
	fprintf(out, "\t}\n\tfor (; i + %d <= n; i += %d) {\n"
		"#if defined(__GNUC__) && !defined(__clang__) && !defined(__CUDACC__)\n"
		"#pragma GCC ivdep\n"
		"#endif\n"
		"\t\tfor (size_t j = 0; j < %d; j++) {\n", block, block, block);
	print_point_load(out, type, soa, 1);
	point_lhs(lhs_buf, lhs, soa, 1);
	var = print_part(&f.pr, c->root, lhs, 3, "\t\t\t", cast, loop, PRINT_VARIANT);
	proved = prove_printed(&f, &f.pr, inv, var, c->root, lhs, 3, log, failures);
	fputs(var, out);
	free(var);
	fputs("\t\t}\n\t}\n", out);
	/* the last n mod block points, the same expressions */
	fputs("\tfor (; i < n; i++) {\n", out);
	print_point_load(out, type, soa, 0);
	if (proved && prove_printed(&f, &f.pr, inv, tail, c->root, tail_lhs, 3, log, failures))
		log_line(log, c, 0, "printed C of %s = its tree (blocks and remainder, 3 outputs)", c->name);
	fputs(tail, out);
	free(tail);
	free(inv);
	fputs("\t}\n", out);
	if (fn->check != CHECK_NONE)
		fprintf(out, "\treturn %sOK;\n", ok);
	fputs("}\n", out);
	release_named(&f);
}

/* PREFIX_scale (up = 0): 2^-e, e the binary exponent of the largest
   magnitude of three (frexp's), clamped to the type's least, for the
   direction; or PREFIX_scale_up (up = 1): the same but never below 1, for
   positions.  In double, read from the bits, with no libm call (frexp and
   ldexp made the fast style's general forms a fifth slower): the largest
   magnitude's exponent field E gives 2^-e = 2^(1022 - E), whose field is
   2045 - E; below the clamp, 2^1020; for E past 2042 (e > 1020), 2^-e is
   2^-1021, 2^-1022 or subnormal.  Long double's layout is the platform's:
   frexpl and ldexpl.  Each guarded, so that it is defined once however
   many headers of one prefix are included together. */
static void print_scale_helper(FILE *out, const emit_opts_t *o, const names_t *nm, prec_id p, int up)
{
	const char *t = precs[p].type, *s = precs[p].suffix, *name = up ? "scale_up" : "scale";
	const char *x = up ? "a" : "u", *y = up ? "b" : "v", *z = up ? "c" : "w";
	int low = precs[p].scale_min, bits = p == PREC_DOUBLE;
	fprintf(out, "\n#ifndef %s%s%s_DEFINED\n#define %s%s%s_DEFINED\n", nm->helper, name, s, nm->helper, name, s);
	if (bits)
		fputs("#include <stdint.h>\n#include <string.h>\n", out);
	if (up)
		fprintf(out, "/* 2^-e, e the binary exponent of max(|a|, |b|, |c|) if it is negative\n"
			"   (at least %d), else 1: it scales tiny positions up, exactly */\n", low);
	else
		fprintf(out, "/* 2^-e, e the binary exponent of max(|u|, |v|, |w|), at least\n"
			"   %d: it scales the direction exactly, its largest component into\n"
			"   [0.5, 1)%s */\n", low, bits ? "; from the bits of that magnitude" : "");
	fprintf(out, "%s%s%s%sUNUSED %s %s%s%s(%s %s, %s %s, %s %s)\n{\n", o->qualifier ? o->qualifier : "",
		o->qualifier ? " " : "", inline_word(o), nm->helper, t, nm->helper, name, s, t, x, t, y, t, z);
	fprintf(out, "\t%s m = fabs%s(%s) > fabs%s(%s) ? fabs%s(%s) : fabs%s(%s);\n", t, s, x, s, y, s, x, s, y);
	if (!bits) {
		fprintf(out, "\tint e;\n\tm = m > fabs%s(%s) ? m : fabs%s(%s);\n\t(void)frexp%s(m, &e);\n", s, z, s, z, s);
		if (up)
			fputs("\tif (e >= 0 || m == 0)\n\t\treturn 1;\n", out);
		fprintf(out, "\te = e < %d ? %d : e;\n\treturn ldexp%s((%s)1, -e);\n}\n#endif\n", low, low, s, t);
		return;
	}
	/* binary64: the field is frexp's exponent + 1022 for a normal m, 0 for a subnormal one */
	fprintf(out, "\tdouble r;\n\tuint64_t bits, ex;\n\tm = m > fabs(%s) ? m : fabs(%s);\n"
		"\tmemcpy(&bits, &m, sizeof bits);\n\tex = bits >> 52;    /* m's exponent field: m >= 0 */\n", z, z);
	if (up)
		fputs("\tif (ex >= 1022 || m == 0)    /* m at least 0.5: frexp's exponent at least 0 */\n\t\treturn 1;\n", out);
	fprintf(out, "\tif (ex - 2 <= 2040)    /* 2 <= ex <= 2042: frexp's exponent in [%d, %d] */\n"
		"\t\tbits = (2045 - ex) << 52;\n\telse if (ex < 2)\n\t\tbits = (uint64_t)%d << 52;\n", low, -low, 1023 - low);
	if (!up)
		fputs("\telse    /* 2^-1021, 2^-1022, then subnormal */\n\t\tbits = (uint64_t)1 << (2096 - ex);\n", out);
	fputs("\tmemcpy(&r, &bits, sizeof r);\n\treturn r;\n}\n#endif\n", out);
}

/* The scale helpers of the types o emits (float's are double's, which it
   is evaluated in). */
static void print_scale_helpers(FILE *out, const emit_opts_t *o, const names_t *nm)
{
	for (int p = 0; p < NPRECS; p++) {
		int needed = (o->types >> p) & 1;
		for (int q = 0; q < NPRECS; q++)
			needed |= ((o->types >> q) & 1) && precs[q].accurate_eval == (prec_id)p;
		if (!needed || precs[p].accurate_eval != (prec_id)p)
			continue;
		print_scale_helper(out, o, nm, (prec_id)p, 0);
		print_scale_helper(out, o, nm, (prec_id)p, 1);
	}
}

/* The helpers a caller's file needs, in place of axisrot-internal.h. */
static void emit_helpers(FILE *out, const emit_opts_t *o, const names_t *nm)
{
	const char *q = o->qualifier ? o->qualifier : "";
	const char *sp = o->qualifier ? " " : "";
	static const struct {
		const char *name;
		int value;
	} codes[] = {{"OK", 0}, {"EZERO", 1}, {"EINVAL", 2}, {"ERANGE", 3}, {"EPARALLEL", 4}};
	print_unused_macro(out, nm->helper);
	fputs("\n/* Status: 0 on success; on an error the output is left untouched. */\n", out);
	for (size_t i = 0; i < sizeof codes / sizeof codes[0]; i++)
		fprintf(out, "#ifndef %s%s\n#define %s%s %d\n#endif\n", nm->status, codes[i].name,
			nm->status, codes[i].name, codes[i].value);
	print_scale_helpers(out, o, nm);
	for (int p = 0; p < NPRECS; p++) {
		const char *t = precs[p].type, *s = precs[p].suffix;
		if ((o->types >> p) & 1)
			fprintf(out, "\n#ifndef %sfinite%s_DEFINED\n#define %sfinite%s_DEFINED\n"
				"%s%s%s%sUNUSED int %sfinite%s(const %s *x, int n)\n{\n"
				"\tfor (int i = 0; i < n; i++)\n\t\tif (!isfinite(x[i]))\n\t\t\treturn 0;\n\treturn 1;\n}\n#endif\n",
				nm->helper, s, nm->helper, s, q, sp, inline_word(o), nm->helper, nm->helper, s, t);
	}
}

static void emit_one(FILE *out, derivation_t *d, const fn_spec_t *fn, prec_id p, const emit_opts_t *o,
		     const names_t *nm, proof_log_t *log, int *failures)
{
	if (!emit_selects(o, fn))
		return;
	for (int s = 0; s < NSTYLES; s++) {
		if (!(o->styles & fn->styles & STYLE_BIT(s)))
			continue;
		if (fn->batch)
			emit_batch(out, d, fn, (style_t)s, p, o, nm, log, failures);
		else
			emit_function(out, d, fn, (style_t)s, p, o, nm, log, failures);
	}
}

/* Why the function cannot be differentiated by --jacobian, or NULL */
static const char *jacobian_problem(const fn_spec_t *fn, const emit_opts_t *o)
{
	if (fn->batch)
		return "a batch function: differentiate the point function (line_point)";
	if (fn->form == FORM_UNIT)
		return "a unit form, whose direction is not free to vary: differentiate the general form";
	if (fn->degrees)
		return "its angles are in degrees: differentiate the radian function";
	if (fn_has_role(fn, ROLE_SECOND_POINT))
		return "the line through two points: differentiate line_matrix";
	if (fn->shape == SHAPE_JACOBIAN || fn->derivative || fn->jacobian_of)
		return "already a derivative";
	if (fn->build == BUILD_ROTATION && (o->styles & STYLE_BIT(STYLE_PAPER)))
		return "the paper style has no derivatives: --style accurate or fast";
	{
		const char *names[FN_MAX_PARAMS];
		int n = fn_params(fn, names), r = fn->shape == SHAPE_MATRIX3 ? 3 : 4;
		if ((fn_is_point(fn) ? 3 * (n + 1) : r * r * (n + 1)) > FN_MAX_OUT)
			return "too many outputs (a matrix's derivatives in more than 7 parameters)";
	}
	return NULL;
}

/* The functions of --jacobian, each the function it differentiates with
   the shape of its derivatives; NULL after an error. */
static fn_spec_t *jacobian_specs(const emit_opts_t *o, const fn_spec_t *user, int nuser)
{
	fn_spec_t *out = xcalloc((size_t)o->njacobian + 1, sizeof *out);
	for (int k = 0; k < o->njacobian; k++) {
		const fn_spec_t *base = fn_by_name(o->jacobian[k]);
		const char *why;
		char *name;
		for (int i = 0; !base && i < nuser; i++)
			if (strcmp(user[i].name, o->jacobian[k]) == 0)
				base = &user[i];
		if (!base) {
			fprintf(stderr, "axisrot-gen: c: --jacobian: no function named '%s'\n", o->jacobian[k]);
			free(out);
			return NULL;
		}
		if ((why = jacobian_problem(base, o))) {
			fprintf(stderr, "axisrot-gen: c: --jacobian %s: %s\n", base->name, why);
			free(out);
			return NULL;
		}
		out[k] = *base;
		name = xmalloc(strlen(base->name) + 16);
		sprintf(name, "%s_jacobian", base->name);
		out[k].name = name;
		out[k].shape = fn_is_point(base) ? SHAPE_JACOBIAN : SHAPE_MATRIX_DERIV;
		out[k].jacobian_of = base;
		out[k].anchor = NULL;
		out[k].summary = "The function and its derivatives in each of its parameters, in their order";
		out[k].user = 1;
	}
	return out;
}

/* FNV-1a of a text: what makes the include guard of a header its own. */
static unsigned long text_hash(const char *s)
{
	unsigned long h = 2166136261UL;
	for (; *s; s++)
		h = ((h ^ (unsigned char)*s) * 16777619UL) & 0xffffffffUL;
	return h;
}

/* No contraction of a*b + c into an fma that the code does not write: what
   is proved (the bounds, Gappa's certificates) is the code as printed,
   and the library's bits are the same from every build.  Clang contracts
   by default where the target has fma, so the code says no, from here to
   contract_restore (float_control's push and pop: the including file's
   own setting is left as it was, and the functions still inline).  GCC
   contracts in C++ and in its GNU modes of C (its default), nvcc in
   device code, and no pragma of theirs says no without keeping the
   functions from inlining (GCC's optimize does): the comment says how to
   compile. */
#define CLANG_FLOAT_CONTROL "#if defined(__clang__) && __clang_major__ >= 12 && !defined(__NVCC__)\n"

static void contract_off(FILE *out)
{
	fputs("\n/* What is proved of this code (its bounds, their certificates) is the\n"
	      "   code as printed: every sum and product rounded on its own, an fma only\n"
	      "   where one is written.  Clang would fuse a*b + c where the target has\n"
	      "   fma: it is told not to, here.  GCC fuses in C++ and in its GNU modes\n"
	      "   of C (its default), nvcc in device code: compile with\n"
	      "   -ffp-contract=off (C also with -std=c99 or a later ISO standard), and\n"
	      "   with nvcc --fmad=false. */\n"
	      CLANG_FLOAT_CONTROL
	      "#pragma float_control(push)\n"
	      "#pragma STDC FP_CONTRACT OFF\n"
	      "#endif\n", out);
}

static void contract_restore(FILE *out)
{
	fputs("\n" CLANG_FLOAT_CONTROL "#pragma float_control(pop)\n#endif\n", out);
}

int emit_c(FILE *out, derivation_t *d, const emit_opts_t *o, const char *banner, proof_log_t *log)
{
	int failures = 0, nuser = 0;
	names_t nm;
	fn_spec_t *user = NULL, *jac = NULL;
	char *text = NULL;
	size_t size = 0;
	FILE *body;
	if (!o->library && !fn_user_products(d, &user, &nuser))
		return 1;
	make_names(&nm, o);
	/* the body first, so that the include guard can be made from it */
	body = open_memstream(&text, &size);
	if (!body)
		fatal("out of memory");
	if (o->library) {
		fputs("#include <float.h>\n#include <math.h>\n\n#include \"axisrot.h\"\n#include \"axisrot-internal.h\"\n", body);
		contract_off(body);
		print_unused_macro(body, "axisrot__");
		print_scale_helpers(body, o, &nm);
		print_dd_helpers(body, o, "axisrot__", NULL, 0);
		print_degree_helpers(body, o, "axisrot__");
		print_fast_trig(body, o, "axisrot__", NULL, 0);
	} else {
		fputs("#include <float.h>\n#include <math.h>\n#include <stddef.h>\n#include <stdint.h>\n", body);
		contract_off(body);
		emit_helpers(body, o, &nm);
		print_dd_helpers(body, o, nm.helper, user, nuser);
		print_degree_helpers(body, o, nm.helper);
		print_fast_trig(body, o, nm.helper, user, nuser);
	}
	if (o->njacobian && !(jac = jacobian_specs(o, user, nuser))) {
		fclose(body);
		free(text);
		fn_user_products_free(user, nuser);
		free_names(&nm);
		return 1;
	}
	for (int p = 0; p < NPRECS; p++) {
		if (!((o->types >> p) & 1))
			continue;
		/* --jacobian alone emits the derivatives alone */
		for (int i = 0; i < fn_count && (o->nonly || !o->njacobian); i++)
			emit_one(body, d, &fn_catalog[i], (prec_id)p, o, &nm, log, &failures);
		for (int i = 0; i < nuser && (o->nonly || !o->njacobian); i++)
			emit_one(body, d, &user[i], (prec_id)p, o, &nm, log, &failures);
		for (int k = 0; k < o->njacobian; k++)
			for (int s = 0; s < NSTYLES; s++)
				if (o->styles & jac[k].styles & STYLE_BIT(s))
					emit_function(body, d, &jac[k], (style_t)s, (prec_id)p, o, &nm, log, &failures);
	}
	for (int k = 0; k < o->njacobian; k++)
		free((char *)jac[k].name);
	free(jac);
	contract_restore(body);
	if (fclose(body) != 0)
		fatal("out of memory");
	fprintf(out, "/* Generated by `%s`; do not edit. */\n", banner);
	if (o->unproved)
		fprintf(out, "/* NOT PROVED: emitted with --unproved; %s. */\n",
			failures ? "some functions below are not proved equal to their product"
				 : "the data file's identities do not all hold");
	if (o->library) {
		fputs("/* SPDX-License-Identifier: MIT */\n", out);
		fprintf(out, "/* axisrot, %s precision: the rotations of G. Murray, \"Rotation About an\n"
			"   Arbitrary Axis in 3 Dimensions\", derived from gen/murray.txt.  Every\n"
			"   expression below was proved equal to the product of the article's step\n"
			"   matrices when it was generated. */\n", precs[__builtin_ctz((unsigned)o->types)].type);
		fputs(text, out);
	} else {
		/* the guard: the prefix as given and the hash of the contents, so
		   that headers of one prefix and other options do not exclude
		   each other */
		unsigned long h = text_hash(text);
		fputs("/* Rotations about an arbitrary axis or line, after G. Murray, \"Rotation\n"
		      "   About an Arbitrary Axis in 3 Dimensions\", generated by axisrot-gen.\n"
		      "   Every expression below was proved equal to the product of the\n"
		      "   article's step matrices when it was generated.  Points are columns\n"
		      "   (x, y, z, 1) unless stated; theta in radians, right-handed.\n"
		      "   This file is yours: code emitted by axisrot-gen is not covered by\n"
		      "   axisrot's licence, and you may use it under terms of your choosing. */\n", out);
		if (o->header_only)
			fprintf(out, "#ifndef %sROTATIONS_%08lx_H\n#define %sROTATIONS_%08lx_H\n\n", o->prefix, h, o->prefix, h);
		fputs(text, out);
		if (o->header_only)
			fprintf(out, "\n#endif /* %sROTATIONS_%08lx_H */\n", o->prefix, h);
	}
	free(text);
	free_names(&nm);
	fn_user_products_free(user, nuser);
	return failures;
}
