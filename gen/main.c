/* axisrot-gen -- derive the article's rotations and emit, prove and
   document them */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "derive.h"
#include "display.h"
#include "doc.h"
#include "emit.h"
#include "prove.h"
#include "util.h"

static const char usage[] =
	"usage: axisrot-gen c [--type double|float|long-double] [-o FILE] DATA\n"
	"       axisrot-gen verify DATA PUBLISHED\n"
	"       axisrot-gen derive --format markdown|latex|latex-body [-o FILE] DATA PUBLISHED\n"
	"       axisrot-gen expr --matrix NAME --entry I[,J] [--format c|latex|text]\n"
	"                        [--style accurate|paper] [--type TYPE] DATA\n"
	"       axisrot-gen --help\n"
	"\n"
	"DATA is the article's step matrices (gen/murray.txt).\n"
	"  c       emit the library's C for one precision (default double), proving\n"
	"          every expression equal to the product of the step matrices;\n"
	"          with -o, write FILE only if its contents change\n"
	"  verify  prove, exactly, one line each: the article's inverses; that its\n"
	"          rotations are rotations (R R^T = I, det R = 1, M(theta) M(-theta) = I,\n"
	"          the line fixed, T_z T_xz <u,v,w> = (0,0,sqrt L)); the published\n"
	"          formulas PUBLISHED (gen/published.txt) against the derivation; and\n"
	"          every emitted expression, all precisions and styles\n"
	"  derive  write the whole derivation, in the order of the article, as\n"
	"          Markdown, a standalone LaTeX document, or a LaTeX body to \\input\n"
	"  expr    print one entry of a matrix or point function as the code computes\n"
	"          it, with the symbols it uses: NAME is line-matrix, unit-line-matrix,\n"
	"          line-point, unit-line-point, axis-matrix, unit-axis-matrix,\n"
	"          axis-point, unit-axis-point, two-point-matrix, rx, ry, rz, xyz,\n"
	"          zyx, t-p1, t-xz or t-z; a point's entry is one number (1 to 3)\n";

static int usage_error(const char *msg)
{
	if (msg)
		fprintf(stderr, "axisrot-gen: %s\n", msg);
	fputs(usage, stderr);
	return 2;
}

/* Replace path by the contents of tmp if they differ; remove tmp. */
static int install_if_changed(const char *tmp, const char *path)
{
	FILE *a = fopen(tmp, "rb"), *b = fopen(path, "rb");
	int same = a && b;
	while (same) {
		int x = getc(a), y = getc(b);
		if (x != y)
			same = 0;
		if (x == EOF || y == EOF)
			break;
	}
	if (a)
		fclose(a);
	if (b)
		fclose(b);
	if (same)
		return remove(tmp) == 0;
	return rename(tmp, path) == 0;
}

static char *join_command(int argc, char **argv)
{
	size_t n = strlen("axisrot-gen") + 1;
	char *s;
	for (int i = 1; i < argc; i++)
		n += strlen(argv[i]) + 1;
	s = xmalloc(n);
	strcpy(s, "axisrot-gen");
	for (int i = 1; i < argc; i++) {
		strcat(s, " ");
		strcat(s, argv[i]);
	}
	return s;
}

/* Open FILE.tmp for writing (or stdout when path is NULL). */
static FILE *open_output(const char *path, char **tmp)
{
	FILE *out;
	if (!path)
		return stdout;
	*tmp = xmalloc(strlen(path) + 8);
	sprintf(*tmp, "%s.tmp", path);
	out = fopen(*tmp, "w");
	if (!out)
		error_at(NULL, 0, "cannot write %s", *tmp);
	return out;
}

/* Close the output; on success move it into place if it changed, else
   remove it.  Returns 1 on success. */
static int close_output(FILE *out, const char *path, char *tmp, int ok)
{
	int done = 1;
	if (!path)
		return ok;
	if (fclose(out) != 0) {
		error_at(NULL, 0, "cannot write %s", tmp);
		ok = 0;
	}
	if (!ok)
		remove(tmp);
	else if (!install_if_changed(tmp, path)) {
		error_at(NULL, 0, "cannot replace %s", path);
		done = 0;
	}
	free(tmp);
	return ok && done;
}

