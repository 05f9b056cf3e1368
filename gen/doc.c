/* SPDX-License-Identifier: MIT */
/* doc -- the derivation written out, in the order of the article */
#include "doc.h"

#include <stdarg.h>
#include <stdlib.h>
#include <string.h>

#include "build.h"
#include "display.h"
#include "prove.h"
#include "util.h"

#define WIDTH 46      /* LaTeX source characters on one displayed line: a column of twocolumn */

typedef struct {
	FILE *out;
	doc_format_t f;
	derivation_t *d;
	int eq;            /* the number of the last result */
	int symbols_at;    /* the result that defined the styles' symbols, or 0 */
	proof_log_t log;
} doc_t;

static int latex(const doc_t *doc)
{
	return doc->f != DOC_MARKDOWN;
}

/* Prose is written once, in Markdown's inline markup: $math$, `code`,
   *emphasis*.  For LaTeX, code becomes \texttt with its specials escaped,
   emphasis \emph; math is the same in both. */
static void put_latex_text(FILE *out, const char *s, int code)
{
	for (; *s; s++) {
		switch (*s) {
		case '_':
			/* identifiers may break after an underscore */
			fputs(code ? "\\_\\allowbreak{}" : "\\_", out);
			break;
		case '/':
			fputs(code ? "/\\allowbreak{}" : "/", out);
			break;
		case '#': case '%': case '&': case '$': case '{': case '}':
			fprintf(out, "\\%c", *s);
			break;
		case '^': fputs("\\^{}", out); break;
		case '~': fputs("\\~{}", out); break;
		case '\\': fputs("\\textbackslash{}", out); break;
		case '-':
			/* keep -- and --- from becoming dashes in code; a long
			   name or address may break after one */
			fputs(code ? "-{}\\allowbreak{}" : "-", out);
			break;
		default: fputc(*s, out);
		}
	}
}

/* Markdown's inline markup ($math$, `code`, *emphasis*) as LaTeX. */
static void put_math_text(doc_t *doc, const char *text)
{
	char *chunk = xstrdup(text);
	for (char *p = chunk; *p;) {
		char open = *p, *end;
		if (open == '$' || open == '`' || open == '*') {
			end = strchr(p + 1, open);
			if (end) {
				*end = 0;
				if (open == '$')
					fprintf(doc->out, "$%s$", p + 1);
				else {
					fputs(open == '`' ? "\\texttt{" : "\\emph{", doc->out);
					put_latex_text(doc->out, p + 1, open == '`');
					fputc('}', doc->out);
				}
				p = end + 1;
				continue;
			}
		}
		{
			char one[2] = {*p, 0};
			put_latex_text(doc->out, one, 0);
		}
		p++;
	}
	free(chunk);
}

static void para(doc_t *doc, const char *fmt, ...) __attribute__((format(printf, 2, 3)));
static void para(doc_t *doc, const char *fmt, ...)
{
	va_list ap;
	char *chunk;
	va_start(ap, fmt);
	{
		int need = vsnprintf(NULL, 0, fmt, ap);
		va_end(ap);
		chunk = xmalloc((size_t)need + 1);
		va_start(ap, fmt);
		vsnprintf(chunk, (size_t)need + 1, fmt, ap);
	}
	va_end(ap);
	if (!latex(doc)) {
		fprintf(doc->out, "%s\n\n", chunk);
		free(chunk);
		return;
	}
	put_math_text(doc, chunk);
	fputs("\n\n", doc->out);
	free(chunk);
}

/* An address on a line of its own; ragged in LaTeX, so that it can break
   after any / or - without an overfull line. */
static void url(doc_t *doc, const char *address)
{
	if (latex(doc)) {
		fputs("{\\raggedright\\noindent \\texttt{", doc->out);
		put_latex_text(doc->out, address, 1);
		fputs("}\\par}\n\n", doc->out);
	} else {
		fprintf(doc->out, "<%s>\n\n", address);
	}
}

static void section(doc_t *doc, const char *title)
{
	fprintf(doc->out, latex(doc) ? "\\section{%s}\n\n" : "## %s\n\n", title);
}

