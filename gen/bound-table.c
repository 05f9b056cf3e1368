/* SPDX-License-Identifier: MIT */
/* bound-table -- the table of proved bounds (bound-table.h) */
#define _POSIX_C_SOURCE 200809L   /* open_memstream */
#include "bound-table.h"

#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "build.h"
#include "dd.h"
#include "display.h"
#include "fast-trig.h"
#include "gappa-table.h"
#include "util.h"

/* The analysis's own source, hashed by the Makefile: a row made by
   another version of it is stale.  (A build without it: 0.) */
#ifndef BOUND_ENGINE_HASH
#define BOUND_ENGINE_HASH 0ul
#endif

static uint64_t fnv(uint64_t h, const void *p, size_t n)
{
	const unsigned char *s = p;
	for (size_t i = 0; i < n; i++)
		h = (h ^ s[i]) * 1099511628211u;
	return h;
}

/* What the bound depends on: the graph (every node's operation, operands,
   constant, call and parameter), the outputs, the types, the options and
   the engine's version. */
static uint64_t fingerprint(const fn_ctx_t *c, const bound_opts_t *o)
{
	uint64_t h = 14695981039346656037u;
	unsigned long v = BOUND_ENGINE_HASH;
	int head[5] = {c->t.count, c->nout, (int)c->prec, (int)c->style, c->fma};
	h = fnv(h, &v, sizeof v);
	h = fnv(h, head, sizeof head);
	for (int i = 0; i < c->t.count; i++) {
		const node_t *n = &c->t.n[i];
		int ops[4] = {(int)n->op, n->a, n->b, n->c};
		h = fnv(h, ops, sizeof ops);
		if (n->text)
			h = fnv(h, n->text, strlen(n->text) + 1);
		if (n->op == N_CONST) {
			char *q = mpq_get_str(NULL, 16, n->q);
			h = fnv(h, q, strlen(q) + 1);
			free(q);
		}
	}
	h = fnv(h, c->root, (size_t)c->nout * sizeof *c->root);
	{
		char opts[128];
		int k = snprintf(opts, sizeof opts, "%a %a %a %a %a %a %d %a %a", o->libm_ulps[0], o->libm_ulps[1],
				 o->libm_ulps[2], o->hypot_ulps[0], o->hypot_ulps[1], o->hypot_ulps[2], o->max_boxes,
				 o->tolerance, o->unit_tolerance);
		h = fnv(h, opts, (size_t)k);
	}
	return h;
}

/* x as 2^k where it is a power of two, else as %g. */
static const char *power_or_number(double x, char *buf, size_t size)
{
	int e;
	if (frexp(x, &e) == 0.5)
		snprintf(buf, size, "2^%d", e - 1);
	else
		snprintf(buf, size, "%g", x);
	return buf;
}

int table_selects(const table_opts_t *o, const fn_spec_t *fn, int s, int p)
{
	int named = !o->only;
	for (int i = 0; i < o->nonly; i++)
		named |= strcmp(o->only[i], fn->name) == 0;
	return named && (fn->styles & STYLE_BIT(s)) && (!o->styles || (o->styles & (1 << s)))
	       && (!o->types || (o->types & (1 << p)));
}

/* x rounded up to a decimal of the given significant digits, as text: a
   bound shown is never below the bound. */
static const char *up_digits(char buf[32], double x, int digits)
{
	double k, m;
	if (!(x > 0) || !isfinite(x)) {
		snprintf(buf, 32, "%g", x);
		return buf;
	}
	k = floor(log10(x)) - (digits - 1);
	m = ceil(x / pow(10, k) * (1 + 1e-12));
	snprintf(buf, 32, "%.*g", digits, m * pow(10, k));
	return buf;
}

/* A bound as the table shows it: computed, rounded up; read from a table
   (--table), as it is there (rounded up already). */
static const char *shown(char buf[32], double x, const table_opts_t *o)
{
	if (x < 1e-300)    /* exact: the analysis's own rounding, 2^-1074, is all */
		return "0";
	if (!o->table)
		return up_digits(buf, x, 4);
	snprintf(buf, 32, "%.4g", x);
	return buf;
}

static const char *form_name(const fn_spec_t *fn)
{
	return fn->form == FORM_UNIT ? "unit" : fn->form == FORM_GENERAL ? "general" : "-";
}