static int cmd_derive(int argc, char **argv)
{
	const char *outpath = NULL, *files[2] = {NULL, NULL};
	int nfiles = 0, format = -1, failures;
	derivation_t d;
	char *banner, *tmp = NULL;
	FILE *out;
	for (int i = 2; i < argc; i++) {
		if (strcmp(argv[i], "--format") == 0 && i + 1 < argc) {
			const char *f = argv[++i];
			format = !strcmp(f, "markdown") ? DOC_MARKDOWN : !strcmp(f, "latex") ? DOC_LATEX
				 : !strcmp(f, "latex-body") ? DOC_LATEX_BODY : -2;
			if (format == -2)
				return usage_error("--format takes markdown, latex or latex-body");
		} else if (strcmp(argv[i], "-o") == 0 && i + 1 < argc) {
			outpath = argv[++i];
		} else if (argv[i][0] == '-' || nfiles == 2) {
			return usage_error("derive: unknown option or extra file");
		} else {
			files[nfiles++] = argv[i];
		}
	}
	if (format < 0 || nfiles != 2)
		return usage_error("derive needs --format, the data file and the published formulas");
	if (!derive(&d, files[0])) {
		derivation_clear(&d);
		return 1;
	}
	out = open_output(outpath, &tmp);
	if (!out) {
		derivation_clear(&d);
		return 1;
	}
	banner = join_command(argc, argv);
	failures = doc_write(out, &d, (doc_format_t)format, files[1], banner);
	free(banner);
	derivation_clear(&d);
	if (failures)
		error_at(NULL, 0, "%d identities of the derivation failed; run verify", failures);
	return close_output(out, outpath, tmp, failures == 0 && error_count() == 0) ? 0 : 1;
}

static int cmd_expr(int argc, char **argv)
{
	const char *matrix = NULL, *entry = NULL, *format = "text", *data = NULL;
	style_t style = STYLE_ACCURATE;
	int prec = PREC_DOUBLE, i = 0, j = 0, index;
	const fn_spec_t *fn;
	derivation_t d;
	fn_ctx_t c;
	for (int k = 2; k < argc; k++) {
		if (k + 1 < argc && strcmp(argv[k], "--matrix") == 0)
			matrix = argv[++k];
		else if (k + 1 < argc && strcmp(argv[k], "--entry") == 0)
			entry = argv[++k];
		else if (k + 1 < argc && strcmp(argv[k], "--format") == 0)
			format = argv[++k];
		else if (k + 1 < argc && strcmp(argv[k], "--style") == 0) {
			const char *s = argv[++k];
			if (strcmp(s, "accurate") && strcmp(s, "paper"))
				return usage_error("--style takes accurate or paper");
			style = strcmp(s, "paper") == 0 ? STYLE_PAPER : STYLE_ACCURATE;
		} else if (k + 1 < argc && strcmp(argv[k], "--type") == 0) {
			prec = prec_lookup(argv[++k]);
			if (prec < 0)
				return usage_error("--type takes double, float or long-double");
		} else if (argv[k][0] != '-' && !data)
			data = argv[k];
		else
			return usage_error("expr: unknown option");
	}
	if (!matrix || !entry || !data)
		return usage_error("expr needs --matrix, --entry and the data file");
	if (strcmp(format, "c") && strcmp(format, "latex") && strcmp(format, "text"))
		return usage_error("--format takes c, latex or text");
	fn = fn_by_anchor(matrix);
	if (!fn)
		return usage_error("expr: unknown --matrix");
	if (sscanf(entry, "%d,%d", &i, &j) < 1)
		return usage_error("--entry takes I,J for a matrix or I for a point");
	if (!fn->both_styles)
		style = STYLE_ACCURATE;
	if (!derive(&d, data)) {
		derivation_clear(&d);
		return 1;
	}
	fn_build(&c, &d, fn, style, (prec_id)prec);
	index = c.cols ? (i - 1) * c.cols + (j - 1) : i - 1;
	if (i < 1 || (c.cols ? (j < 1 || i > c.rows || j > c.cols) : (j != 0 || i > 3))) {
		fn_release(&c);
		derivation_clear(&d);
		return usage_error("--entry is outside the matrix");
	}
	if (!fn_prove(&c, NULL)) {
		error_at(NULL, 0, "%s: not proved", c.name);
		fn_release(&c);
		derivation_clear(&d);
		return 1;
	}
	if (strcmp(format, "c") == 0) {
		char lhs[32], *l = lhs;
		if (c.cols)
			snprintf(lhs, sizeof lhs, "m[%d][%d]", i - 1, j - 1);
		else
			snprintf(lhs, sizeof lhs, "p[%d]", i - 1);
		tree_print(stdout, &c.t, &c.root[index], &l, 1, "",
			   strcmp(prec_eval((prec_id)prec, style), prec_type((prec_id)prec)) ? prec_type((prec_id)prec) : NULL);
	} else {
		fmt_t f = strcmp(format, "latex") == 0 ? FMT_LATEX : FMT_TEXT;
		symbol_fn sym = display_symbol;
		int deps[64], n = display_named_deps(&c.t, &c.root[index], 1, deps, 64);
		for (int k = 0; k < n; k++) {
			text_t b;
			if (deps[k] == c.root[index])
				continue;
			text_init(&b);
			display_node(&b, &c.t, deps[k], f, sym);
			printf("%s = %s\n", sym(c.t.n[deps[k]].name, f), b.s);
			text_clear(&b);
		}
		{
			text_t b;
			text_init(&b);
			display_node(&b, &c.t, c.root[index], f, sym);
			if (c.cols)
				printf(f == FMT_LATEX ? "m_{%d%d} = %s\n" : "m%d%d = %s\n", i, j, b.s);
			else
				printf("%c' = %s\n", "xyz"[i - 1], b.s);
			text_clear(&b);
		}
	}
	fn_release(&c);
	derivation_clear(&d);
	return 0;
}