/* A numbered result with a stable anchor. */
static void result(doc_t *doc, const char *anchor, const char *title)
{
	doc->eq++;
	/* numbered as an equation is (\eqref{axisrot:ANCHOR} prints "(N)"),
	   with a named destination ANCHOR for derivation.pdf#ANCHOR */
	if (latex(doc))
		fprintf(doc->out, "\\subsection*{(%d) %s}\\addcontentsline{toc}{subsection}{(%d) %s}%%\n"
			"\\refstepcounter{axisrotresult}\\label{axisrot:%s}\\hypertarget{%s}{}\n\n",
			doc->eq, title, doc->eq, title, anchor, anchor);
	else
		fprintf(doc->out, "<a id=\"%s\"></a>\n\n### (%d) %s\n\n", anchor, doc->eq, title);
}

static void begin_math(doc_t *doc)
{
	fputs(latex(doc) ? "\\begin{align*}\n" : "$$\n\\begin{aligned}\n", doc->out);
}

static void end_math(doc_t *doc)
{
	fputs(latex(doc) ? "\n\\end{align*}\n\n" : "\n\\end{aligned}\n$$\n\n", doc->out);
}

static void math_line(doc_t *doc, int *first, const char *lhs, const char *rhs)
{
	if (!*first)
		fputs(" \\\\\n", doc->out);
	*first = 0;
	print_aligned_latex(doc->out, lhs, rhs, WIDTH);
}

/* ------------------------------------------------------------ matrices */

static void rat_tex(text_t *b, rat_srcptr r)
{
	display_rat(b, r, FMT_LATEX);
}

/* A matrix with short entries, as the article prints it. */
static void show_matrix(doc_t *doc, const char *name, rat_t m[4][4], int n)
{
	text_t b;
	text_init(&b);
	for (int i = 0; i < n; i++) {
		for (int j = 0; j < n; j++) {
			if (j)
				text_add(&b, " & ");
			rat_tex(&b, m[i][j]);
		}
		if (i + 1 < n)
			text_add(&b, " \\\\ ");
	}
	fputs(latex(doc) ? "\\[\n" : "$$\n", doc->out);
	fprintf(doc->out, "%s = \\begin{pmatrix} %s \\end{pmatrix}\n", name, b.s);
	fputs(latex(doc) ? "\\]\n\n" : "$$\n\n", doc->out);
	text_clear(&b);
}

/* Entries one per line, expanded: m_ij = num / den. */
static void show_entries(doc_t *doc, const char *sym, rat_t m[4][4], int n, int skip_last_row)
{
	int first = 1;
	char lhs[32];
	begin_math(doc);
	for (int i = 0; i < n - (skip_last_row ? 1 : 0); i++)
		for (int j = 0; j < n; j++) {
			text_t b;
			text_init(&b);
			rat_tex(&b, m[i][j]);
			snprintf(lhs, sizeof lhs, "%s_{%d%d}", sym, i + 1, j + 1);
			math_line(doc, &first, lhs, b.s);
			text_clear(&b);
		}
	end_math(doc);
}

/* The outputs of a function as its code computes them, with the symbols
   they use defined first. */
static void show_function(doc_t *doc, const fn_spec_t *fn, style_t style)
{
	fn_ctx_t c;
	int *deps, ndeps, first = 1;
	char lhs[32];
	fn_build(&c, doc->d, fn, style, PREC_DOUBLE, NULL);
	fn_prove(&c, &doc->log);
	deps = display_named_deps(&c.t, c.root, c.nout, &ndeps);
	begin_math(doc);
	for (int k = 0; k < ndeps; k++) {
		node_t *n = &c.t.n[deps[k]];
		text_t b;
		int skip = 0;
		for (int e = 0; e < c.nout; e++)
			skip |= c.root[e] == deps[k];
		if (skip)
			continue;
		text_init(&b);
		display_node(&b, &c.t, deps[k], FMT_LATEX, display_symbol);
		math_line(doc, &first, display_symbol(n->name, FMT_LATEX), b.s);
		text_clear(&b);
	}
	for (int e = 0; e < c.nout; e++) {
		text_t b;
		node_t *n = &c.t.n[c.root[e]];
		if (c.cols && e / c.cols == 3)
			continue;   /* the last row is (0, 0, 0, 1) */
		text_init(&b);
		if (n->op == N_DIV && c.t.n[n->b].name && strcmp(c.t.n[n->b].name, "L") == 0) {
			/* (...)/L as 1/L [...], so that the sum can break across lines */
			text_add(&b, "\\frac{1}{L} \\bigl[ ");
			display_node(&b, &c.t, n->a, FMT_LATEX, display_symbol);
			text_add(&b, " \\bigr]");
		} else {
			display_node(&b, &c.t, c.root[e], FMT_LATEX, display_symbol);
		}
		if (c.cols)
			snprintf(lhs, sizeof lhs, "m_{%d%d}", e / c.cols + 1, e % c.cols + 1);
		else
			snprintf(lhs, sizeof lhs, "%c'", "xyz"[e]);
		math_line(doc, &first, lhs, b.s);
		text_clear(&b);
	}
	end_math(doc);
	free(deps);
	fn_release(&c);
}