/* The sine and cosine helpers' proved error for p bits, as 2^k. */
static const char *kernel_text(int p, char *buf, size_t size)
{
	double e, lo;
	const char *why;
	if (!dd_kernel_bound(p, &e, &lo, &why))
		snprintf(buf, size, "(no bound: %s)", why);
	else
		snprintf(buf, size, "2^%.1f", floor(log2(e) * 10) / 10 + 0.1);
	return buf;
}

static void header(FILE *out, table_format_t format, const table_opts_t *o)
{
	const bound_opts_t *b = &o->bound;
	switch (format) {
	case TABLE_TSV:
		fprintf(out, "# Written by `%s`; proved normwise bounds in ulps of the scale (docs/bounds.md).\n", o->banner);
		fputs("# function\ttype\tstyle\tform\tproved\tworst\tfirst-order\tboxes\tfingerprint\n", out);
		break;
	case TABLE_MARKDOWN: {
		char tol[32], kd[32], kl[32];
		fprintf(out, "<!-- Written by `%s`. -->\n", o->banner);
		fputs("# Proved error bounds\n\n", out);
		fputs("Each row bounds the rounding error of one function of the library, in one type and style, over "
		      "every input of its contract: the largest normwise error that the code as printed can make against "
		      "the exact rotation of its inputs as they are, in ulps of the problem's scale.  The scale is 1 in "
		      "the 3×3 block, as docs/accuracy.md measures it; in the translation column and for points it is "
		      "the largest of the positions' coordinates (the line point, and the point) and the result's, as "
		      "the audit's.  There the bound counts every error but the output's last rounding in ulps of the "
		      "positions' scale, which is never above the audit's, and that last rounding in ulps of the output "
		      "itself: half an ulp of the audit's scale, or at most one where the computed value crossed into "
		      "the binade above it.  `axisrot-gen bounds` computes them from the expression graph of "
		      "the emitted code (docs/generator.md, \"Proved bounds\"); the audit and the tests fail where a "
		      "measured error exceeds one.\n\n", out);
		fprintf(out, "What they rest on: every operation rounded to nearest in the type it is evaluated in, "
			     "fma where the code calls it (the fast style in double and float, which evaluates in "
			     "double: a product and the sum that reads it, rounded once) and no contraction elsewhere "
			     "(the library is built so); no result of an operation subnormal (the "
			     "audit's subnormal domains are not held to them); "
			     "libm's sin and cos within %g ulp (float), %g ulp (double), %g ulp (long double) of the "
			     "exact value, glibc's published maxima on x86-64 (`--libm-ulps`), and exact where that is ±1 "
			     "(cos 0 = 1: no other floating-point argument has a sine or cosine of ±1, so that every "
			     "other is below 1 and its ulp [1/2, 1)'s at most), in the paper style, the fast style "
			     "in long double, and the accurate style's float, which evaluates in double; the fast "
			     "style in double and float (evaluated in double) takes them from its own helper, proved "
			     "within %.3g ulp of 1 absolutely for |θ/2| ≤ 2^19 (docs/generator.md, \"The fast style's "
			     "sine and cosine\"), libm's beyond: the larger of that and libm's error; and in degrees from "
			     "its own helpers, for every finite angle within %.3g ulp of 1 (sin and cos, of the elementary "
			     "rotations) and %.3g (of half the angle reduced to a quarter turn, for the rest); "
			     "libm's hypot (T_xz and T_z in float, which evaluate in double) within %g ulp (double) and "
			     "%g ulp (long double) of the exact value, glibc's published maxima on x86-64 "
			     "(`--hypot-ulps`); the accurate style in double and "
			     "long double, in double-word, rests on no libm error: its sine and cosine helpers are proved "
			     "within %s (double) and %s (long double) of sin and cos for every finite argument, and each "
			     "double-word helper's own error bounded from its operands' magnitudes, or, for a square root "
			     "of a sum of exact squares (T_xz's and T_z's |<u,v>|, which can be 0 in T_z), relative to "
			     "the exact value at each point (docs/generator.md, \"Proved bounds\"); the angle any finite "
			     "value; for the unit forms, |u² + v² + w² − 1| at most %s (`--unit-tolerance`), their "
			     "bound being against the rotation about the direction normalized exactly, as the audit "
			     "measures them, so that it holds what the code's correction for the length leaves (to third "
			     "order: in long double, up to 16 ulps of it at that tolerance; none in float), but for the "
			     "paper style's, which takes the direction as unit and does not correct for it: theirs is "
			     "against the exact value of the article's unit formula at the direction as given, its "
			     "rounding error, to which what that formula is off the rotation where |<u,v,w>| ≠ 1 comes on "
			     "top (not a rounding: the audit's dir-share measures it in the 3×3 block; tests/t-fpcore.c holds the "
			     "rounding alone to the bound, against the formula); for the line "
			     "through two points, its direction P2 − P1 as the code computes it, rounded once, the bound "
			     "in ulps of P1's scale (and the result's).  The first-order column is the error the roundings can make, at worst, at the worst "
			     "point found: the proved bound is within its factor of the supremum the analysis can "
			     "reach (the branch and bound stops at a factor of %g, or after %d boxes, %ld where the outputs "
			     "depend on no position, as in a 3×3 block, and a box costs one evaluation of the code, not "
			     "nine; where the outputs "
			     "are double-words, rounded once, and the bound is half an ulp and a few hundredths, at %g or "
			     "after %ld; fewer where the boxes would cost more than %.2g in all, each its evaluations "
			     "times the operations evaluated times the noises, as a Jacobian's would; the boxes cover the "
			     "directions and angles the code's symmetries do not map to others, docs/generator.md, "
			     "\"Proved bounds\").  A Jacobian's column is "
			     "in ulps of its unit, as the audit measures it: 1 for the derivatives in x, y, z and P1 "
			     "(entries of R and I − R), the positions' scale for θ's, the scale over |<u, v, w>| "
			     "for the direction's; dM/dθ as the matrix.\n\n",
			b->libm_ulps[PREC_FLOAT], b->libm_ulps[PREC_DOUBLE], b->libm_ulps[PREC_LONG_DOUBLE],
			fast_trig_bound(1), fast_trig_deg_bound(1), fast_trig_half_deg_bound(1), b->hypot_ulps[PREC_DOUBLE], b->hypot_ulps[PREC_LONG_DOUBLE], kernel_text(53, kd, sizeof kd), kernel_text(64, kl, sizeof kl),
			power_or_number(b->unit_tolerance, tol, sizeof tol), b->tolerance, b->max_boxes,
			bound_no_position_budget(b), bound_dd_tolerance(b), bound_dd_budget(b), bound_work_budget());
		if (o->certified)
			fputs("The Gappa column is the bound an independent prover, Gappa, certifies for the same code "
			      "over the same inputs, from scripts the generator writes (\"Gappa certificates\" "
			      "below).\n\n", out);
		fprintf(out, "| function | type | style | proved (ulps) |%s worst entry | first-order at the worst point | boxes |\n",
			o->certified ? " Gappa (ulps) |" : "");
		fprintf(out, "|---|---|---|---|%s---|---|---|\n", o->certified ? "---|" : "");
		break;
	}
	case TABLE_TEXT:
		fprintf(out, "%-22s %-12s %-9s %10s  %-9s %12s %7s\n", "function", "type", "style", "proved", "worst",
			"first-order", "boxes");
		break;
	}
}