static int cmd_c(int argc, char **argv)
{
	const char *outpath = NULL, *data = NULL;
	int prec = PREC_DOUBLE, failures;
	derivation_t d;
	char *banner, *tmp = NULL;
	FILE *out;
	for (int i = 2; i < argc; i++) {
		if (strcmp(argv[i], "--type") == 0 && i + 1 < argc) {
			prec = prec_lookup(argv[++i]);
			if (prec < 0)
				return usage_error("--type takes double, float or long-double");
		} else if (strcmp(argv[i], "-o") == 0 && i + 1 < argc) {
			outpath = argv[++i];
		} else if (argv[i][0] == '-') {
			return usage_error("unknown option");
		} else if (!data) {
			data = argv[i];
		} else {
			return usage_error("more than one data file");
		}
	}
	if (!data)
		return usage_error("no data file");
	if (!derive(&d, data)) {
		derivation_clear(&d);
		return 1;
	}
	{
		proof_log_t quiet = {NULL, 0, 0};
		prove_inverses(&quiet, &d);
		if (quiet.failed)
			fprintf(stderr, "axisrot-gen: warning: the data file's inverses do not hold; "
				"emitting its product all the same ('verify' fails)\n");
	}
	out = open_output(outpath, &tmp);
	if (!out) {
		derivation_clear(&d);
		return 1;
	}
	banner = join_command(argc, argv);
	failures = emit_c(out, &d, (prec_id)prec, banner, NULL);
	free(banner);
	derivation_clear(&d);
	return close_output(out, outpath, tmp, failures == 0) ? 0 : 1;
}

static int cmd_verify(int argc, char **argv)
{
	derivation_t d;
	proof_log_t log = {stdout, 0, 0};
	FILE *sink;
	if (argc != 4)
		return usage_error("verify takes the data file and the published formulas");
	if (!derive(&d, argv[2])) {
		derivation_clear(&d);
		return 1;
	}
	sink = fopen("/dev/null", "w");
	if (!sink)
		fatal("cannot open /dev/null");
	prove_inverses(&log, &d);
	prove_properties(&log, &d);
	if (!prove_published(&log, &d, argv[3]))
		log.failed++;
	for (int p = 0; p < NPRECS; p++)
		emit_c(sink, &d, p, "axisrot-gen verify", &log);
	fclose(sink);
	derivation_clear(&d);
	if (error_count())
		log.failed++;
	printf("verify: %d identities proved, %d not\n", log.proved, log.failed);
	return log.failed ? 1 : 0;
}

int main(int argc, char **argv)
{
	if (argc < 2)
		return usage_error(NULL);
	if (strcmp(argv[1], "--help") == 0) {
		fputs(usage, stdout);
		return 0;
	}
	if (strcmp(argv[1], "c") == 0)
		return cmd_c(argc, argv);
	if (strcmp(argv[1], "verify") == 0)
		return cmd_verify(argc, argv);
	if (strcmp(argv[1], "derive") == 0)
		return cmd_derive(argc, argv);
	if (strcmp(argv[1], "expr") == 0)
		return cmd_expr(argc, argv);
	return usage_error("unknown command");
}