static const char *paper_symbols =
	"where $C = \\cos\\theta$, $S = \\sin\\theta$, $K = 1 - \\cos\\theta$, "
	"$L = u^2 + v^2 + w^2$ and $\\ell = \\sqrt{L}$";

static const char *accurate_symbols =
	"where $s_h = \\sin\\frac{\\theta}{2}$ and $c_h = \\cos\\frac{\\theta}{2}$ (one "
	"evaluation), so that $S = 2 s_h c_h = \\sin\\theta$ and $K = 2 s_h^2 = 1 - \\cos\\theta$ "
	"without cancellation; $E(x)$ is the binary exponent of $x$; in the general form $\\sigma = 2^{-e}$, $e$ the binary exponent of the "
	"largest of $|u|, |v|, |w|$ (at least $-1020$), and $\\tau$, the same of the direction so "
	"scaled (1 but for a subnormal direction), scale the direction exactly, and $\\kappa$, the "
	"same of the positions but never below 1, scales tiny positions up (the results are divided by it "
	"again); "
	"$\\tilde K = K / L$ and $\\tilde S = S / \\ell$ carry its normalization, with $L$ and "
	"$\\ell$ those of the scaled direction $u\\sigma\\tau, v\\sigma\\tau, w\\sigma\\tau$, whose products are "
	"exact in double-word arithmetic; in the unit form, whose direction "
	"is unit only to its rounding, $\\delta = u^2 + v^2 + w^2 - 1$ and $\\rho = 1 - \\delta/2 + "
	"3\\delta^2/8 - 5\\delta^3/16$, $1/\\sqrt{1 + \\delta}$ to third order (the fast style's to second, "
	"without the $\\delta^3$ term), $\\tilde K = \\rho^2 K$ and "
	"$\\tilde S = \\rho S$, which the unit relation makes $\\delta = 0$, $\\rho = 1$. In double and long double every operation but the products by "
	"powers of two is evaluated in double-word arithmetic, with $s_h$ and $c_h$ from a "
	"double-word sine and cosine, and each entry is rounded once";

/* A final result: the paper style (as published) and the accurate style. */
static void final_result(doc_t *doc, const char *anchor, const char *title, const char *what)
{
	const fn_spec_t *fn = fn_by_anchor(anchor);
	if (!fn)
		fatal("internal: no function with anchor %s", anchor);
	result(doc, anchor, title);
	para(doc, "%s Collected on $1 - \\cos\\theta$, $\\cos\\theta$ and $\\sin\\theta$ as the "
	     "article publishes it (the paper style, `axisrot_paper_%s`):", what, fn->name);
	show_function(doc, fn, STYLE_PAPER);
	if (!doc->symbols_at)
		para(doc, "%s.", paper_symbols);
	para(doc, "The accurate style (`axisrot_%s`) computes the same matrix as", fn->name);
	show_function(doc, fn, STYLE_ACCURATE);
	if (!doc->symbols_at) {
		/* the symbols once, at the first final result; the others refer to it */
		doc->symbols_at = doc->eq;
		para(doc, "%s. Both were proved equal to the product above, modulo the side relations, "
		     "when they were emitted.", accurate_symbols);
	} else {
		para(doc, "with the symbols of result (%d). Both were proved equal to the product above, "
		     "modulo the side relations, when they were emitted.", doc->symbols_at);
	}
}

/* -------------------------------------------------------------- document */