static void row(FILE *out, table_format_t format, const fn_ctx_t *c, const bound_t *b, const table_opts_t *o,
		certified_t *certified)
{
	char worst[32], gappa[48] = "", norm[32];
	const fn_spec_t *fn = c->fn;
	fn_output_name(c, b->worst, worst, sizeof worst);
	switch (format) {
	case TABLE_TSV:
		fprintf(out, "%s\t%s\t%s\t%s\t%s\t%s\t%.4g\t%d\t%016llx\n", fn->name, precs[c->prec].option,
			style_name(c->style), form_name(fn), shown(norm, b->norm, o), worst, b->attained, b->boxes,
			(unsigned long long)fingerprint(c, &o->bound));
		break;
	case TABLE_MARKDOWN:
		if (o->certified) {
			certified_row_t *r = certified_find(certified, c);
			if (r)
				snprintf(gappa, sizeof gappa, " %.4g |", r->bound);    /* rounded up already */
			else
				snprintf(gappa, sizeof gappa, " – |");
		}
		fprintf(out, "| `%s` | %s | %s | %s |%s `%s` | %.3g | %d |\n", fn->name, precs[c->prec].type,
			style_name(c->style), shown(norm, b->norm, o), gappa, worst, b->attained, b->boxes);
		break;
	case TABLE_TEXT:
		fprintf(out, "%-22s %-12s %-9s %10s  %-9s %12.3f %7d\n", fn->name, precs[c->prec].type,
			style_name(c->style), shown(norm, b->norm, o), worst, b->attained, b->boxes);
		break;
	}
}

