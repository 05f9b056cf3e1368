/* SPDX-License-Identifier: MIT */
/* fpcore -- FPCore output (fpcore.h)

   Each core is one output of one function in one type and style: its
   arguments the function's scalar parameters in order, :name the C symbol
   and the output ("axisrot_paper_axis_matrix m[0][1]"), :precision the type
   the code evaluates in (real for the accurate style, whose double-word
   arithmetic FPCore has no precision for: its cores are the exact values
   the code rounds once), :pre the contract, and a let* of the graph's nodes
   the output depends on, in the code's order, a sum that the code computes
   as an fma (fma.h) written (fma x y z).  The helpers are written out:
   the direction's power-of-two scale from its largest component's
   exponent, the angles in degrees as sin and 1 - cos of pi/180 times them.
   The outputs of a rotation are the same real numbers in every style; they
   differ in how they round. */
#include "fpcore.h"

#include <stdlib.h>
#include <string.h>

#include "build.h"
#include "display.h"
#include "fma.h"
#include "util.h"

static const char *precision_of(const fn_ctx_t *c)
{
	const prec_t *p = prec_eval(c->prec, c->style);
	if (c->style == STYLE_ACCURATE)
		return "real";
	return p->bits == 24 ? "binary32" : p->bits == 53 ? "binary64" : "binary80";
}

static void print_const(FILE *out, const mpq_t q)
{
	if (mpz_cmp_ui(mpq_denref(q), 1) == 0)
		gmp_fprintf(out, "%Zd", mpq_numref(q));
	else
		gmp_fprintf(out, "%Zd/%Zd", mpq_numref(q), mpq_denref(q));
}

static void ref(FILE *out, const tree_t *t, int i)
{
	const node_t *n = &t->n[i];
	if (n->op == N_PARAM)
		fputs(n->text, out);
	else if (n->op == N_CONST)
		print_const(out, n->q);
	else
		fprintf(out, "t%d", i);
}

/* A sum that fuses a product (fused[], fma.h): (fma x y z), z or the
   product negated for a difference. */
static int fused_sum(FILE *out, const tree_t *t, int i, const char *fused)
{
	const node_t *n = &t->n[i];
	int m, z, minus;
	if ((n->op != N_ADD && n->op != N_SUB) || !(fused[n->a] || fused[n->b]))
		return 0;
	m = fused[n->a] ? n->a : n->b;
	z = fused[n->a] ? n->b : n->a;
	minus = n->op == N_SUB;
	fputs(minus && m == n->b ? "(fma (- " : "(fma ", out);
	ref(out, t, t->n[m].a);
	fputs(minus && m == n->b ? ") " : " ", out);
	ref(out, t, t->n[m].b);
	fputs(minus && m == n->a ? " (- " : " ", out);
	ref(out, t, z);
	fputs(minus && m == n->a ? "))" : ")", out);
	return 1;
}

/* The value of a node of the graph, in terms of the earlier ones. */
static void expr(FILE *out, const fn_ctx_t *c, int i, const char *fused)
{
	const tree_t *t = &c->t;
	const node_t *n = &t->n[i];
	static const char *const ops[] = {[N_ADD] = "+", [N_SUB] = "-", [N_MUL] = "*", [N_DIV] = "/"};
	if (fused_sum(out, t, i, fused))
		return;
	switch (n->op) {
	case N_ADD: case N_SUB: case N_MUL: case N_DIV:
		fprintf(out, "(%s ", ops[n->op]);
		ref(out, t, n->a);
		fputc(' ', out);
		ref(out, t, n->b);
		fputc(')', out);
		break;
	case N_NEG:
		fputs("(- ", out);
		ref(out, t, n->a);
		fputc(')', out);
		break;
	case N_CALL:
		if (strcmp(n->text, "sind") == 0 || strcmp(n->text, "cosd") == 0) {
			fprintf(out, "(%s (* (/ PI 180) ", n->text[0] == 's' ? "sin" : "cos");
			ref(out, t, n->a);
			fputs("))", out);
		} else if (strcmp(n->text, "sin_deg") == 0 || strcmp(n->text, "vers_deg") == 0) {
			fputs(n->text[0] == 's' ? "(sin (* (/ PI 180) " : "(- 1 (cos (* (/ PI 180) ", out);
			ref(out, t, n->a);
			fputs(n->text[0] == 's' ? "))" : ")))", out);
		} else {
			fprintf(out, "(%s ", n->text);
			ref(out, t, n->a);
			fputc(')', out);
		}
		break;
	case N_CALL2:
		fprintf(out, "(%s ", n->text);
		ref(out, t, n->a);
		fputc(' ', out);
		ref(out, t, n->b);
		fputc(')', out);
		break;
	case N_SCALE: {
		/* 2^-e, e = frexp's exponent of m = max(|a|, |b|, |c|), at least
		   the type's least; "up": 1 where e >= 0 or m = 0 */
		int least = -precs[c->prec].scale_min;
		char m[160], e[200];
		const char *name[3];
		int ops3[3] = {n->a, n->b, n->c};
		for (int k = 0; k < 3; k++)
			name[k] = t->n[ops3[k]].op == N_PARAM ? t->n[ops3[k]].text : NULL;
		if (name[0] && name[1] && name[2])
			snprintf(m, sizeof m, "(fmax (fabs %s) (fmax (fabs %s) (fabs %s)))", name[0], name[1], name[2]);
		else
			snprintf(m, sizeof m, "(fmax (fabs t%d) (fmax (fabs t%d) (fabs t%d)))", n->a, n->b, n->c);
		snprintf(e, sizeof e, "(+ (floor (log2 %s)) 1)", m);
		if (n->text)
			fprintf(out, "(if (== %s 0) 1 (if (>= %s 0) 1 (pow 2 (- (fmax %s %d)))))", m, e, e, -least);
		else
			fprintf(out, "(pow 2 (- (fmax %s %d)))", e, -least);
		break;
	}
	default:
		fatal("internal: fpcore: node %d of %s: an operation FPCore output does not know", i, c->name);
	}
}