static void front(doc_t *doc, const char *banner)
{
	if (doc->f == DOC_LATEX) {
		fprintf(doc->out, "%% Generated by `%s`; do not edit.\n", banner);
		fputs("\\documentclass[10pt]{article}\n"
		      "\\usepackage[a4paper,margin=2cm]{geometry}\n"
		      "\\usepackage{amsmath}\n"
		      "\\usepackage{tikz}\n"
		      "\\usepackage{hyperref}\n"
		      "\\hypersetup{pdftitle={Rotation about an arbitrary axis in three dimensions: the derivation},\n"
		      "  pdfauthor={axisrot, after G. Murray}}\n"
		      "\\allowdisplaybreaks\n"
		      "\\emergencystretch=2em\n"
		      "\\newcounter{axisrotresult}\n"
		      "\\title{Rotation about an arbitrary axis in three dimensions:\\\\ the derivation}\n"
		      "\\author{axisrot, after G.~Murray}\n"
		      "\\date{}\n"
		      "\\begin{document}\n"
		      "\\maketitle\n"
		      "\\tableofcontents\n\n", doc->out);
	} else if (doc->f == DOC_LATEX_BODY) {
		fprintf(doc->out, "%% Generated by `%s`; do not edit.\n", banner);
		fputs("% The derivation, to \\input into a document that loads amsmath.  Each\n"
		      "% result is numbered as an equation and labelled axisrot:ANCHOR, the anchors\n"
		      "% of docs/derivation.md and of the C comments: \\eqref{axisrot:line-matrix}.\n"
		      "% Its displays may break across pages, within this group only.\n"
		      "\\begingroup\\allowdisplaybreaks\n"
		      "\\makeatletter\\@ifundefined{c@axisrotresult}{\\newcounter{axisrotresult}}{}\\makeatother\n"
		      "\\setcounter{axisrotresult}{0}\n"
		      "\\providecommand{\\hypertarget}[2]{#2}\n\n", doc->out);
	} else {
		fprintf(doc->out, "<!-- Generated by `%s`; do not edit. -->\n", banner);
		fputs("# Rotation about an arbitrary axis in three dimensions: the derivation\n\n", doc->out);
	}
	para(doc, "This is the derivation of G. Murray, *Rotation About an Arbitrary Axis in 3 "
	     "Dimensions* (2013), as `axisrot-gen` computes it: the step matrices are read from "
	     "`gen/murray.txt`, written once as the article gives them; every product below is "
	     "multiplied out in exact rational arithmetic (GMP), and every entry is a normal form "
	     "modulo the side relations");
	begin_math(doc);
	{
		int first = 1;
		math_line(doc, &first, "\\cos^2\\theta + \\sin^2\\theta", "1");
		math_line(doc, &first, "r^2", "u^2 + v^2 \\qquad (r = \\sqrt{u^2 + v^2})");
		math_line(doc, &first, "\\ell^2", "L = u^2 + v^2 + w^2 \\qquad (\\ell = \\sqrt{L})");
	}
	end_math(doc);
	para(doc, "(with $u^2 + v^2 + w^2 = 1$ added for the unit forms). The rules rewrite "
	     "the squares $r^2$, $\\ell^2$ and $\\sin^2$; their left sides are leading terms of one "
	     "lexicographic order, so an expression is zero exactly when its normal form is. "
	     "Points are columns $(x, y, z, 1)$, matrices act on the left, $\\theta$ is in radians "
	     "and positive $\\theta$ turns counterclockwise seen from the tip of $\\langle u,v,w\\rangle$. "
	     "The results are numbered, and their anchors (for example `#unit-line-matrix`) are "
	     "the ones the comments of the generated C cite. The article's text has no section "
	     "numbers; the ones used here and in the C comments are assigned from its prose, in "
	     "its order: 2 the translation $T_{P_1}$, 3 the rotations about the coordinate axes, "
	     "4 the steps $T_{xz}$ and $T_z$, 5 the rotation about an axis through the origin, "
	     "6 the rotation about an arbitrary line.");
}

/* The figure of the geometry: the axes, the line through P1 along
   <u,v,w>, and a point rotated about it (docs/geometry.svg draws the same
   for the Markdown).  In a host paper, drawn only if it loads tikz. */