/* The functions not bounded, by reason: "reason: `f` (styles), ..." */
enum { MAX_REASONS = 8 };
typedef struct {
	const char *why[MAX_REASONS];
	text_t list[MAX_REASONS];
	int n;
} skipped_t;

static void skip(skipped_t *k, const fn_spec_t *fn, style_t s, const char *why)
{
	int i = 0;
	while (i < k->n && strcmp(k->why[i], why))
		i++;
	if (i == k->n) {
		if (k->n == MAX_REASONS)
			i = k->n - 1;
		else
			k->why[k->n++] = why, text_init(&k->list[i]);
	}
	text_add(&k->list[i], "%s`%s` (%s)", k->list[i].n ? ", " : "", fn->name, style_name(s));
}

static void print_skipped(FILE *out, skipped_t *k)
{
	if (!k->n)
		return;
	fputs("\nNot bounded (in any type, where the reason names none):\n\n", out);
	for (int i = 0; i < k->n; i++)
		fprintf(out, "- %s: %s.\n", k->why[i], k->list[i].s);
}

/* The bound of c from a tsv table's row, as fn_bound would give it (but
   why, the reason of a function with no bound); 0 if it has no row. */
static int bound_from_table(const char *file, const fn_ctx_t *c, bound_t *b)
{
	FILE *f = fopen(file, "r");
	char line[512];
	int found = 0;
	memset(b, 0, sizeof *b);
	if (!f)
		return 0;
	while (!found && fgets(line, sizeof line, f)) {
		char name[64], type[32], style[32], form[16], worst[32], fp[32];
		if (line[0] == '#'
		    || sscanf(line, "%63s %31s %31s %15s %lf %31s %lf %d %31s", name, type, style, form, &b->norm, worst,
			      &b->attained, &b->boxes, fp) != 9
		    || strcmp(name, c->fn->name) || strcmp(type, precs[c->prec].option) || strcmp(style, style_name(c->style)))
			continue;
		found = 1;
		b->supported = 1;
		b->worst = fn_output_by_name(c, worst);
		if (b->worst < 0)
			b->worst = 0;
	}
	fclose(f);
	return found;
}