/* The contract's precondition, or nothing. */
static void print_pre(FILE *out, const fn_spec_t *fn)
{
	if (fn->form == FORM_UNIT)
		fputs(" :pre (<= (fabs (- (+ (+ (* u u) (* v v)) (* w w)) 1)) 1/1048576)\n", out);
	else if (fn->check == CHECK_DIRECTION)
		fputs(" :pre (not (and (== u 0) (== v 0) (== w 0)))\n", out);
	else if (fn->check == CHECK_TWO_POINTS)
		fputs(" :pre (not (and (== a d) (== b e) (== c f)))\n", out);
	else if (fn->check == CHECK_XZ)
		fputs(" :pre (not (and (== u 0) (== v 0)))\n", out);
}

static void core(FILE *out, const fn_ctx_t *c, int e)
{
	const tree_t *t = &c->t;
	const char *names[FN_MAX_PARAMS];
	int n = fn_params(c->fn, names), first = 1;
	unsigned char *in = tree_cone(t, c->root[e], 1);
	char *fused = xcalloc((size_t)t->count, 1);
	char entry[32];
	fma_fused_output(c, e, fused);    /* as the code computes it */
	fn_output_name(c, e, entry, sizeof entry);
	fputs("(FPCore (", out);
	for (int k = 0; k < n; k++)
		fprintf(out, "%s%s", k ? " " : "", names[k]);
	fprintf(out, ")\n :name \"%s %s\"\n :precision %s\n", c->name, entry, precision_of(c));
	print_pre(out, c->fn);
	fputs(" (let* (", out);
	for (int i = 0; i < t->count; i++) {
		const node_t *nd = &t->n[i];
		if (!in[i] || nd->op == N_PARAM || nd->op == N_CONST || fused[i])
			continue;
		fprintf(out, "%s[t%d ", first ? "" : "\n        ", i);
		expr(out, c, i, fused);
		fputc(']', out);
		first = 0;
	}
	fputs(")\n  ", out);
	ref(out, t, c->root[e]);
	fputs("))\n\n", out);
	free(in);
	free(fused);
}

int fpcore_write(FILE *out, derivation_t *d, const table_opts_t *o)
{
	int cores = 0;
	text_t batches;
	text_init(&batches);
	fprintf(out, ";; Written by `%s`.\n", o->banner);
	fputs(";; The library's functions as FPCore 2.0 (fpbench.org): one core per output\n"
	      ";; of each function, type and style, the expression graph its code is printed\n"
	      ";; from; :name is the C symbol and the output; the accurate style's cores are\n"
	      ";; in :precision real (docs/generator.md, \"FPCore\").\n\n", out);
	for (int f = 0; f < fn_count; f++)
		for (int s = 0; s < NSTYLES; s++)
			for (int p = 0; p < NPRECS; p++) {
				const fn_spec_t *fn = &fn_catalog[f];
				fn_ctx_t c;
				if (!table_selects(o, fn, s, p))
					continue;
				if (fn->batch) {
					if (p == (o->types ? __builtin_ctz((unsigned)o->types) : 0))
						text_add(&batches, "%s%s (%s)", batches.n ? ", " : "", fn->name,
							 style_name((style_t)s));
					continue;
				}
				fn_build(&c, d, fn, (style_t)s, (prec_id)p, NULL);
				for (int e = 0; e < c.nout; e++, cores++)
					core(out, &c, e);
				fn_release(&c);
			}
	if (batches.n)
		fprintf(out, ";; No cores for the batches, which apply their point function to each\n"
			     ";; point: %s.\n", batches.s);
	text_clear(&batches);
	return cores;
}