static void figure(doc_t *doc)
{
	static const char *const caption =
		"The line through $P_1 = (a, b, c)$ with direction $\\langle u,v,w\\rangle$, and a point $p$ "
		"rotated by $\\theta$ about it to $p'$. The seven steps: $T_{P_1}$ takes $P_1$ to the "
		"origin, $T_{xz}$ turns the line about $z$ into the $xz$ plane, $T_z$ about $y$ onto the "
		"$z$ axis, $R_z(\\theta)$ rotates, and $T_z^{-1}$, $T_{xz}^{-1}$, $T_{P_1}^{-1}$ undo the "
		"three steps.";
	if (!latex(doc)) {
		fprintf(doc->out, "![%s](geometry.svg)\n\n*Figure.* ", "the line, P1, its direction and a point rotated about it");
		para(doc, "%s", caption);
		return;
	}
	fputs("\\ifdefined\\tikz\n\\begin{figure}[htbp]\\centering\n"
	      "\\begin{tikzpicture}[>=stealth, scale=1]\n"
	      "  \\draw[->] (0,0) -- (3,0) node[right] {$y$};\n"
	      "  \\draw[->] (0,0) -- (0,2.6) node[above] {$z$};\n"
	      "  \\draw[->] (0,0) -- (-1.3,-0.44) node[left] {$x$};\n"
	      "  \\draw[thick] (0.21,-0.28) -- (2.82,2.04);\n"
	      "  \\draw[->, line width=1.6pt] (1.2,0.6) -- (2.1,1.4) node[midway, above left] {$\\langle u,v,w\\rangle$};\n"
	      "  \\fill (1.2,0.6) circle (1.6pt) node[below right] {$P_1 = (a,b,c)$};\n"
	      "  \\fill (2.7,0.9) circle (1.6pt) node[right] {$p$};\n"
	      "  \\fill (1.6,2.0) circle (1.6pt) node[left] {$p'$};\n"
	      "  \\draw[->, dashed] (2.7,0.9) .. controls (2.7,2.1) .. (1.6,2.0) node[pos=0.45, right] {$\\theta$};\n"
	      "\\end{tikzpicture}\n\\caption{", doc->out);
	put_math_text(doc, caption);
	fputs("}\\label{axisrot:figure}\n\\end{figure}\n\\fi\n\n", doc->out);
}

static void step_matrices(doc_t *doc)
{
	static const struct {
		const char *name, *tex, *anchor, *title;
	} steps[] = {
		{"T_P1", "T_{P_1}", "t-p1", "$T_{P_1}$: the translation of $P_1 = (a, b, c)$ to the origin"},
		{"T_P1^-1", "T_{P_1}^{-1}", "t-p1-inverse", "$T_{P_1}^{-1}$"},
		{"R_x", "R_x(t)", "rx", "$R_x$: the rotation about the $x$ axis"},
		{"R_y", "R_y(t)", "ry", "$R_y$: the rotation about the $y$ axis"},
		{"R_z", "R_z(t)", "rz", "$R_z$: the rotation about the $z$ axis"},
		{"T_xz", "T_{xz}", "t-xz", "$T_{xz}$: about $z$, taking $\\langle u,v,w\\rangle$ into the $xz$ plane"},
		{"T_xz^-1", "T_{xz}^{-1}", "t-xz-inverse", "$T_{xz}^{-1}$"},
		{"T_z", "T_z", "t-z", "$T_z$: about $y$, taking it onto the $z$ axis"},
		{"T_z^-1", "T_z^{-1}", "t-z-inverse", "$T_z^{-1}$"},
	};
	section(doc, "The step matrices (the article's sections 2 to 4)");
	para(doc, "As the article gives them ($r = \\sqrt{u^2+v^2}$, $\\ell = \\sqrt{L}$; $R_x$, $R_y$ "
	     "and $R_z$ are written with a parameter $t$, instantiated at $\\theta$, $\\alpha$, "
	     "$\\beta$, $\\gamma$ below). $T_{xz}$ and $T_z$ need $u$ and $v$ not both zero.");
	for (size_t i = 0; i < sizeof steps / sizeof steps[0]; i++) {
		int k = article_find_matrix(&doc->d->art, steps[i].name);
		if (k < 0)
			fatal("internal: no matrix %s", steps[i].name);
		result(doc, steps[i].anchor, steps[i].title);
		para(doc, "(%s:%d, article %s)", doc->d->art.file, doc->d->art.matrix[k].line,
		     doc->d->art.matrix[k].section);
		show_matrix(doc, steps[i].tex, doc->d->art.matrix[k].m, 4);
	}
	{
		proof_log_t before = doc->log;
		prove_inverses(&doc->log, doc->d);
		para(doc, "Multiplied out, $T_{P_1} T_{P_1}^{-1}$, $T_{xz} T_{xz}^{-1}$ and "
		     "$T_z T_z^{-1}$ are the identity (%d identities proved).",
		     doc->log.proved - before.proved);
	}
}