/* What the Gappa column rests on. */
static void print_gappa(FILE *out)
{
	fputs("\n## Gappa certificates\n\n"
	      "`axisrot-gen gappa -o DIR` writes one Gappa script (https://gappa.gitlabpages.inria.fr) per output of "
	      "each function above, type and style, and face of the direction's domain (`--derivative-types` keeps "
	      "the derivatives' to some of the types).  "
	      "A script is the output's "
	      "code twice: each operation rounded to nearest in its type (Gappa's own model of `float<ieee_32>`, "
	      "`float<ieee_64>` and `float<x86_80>`, subnormals included), and the same in exact arithmetic, "
	      "operation for operation, so that Gappa sees each error as one rounding plus its operands' errors; "
	      "the scripts of long double ask Gappa to compute at 100 bits (`#@-Eprecision=100`), above the "
	      "format's 64 (at its default, 60, the rounding of a value within [−1, 1] costs it half an ulp of "
	      "[1, 2), twice that of [1/2, 1)).  "
	      "Its hypotheses:\n\n"
	      "- the direction's largest component in [1, 2] (u, v or w: three faces; the others in [−2, 2], a superset "
	      "of the face; of the components the outputs use: T_xz reads w only in its scale, and has two faces, "
	      "u and v), each position in [−2, 2]; the faces where that component is negative too where "
	      "the code is not symmetric in the direction: where it is, every value it computes from (u, v, w, "
	      "sin θ) is its own or its negative at −(u, v, w, sin θ), exactly, rounding to nearest being odd, and "
	      "so is each output's error, which a face and its opposite then share (the derivatives in the "
	      "direction and in θ are odd, the rest even); "
	      "for the line through two points, the direction is P2 − P1 exactly, which the code rounds once "
	      "(P2 is seen only in it).  "
	      "Both enter the code homogeneously: a power of two times them gives the same bits times that power "
	      "(without overflow or underflow; the fast style's scale of the direction is such a power, so it is "
	      "taken to be 1), so these boxes hold every input, with the positions' scale in [1, 2) where the "
	      "outputs depend on them;\n", out);
	fputs("- for the unit forms, the direction in the cube [−(1 + δ/2), 1 + δ/2]³ about the unit sphere's shell, "
	      "one script an output (no faces: the code is not homogeneous in the direction), with e = u² + v² + w² "
	      "− 1 exactly in [−δ, δ], δ = 2^−20, and a variable r of which r²(1 + e) = 1 is all that is stated.  "
	      "The exact graph is then the rotation about the direction normalized exactly, as the first column's "
	      "is: where the code has Kt = K P(e) and St = S Q(e) (its correction for |<u,v,w>| ≠ 1), the exact "
	      "values are K/(1 + e) and S r.  Two more hints give the polynomials' truncation, K P − K/(1 + e) = "
	      "K (P (1 + e) − 1)/(1 + e) and S Q − S r = S (Q² (1 + e) − 1 + (1 − r² (1 + e)))/((Q + r)(1 + e)), "
	      "with P (1 + e) − 1 and Q² (1 + e) − 1 written out as polynomials in e whose low terms the "
	      "generator has cancelled exactly; Gappa checks that each hint is an identity, and a script where it "
	      "says one is not (\"not trivially equal\") is not proved.  The paper style's unit forms have no "
	      "correction, and their exact graph is the code's own, the article's formula at the direction as "
	      "given, with u² + v² + w² − 1 in [−δ, δ] stated of the direction itself.  Each component is split in half as many pieces as "
	      "a face's others, as wide as theirs, and where the code is symmetric in the direction, u is taken in "
	      "[0, 1 + δ/2] only, in half as many again (−d is every other direction, with the same bits or their "
	      "negative); a piece "
	      "where e cannot be in [−δ, δ] Gappa drops;\n"
	      "- each sine and cosine that libm returns within `--libm-ulps` ulps of 1 (2^−p each) of an exact value "
	      "in [−1, 1], about which nothing else is known (not cos² + sin² = 1);\n"
	      "- each hypot that libm returns (T_xz's r, T_z's r and l, in float, which evaluate in double) a variable r within `--hypot-ulps` ulps of "
	      "it (2^(1−p) each), relative, of y, the exact hypot of its operands as the code has them (r −/ y, "
	      "Gappa's relative error), and a hint that takes its own error apart from its operands', "
	      "r − x = (r − y) + (y − x), x the exact graph's hypot;\n", out);
	fputs("- for the accurate style in double and long double (double-word arithmetic, which Gappa has no "
	      "model of), each helper's result the exact operation on its operands where the helper is exact (a two-sum "
	      "or two-product of plain values, a product by a power of two; no underflow), else a variable within "
	      "the helper's own error of that operation, as the first column takes it: a few u² of their magnitudes, bounded by "
	      "gen/dd-bound.c from the magnitudes over the script's box (interval arithmetic, gen/gappa-dd.c); "
	      "T_xz's and T_z's r, the double-word square root of u² + v², u and v exact, a variable within the "
	      "error that gen/dd-bound.c proves for it relative to the exact value at each point, r −/ x (x the "
	      "exact graph's r), with no hint (T_z's can be 0, and so has no such bound on the box; T_xz's "
	      "relative one is the tighter); "
	      "the double-word sine and cosine within the error their analysis proves (`dd_kernel_bound`, and "
	      "the degrees' helpers'); each output that double-word rounded once to the type (a double-word that "
	      "another helper reads too, as the Jacobian's I − R reads R, is read before that rounding).  A hint per helper "
	      "takes its own error apart from its operands', and Gappa does the rest: how the operands' errors "
	      "propagate, the roundings, the last one.  These scripts' direction is in one piece, a batch's in as "
	      "many as the other batches' (the errors they propagate are of the order of u², which the pieces "
	      "shrink by little);\n"
	      "- each exact entry of the 3×3 block in [−1, 1]: it is a rotation (`verify` proves the product equal "
	      "to Rodrigues' form), but for the paper style's unit formula, which is not one where |<u,v,w>| ≠ 1, "
	      "and dM/dθ's; a Jacobian's derivatives in x, y and z, entries of R, in [−1, 1], and in P1, entries of "
	      "I − R, in [−1, 2];\n"
	      "- a Jacobian's derivative in the direction, a length over a length, has for its goal its error times "
	      "|<u,v,w>| (a square root in the script, exact), in ulps of the positions' scale: the first column's "
	      "metric;\n"
	      "- where an output depends on the positions, the goal is its error before its last rounding (the "
	      "cast to the output type, or its own last operation), which is then added as the first column adds "
	      "it: half an ulp of the scale, or one where the computed value crossed into the binade above;\n\n"
	      "and two hints: each quotient's error written relative to its divisor, a/b − A/B = (a − A)/b − "
	      "(A/B)(b − B)/b, and each direction component split in 8 pieces (the largest in 4; for the line through two points, "
	      "the batches and the derivatives, whose scripts are the heaviest, 4 and 2).  One output a "
	      "script: Gappa's search is faster and tighter so.\n\n"
	      "`make gappa-bounds` asks Gappa for its own enclosure of each output (`in ?`) and writes the largest, "
	      "per function, type and style, in ulps of the scale, 20% larger (before a last rounding counted apart, "
	      "which is added after) and rounded up to three digits, into "
	      "`docs/gappa.tsv`; `make prove-bounds` writes the scripts that state those bounds and fails unless "
	      "Gappa proves every one (CI runs it; `make check` runs a subset: `axis_matrix`, `rx` and `xyz` in double, "
	      "paper style, `t_z` in double and float, and three of `line_point_jacobian`'s).  The 20% is there because Gappa's search meets its terms in an order that depends on "
	      "where they lie in memory: the same script, run from another directory or on another machine, finds an "
	      "enclosure up to 16% apart, and with its goal stated it can fail where the same goal left open "
	      "(`in ?`) is proved within it.  A stated script that fails is therefore run again with its goal "
	      "left open, under four settings of Gappa's threshold for new results, and is proved by the first whose "
	      "enclosure lies within the bound (build-aux/gappa-run.sh): "
	      "Gappa's enclosure is as much a theorem as a stated goal.  Gappa's figure is looser than the first column where errors cancel or the positions "
	      "enter (it bounds each error by intervals, and sees the positions' box whole), and can be tighter "
	      "where the analysis above takes a rounding relative that Gappa sees in its binade.\n", out);
}