static void partial(doc_t *doc, const char *product, int k, const char *anchor, const char *title,
		    const char *text, int n)
{
	rat_t m[4][4];
	int p = article_find_product(&doc->d->art, product);
	if (p < 0)
		fatal("internal: no product %s", product);
	matrix_init(m);
	article_partial(m, &doc->d->art, p, k, &doc->d->general);
	result(doc, anchor, title);
	para(doc, "%s", text);
	show_entries(doc, "m", m, n, 0);
	matrix_clear(m);
}

static void about_origin(doc_t *doc)
{
	section(doc, "Rotation about the origin (the article's section 5)");
	partial(doc, "axis", 2, "p-z-xz", "$T_z T_{xz}$",
		"Steps 2 and 3 take $\\langle u,v,w\\rangle$ onto the $z$ axis: "
		"$T_z T_{xz} (u, v, w)^T = (0, 0, \\sqrt{L})^T$.", 3);
	partial(doc, "axis", 3, "p-rz", "$R_z(\\theta)\\, T_z T_{xz}$", "Step 4, the rotation by $\\theta$:", 3);
	partial(doc, "axis", 4, "p-z-inverse", "$T_z^{-1} R_z(\\theta)\\, T_z T_{xz}$", "Step 5:", 3);
	partial(doc, "axis", 5, "p-axis", "$T_{xz}^{-1} T_z^{-1} R_z(\\theta)\\, T_z T_{xz}$",
		"Step 6. Reduced with $r^2 = u^2 + v^2$ and $\\ell^2 = L$, the factors $u^2 + v^2$ "
		"cancel, and with them every $r$: the result holds for $u = v = 0$ too, although "
		"$T_{xz}$ does not.", 3);
	final_result(doc, "axis-matrix", "The rotation about $\\langle u,v,w\\rangle$ through the origin",
		     "The same, simplified with $L$.");
	final_result(doc, "unit-axis-matrix", "The rotation about a unit $\\langle u,v,w\\rangle$",
		     "At $L = u^2 + v^2 + w^2 = 1$.");
	final_result(doc, "axis-point", "$f(x,y,z,u,v,w,\\theta)$",
		     "The matrix times $(x, y, z)$.");
	final_result(doc, "unit-axis-point", "$f(x,y,z,u,v,w,\\theta)$, unit direction",
		     "At $L = 1$.");
}

static void about_line(doc_t *doc)
{
	section(doc, "Rotation about an arbitrary line (the article's section 6)");
	partial(doc, "line", 6, "p-line-translated", "$T_{xz}^{-1} T_z^{-1} R_z(\\theta)\\, T_z T_{xz} T_{P_1}$",
		"Step 1 first: the translation of $P_1 = (a, b, c)$ to the origin.", 4);
	final_result(doc, "line-matrix", "The rotation about the line through $(a,b,c)$, direction $\\langle u,v,w\\rangle$",
		     "Step 7, $T_{P_1}^{-1}$ applied last, gives $T_{P_1}^{-1} T_{xz}^{-1} T_z^{-1} R_z(\\theta) "
		     "T_z T_{xz} T_{P_1}$.");
	final_result(doc, "unit-line-matrix", "The rotation about a line with unit direction",
		     "At $L = 1$.");
	final_result(doc, "line-point", "$f(x,y,z,a,b,c,u,v,w,\\theta)$", "The matrix times $(x, y, z, 1)$.");
	final_result(doc, "unit-line-point", "$f(x,y,z,a,b,c,u,v,w,\\theta)$, unit direction", "At $L = 1$.");
	final_result(doc, "two-point-matrix", "The line through two points",
		     "Through $P_1 = (a, b, c)$ and $P_2 = (d, e, f)$, with $\\langle u,v,w\\rangle = "
		     "\\langle d-a, e-b, f-c\\rangle$ (the code computes the differences first).");
}

static void elementary(doc_t *doc)
{
	section(doc, "Composed rotations (the article's section 3)");
	result(doc, "xyz", "About $x$, then $y$, then $z$: $R_z(\\gamma) R_y(\\beta) R_x(\\alpha)$");
	show_entries(doc, "m", doc->d->xyz, 3, 0);
	result(doc, "zyx", "About $z$, then $y$, then $x$: $R_x(\\alpha) R_y(\\beta) R_z(\\gamma)$");
	show_entries(doc, "m", doc->d->zyx, 3, 0);
}

/* Outputs first .. first + count - 1 of a function's exact targets, one
   per line, named by lhs (printf format of the index from 0). */
static void show_targets(doc_t *doc, const fn_spec_t *fn, int first_out, int stride, int count,
			 const char *lhs_fmt)
{
	fn_ctx_t c;
	int first = 1;
	fn_build(&c, doc->d, fn, STYLE_ACCURATE, PREC_DOUBLE, NULL);
	begin_math(doc);
	for (int k = 0; k < count; k++) {
		text_t b;
		char lhs[48];
		text_init(&b);
		rat_tex(&b, c.target[first_out + k * stride]);
		snprintf(lhs, sizeof lhs, lhs_fmt, k + 1);
		math_line(doc, &first, lhs, b.s);
		text_clear(&b);
	}
	end_math(doc);
	fn_release(&c);
}

/* The derivatives: differentiated exactly, by the chain rule through l,
   cos and sin, from the results above. */
static void derivatives(doc_t *doc)
{
	const fn_spec_t *lp = fn_by_anchor("line-point-jacobian"), *ap = fn_by_anchor("axis-point-jacobian");
	const fn_spec_t *dm = fn_by_anchor("line-matrix-dtheta");
	if (!lp || !ap || !dm)
		fatal("internal: the catalog has no derivative functions");
	section(doc, "Derivatives");
	para(doc, "The generator differentiates the results exactly: each entry is a rational "
	     "function of the parameters, $\\ell = \\sqrt{L}$, $\\cos\\theta$ and $\\sin\\theta$, "
	     "and its derivative follows by the chain rule through $d\\ell/du = u/\\ell$ (and in "
	     "$v$, $w$) and $d\\cos\\theta/d\\theta = -\\sin\\theta$, $d\\sin\\theta/d\\theta = "
	     "\\cos\\theta$, reduced modulo the side relations. The functions that compute them "
	     "were proved equal to these derivatives when they were emitted.");
	result(doc, "line-point-jacobian", "The Jacobian of the point about a line");
	para(doc, "`axisrot_line_point_jacobian` computes the point $p$ as `axisrot_line_point` "
	     "does, and the derivatives $J_{ik} = \\partial p_i / \\partial q_k$ in its "
	     "parameters $q$, in the order $x$, $y$, $z$, $a$, $b$, $c$, $u$, $v$, $w$, $\\theta$. In "
	     "$x$, $y$, $z$ the columns are those of $R$, the $3 \\times 3$ block of the line's "
	     "matrix; in $a$, $b$, $c$ those of $I - R$; in $u$, $v$, $w$ they are homogeneous of "
	     "degree $-1$ in the direction and orthogonal to it (the rotation depends on the "
	     "direction alone); in $\\theta$:");
	show_targets(doc, lp, 3 + 9, 10, 3, "\\partial p_%d / \\partial\\theta");
	para(doc, "and in $u$:");
	show_targets(doc, lp, 3 + 6, 10, 3, "\\partial p_%d / \\partial u");
	result(doc, "axis-point-jacobian", "The Jacobian of the point about an axis");
	para(doc, "`axisrot_axis_point_jacobian`: the same at $P_1 = 0$, in $x$, $y$, $z$, $u$, "
	     "$v$, $w$, $\\theta$; in $\\theta$:");
	show_targets(doc, ap, 3 + 6, 7, 3, "\\partial p_%d / \\partial\\theta");
	result(doc, "line-matrix-dtheta", "The derivative of the line's matrix in $\\theta$");
	para(doc, "`axisrot_line_matrix_dtheta`, $dM/d\\theta$ (its last row zero), row by row:");
	show_targets(doc, dm, 0, 1, 12, "m'_{%d}");
}