int bound_table(FILE *out, FILE *md, derivation_t *d, const table_opts_t *o)
{
	int rows = 0;
	skipped_t skipped = {0};
	certified_t certified = {0};
	if (o->certified && !certified_read(o->certified, &certified))
		return 0;
	if (o->table) {
		FILE *f = fopen(o->table, "r");
		if (!f) {
			error_at(o->table, 0, "cannot read it");
			return 0;
		}
		fclose(f);
	}
	header(out, o->format, o);
	if (md)
		header(md, TABLE_MARKDOWN, o);
	for (int f = 0; f < fn_count; f++) {
		const fn_spec_t *fn = &fn_catalog[f];
		for (int s = 0; s < NSTYLES; s++)
			for (int p = 0; p < NPRECS; p++) {
				fn_ctx_t c;
				bound_t b;
				if (!table_selects(o, fn, s, p))
					continue;
				fn_build(&c, d, fn, (style_t)s, (prec_id)p, NULL);
				if (!o->table)
					fn_bound(&c, &o->bound, &b);
				else if (!fn_bound_supported(&c, &o->bound, &b.why))
					b.supported = 0;
				else if (!bound_from_table(o->table, &c, &b))
					b.supported = 0, b.why = "no row in the table given";
				if (!b.supported) {
					if (o->format == TABLE_TEXT)
						fprintf(out, "%-22s %-12s %-9s %10s  (%s)\n", fn->name, precs[p].type,
							style_name((style_t)s), "-", b.why);
					if (p == (o->types ? __builtin_ctz((unsigned)o->types) : 0))    /* once, not per type */
						skip(&skipped, fn, (style_t)s, b.why);
					fn_release(&c);
					continue;
				}
				row(out, o->format, &c, &b, o, &certified);
				if (md)
					row(md, TABLE_MARKDOWN, &c, &b, o, &certified);
				rows++;
				fn_release(&c);
			}
	}
	if (o->format == TABLE_MARKDOWN) {
		print_skipped(out, &skipped);
		if (o->certified)
			print_gappa(out);
	}
	if (md) {
		print_skipped(md, &skipped);
		if (o->certified)
			print_gappa(md);
	}
	certified_free(&certified);
	for (int i = 0; i < skipped.n; i++)
		text_clear(&skipped.list[i]);
	return rows;
}