static void published(doc_t *doc, const char *file)
{
	proof_log_t before = doc->log;
	section(doc, "The published formulas");
	prove_published(&doc->log, doc->d, file);
	para(doc, "`%s` transcribes the closed forms the author published with the article (in "
	     "the Java code that accompanies it, package `arbaxisrot`): the unit and general "
	     "matrices about a line, and the point functions about a line and about the origin. "
	     "Each of its %d formulas was proved equal to the entry derived here; %d were not. "
	     "The transcriptions that circulate with the typos `-c*v+v*w` for `-c*v+b*w`, or "
	     "`(a*u+c*w ...)` in the third coordinate, fail.",
	     file, doc->log.proved - before.proved, doc->log.failed - before.failed);
}

static void closing(doc_t *doc)
{
	section(doc, "Verification");
	prove_properties(&doc->log, doc->d);
	para(doc, "Writing this document proved %d identities (%d failed): the inverses, the "
	     "published formulas, every displayed code form against its product, and that the "
	     "results are rotations: $R R^T = I$ and $\\det R = 1$ for every $3 \\times 3$ block, "
	     "$M(\\theta) M(-\\theta) = I$, the line $P_1 + t \\langle u,v,w\\rangle$ fixed, "
	     "$T_z T_{xz} \\langle u,v,w\\rangle = (0, 0, \\sqrt{L})$, the unit product multiplied out "
	     "on its own equal to the general one at $L = 1$, the composed rotations equal to "
	     "the products of $R_x$, $R_y$, $R_z$, and the product equal to Rodrigues' form: "
	     "$R = \\cos\\theta\\, I + (1 - \\cos\\theta)\\, n n^T + \\sin\\theta\\, [n]_\\times$ "
	     "with $n = \\langle u,v,w\\rangle / \\sqrt{L}$, and the translation $(I - R) P_1$, in "
	     "the general and the unit form; of the derivatives, that $\\partial p/\\partial x + "
	     "\\partial p/\\partial P_1 = I$, that the columns in $u$, $v$, $w$ are orthogonal to "
	     "the direction, and that $\\partial p/\\partial\\theta = n \\times (p - P_1)$. "
	     "`axisrot-gen verify gen/murray.txt "
	     "gen/published.txt` proves them, and every emitted function, one line each.",
	     doc->log.proved, doc->log.failed);
	section(doc, "References");
	para(doc, "G. Murray, *Rotation About an Arbitrary Axis in 3 Dimensions*, 2013, with Java code "
	     "for its matrices and formulas (package `arbaxisrot`): the algorithm, its step "
	     "matrices and the closed forms proved here. On the author's page:");
	url(doc, "https://sites.google.com/site/glennmurray/Home/rotation-matrices-and-formulas");
	para(doc, "O. Rodrigues, *Des lois géométriques qui régissent les déplacements "
	     "d'un système solide dans l'espace*, Journal de Mathématiques Pures et "
	     "Appliquées 5 (1840), 380–440. The form $\\cos\\theta\\, I + (1 - \\cos\\theta)\\, "
	     "n n^T + \\sin\\theta\\, [n]_\\times$ the product is proved equal to.");
	para(doc, "R. Goldman, *Matrices and transformations*, in A. S. Glassner (ed.), Graphics Gems, "
	     "Academic Press, 1990, 472–475; and J. B. Kuipers, *Quaternions and Rotation "
	     "Sequences*, Princeton University Press, 1999: the axis-angle form in graphics and "
	     "in aerospace.");
	if (doc->f == DOC_LATEX)
		fputs("\\end{document}\n", doc->out);
	else if (doc->f == DOC_LATEX_BODY)
		fputs("\\endgroup\n", doc->out);
}

int doc_write(FILE *out, derivation_t *d, doc_format_t format, const char *published_file,
	      const char *banner)
{
	doc_t doc = {out, format, d, 0, 0, {NULL, 0, 0, NULL, NULL, 0, ""}};
	front(&doc, banner);
	figure(&doc);
	step_matrices(&doc);
	elementary(&doc);
	about_origin(&doc);
	about_line(&doc);
	derivatives(&doc);
	published(&doc, published_file);
	closing(&doc);
	return doc.log.failed;
}