int bound_table_lookup(const char *file, const fn_ctx_t *c, double *bound)
{
	FILE *f = fopen(file, "r");
	char line[512], want[32];
	int found = 0;
	bound_opts_t o;
	bound_opts_default(&o);
	snprintf(want, sizeof want, "%016llx", (unsigned long long)fingerprint(c, &o));
	while (f && !found && fgets(line, sizeof line, f)) {
		char name[64], type[32], style[32], form[16], worst[32], fp[32];
		double attained;
		int boxes;
		found = line[0] != '#'
			&& sscanf(line, "%63s %31s %31s %15s %lf %31s %lf %d %31s", name, type, style, form, bound, worst,
				  &attained, &boxes, fp) == 9
			&& !strcmp(name, c->fn->name) && !strcmp(type, precs[c->prec].option)
			&& !strcmp(style, style_name(c->style)) && !strcmp(fp, want);
	}
	if (f)
		fclose(f);
	return found;
}

int bound_table_check(const char *file, derivation_t *d, const table_opts_t *o)
{
	FILE *f = fopen(file, "r");
	char line[512];
	int lineno = 0, bad = 0;
	unsigned char *seen = xcalloc((size_t)fn_count * NSTYLES * NPRECS, 1);
	if (!f) {
		free(seen);
		return -1;
	}
	while (fgets(line, sizeof line, f)) {
		char name[64], type[32], style[32], form[16], worst[32], fp[32];
		double proved, attained;
		int boxes, s, k;
		const fn_spec_t *fn;
		const prec_t *prec;
		fn_ctx_t c;
		bound_t b;
		lineno++;
		if (line[0] == '#')
			continue;
		if (sscanf(line, "%63s %31s %31s %15s %lf %31s %lf %d %31s", name, type, style, form, &proved, worst,
			   &attained, &boxes, fp) != 9) {
			error_at(file, lineno, "not a row of the bounds table");
			bad++;
			continue;
		}
		fn = fn_by_name(name);
		prec = prec_by_option(type);
		s = style_by_name(style);
		if (!fn || !prec || s < 0 || !(fn->styles & STYLE_BIT(s))) {
			error_at(file, lineno, "%s %s %s: no such function of the library", name, type, style);
			bad++;
			continue;
		}
		k = ((int)(fn - fn_catalog) * NSTYLES + s) * NPRECS + (int)(prec - precs);
		seen[k] = 1;
		fn_build(&c, d, fn, (style_t)s, (prec_id)(prec - precs), NULL);
		if (!fn_bound_supported(&c, &o->bound, &b.why)) {
			error_at(file, lineno, "%s %s %s: has no bound now (%s)", name, type, style, b.why);
			bad++;
		} else {
			char want[32];
			snprintf(want, sizeof want, "%016llx", (unsigned long long)fingerprint(&c, &o->bound));
			if (strcmp(want, fp)) {
				error_at(file, lineno, "%s %s %s: stale (the code or the analysis changed): run make proved-bounds",
					 name, type, style);
				bad++;
			}
		}
		fn_release(&c);
	}
	fclose(f);
	for (int i = 0; i < fn_count; i++)
		for (int s = 0; s < NSTYLES; s++)
			for (int p = 0; p < NPRECS; p++) {
				fn_ctx_t c;
				const char *why;
				if (!table_selects(o, &fn_catalog[i], s, p) || seen[(i * NSTYLES + s) * NPRECS + p])
					continue;
				fn_build(&c, d, &fn_catalog[i], (style_t)s, (prec_id)p, NULL);
				if (fn_bound_supported(&c, &o->bound, &why)) {
					error_at(file, lineno, "%s %s %s: bounded, but not in the table: run make proved-bounds",
						 fn_catalog[i].name, precs[p].option, style_name((style_t)s));
					bad++;
				}
				fn_release(&c);
			}
	free(seen);
	return bad;
}
