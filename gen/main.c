/* axisrot-gen -- derive the article's rotations and emit, prove and
   document them */
#include <ctype.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "derive.h"
#include "display.h"
#include "doc.h"
#include "emit.h"
#include "listing.h"
#include "prove.h"
#include "util.h"

static const char usage[] =
	"usage: axisrot-gen c [OPTIONS] [-o FILE] DATA\n"
	"       axisrot-gen verify DATA PUBLISHED [OPTIONS]\n"
	"       axisrot-gen derive --format markdown|latex|latex-body [-o FILE] DATA PUBLISHED\n"
	"       axisrot-gen expr --matrix NAME --entry I[,J] [--format c|latex|text]\n"
	"                        [--style accurate|paper] [--type TYPE] DATA\n"
	"       axisrot-gen header [-o FILE] TEMPLATE\n"
	"       axisrot-gen catalog --format c|markdown [-o FILE]\n"
	"       axisrot-gen --help\n"
	"\n"
	"DATA is the article's step matrices (gen/murray.txt).\n"
	"  c       emit C, proving every expression equal to the product of the step\n"
	"          matrices; with -o, write FILE atomically, only if it changes.\n"
	"          OPTIONS (also for verify, which then proves what c would emit):\n"
	"    --type double|float|long-double   (repeat, or a comma list; default double)\n"
	"    --style accurate|paper     (repeat for both; default accurate)\n"
	"    --form general|unit        the line and axis functions of that form only\n"
	"    --only NAME,...            just these functions (see NAME below), or a\n"
	"                               product of DATA that the catalog does not have\n"
	"    --prefix NAME              of the names (default axisrot_); status codes\n"
	"                               and helpers take it too (NAME_OK, ...)\n"
	"    --layout row-major|column-major   storage of m (column-major: m[j][i])\n"
	"    --vectors column|row       M v as in the article, or v M (the transpose)\n"
	"    --header-only              one .h of static inline functions, C99 and C++\n"
	"    --fma                      explicit fma() in the accurate style\n"
	"    --plain                    the accurate style without double-word arithmetic\n"
	"    --qualifier STRING         before each function, e.g. '__host__ __device__'\n"
	"    --library                  the library's own file (src/gen-*.c)\n"
	"  verify  prove, exactly, one line each: the article's inverses; that its\n"
	"          rotations are rotations (R R^T = I, det R = 1, M(theta) M(-theta) = I,\n"
	"          the line fixed, T_z T_xz <u,v,w> = (0,0,sqrt L)); the published\n"
	"          formulas PUBLISHED (gen/published.txt) against the derivation; and\n"
	"          every emitted expression, all precisions and styles\n"
	"  derive  write the whole derivation, in the order of the article, as\n"
	"          Markdown, a standalone LaTeX document, or a LaTeX body to \\input\n"
	"  expr    print one entry of a matrix or point function as the code computes\n"
	"          it, with the symbols it uses; a point's entry is one number (1 to 3)\n"
	"  header  the library's header: TEMPLATE (src/axisrot.h.in) with each\n"
	"          '@functions STYLE GROUP@' line replaced by the declarations\n"
	"  catalog the catalog of functions as the X-macro table of the tests, the\n"
	"          audit and the benchmark (c), or as the docs' table (markdown)\n"
	"\n"
	"NAME, of --only and --matrix, is one of the library's functions:\n";

/* The usage, with the catalog's names. */
static void print_usage(FILE *out)
{
	fputs(usage, out);
	fn_print_names_wrapped(out, "  ", 79);
}

static int usage_error(const char *msg)
{
	if (msg)
		fprintf(stderr, "axisrot-gen: %s\n", msg);
	print_usage(stderr);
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

/* The command line for the banner, each argument that needs it in single
   quotes, so that it can be run again as it stands. */
static char *join_command(int argc, char **argv)
{
	size_t n = strlen("axisrot-gen") + 1;
	char *s;
	for (int i = 1; i < argc; i++)
		n += strlen(argv[i]) + 3;
	s = xmalloc(n);
	strcpy(s, "axisrot-gen");
	for (int i = 1; i < argc; i++) {
		int quote = argv[i][0] == 0 || strpbrk(argv[i], " \t\"'$`\\*?") != NULL;
		strcat(s, quote ? " '" : " ");
		strcat(s, argv[i]);
		if (quote)
			strcat(s, "'");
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
	const prec_t *prec = &precs[PREC_DOUBLE];
	int i = 0, j = 0, index;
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
			prec = prec_by_option(argv[++k]);
			if (!prec)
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
	fn = fn_by_name(matrix);
	if (!fn) {
		fprintf(stderr, "axisrot-gen: expr: no function named '%s'; the functions are ", matrix);
		fn_print_names(stderr, ", ");
		fputc('\n', stderr);
		return usage_error(NULL);
	}
	if (sscanf(entry, "%d,%d", &i, &j) < 1)
		return usage_error("--entry takes I,J for a matrix or I for a point");
	if (!(fn->styles & STYLE_BIT(style)))
		style = STYLE_ACCURATE;
	if (!derive(&d, data)) {
		derivation_clear(&d);
		return 1;
	}
	fn_build(&c, &d, fn, style, (prec_id)(prec - precs), NULL);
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
		const prec_t *eval = prec_eval((prec_id)(prec - precs), style);
		print_ctx_t pr;
		print_ctx_init(&pr, &c.t, eval);
		if (eval != prec)
			pr.cast = eval->type;
		if (c.cols)
			snprintf(lhs, sizeof lhs, "m[%d][%d]", i - 1, j - 1);
		else
			snprintf(lhs, sizeof lhs, "p[%d]", i - 1);
		tree_print(stdout, &pr, &c.root[index], &l, 1, "", eval != prec ? prec->type : NULL);
		print_ctx_clear(&pr);
	} else {
		fmt_t f = strcmp(format, "latex") == 0 ? FMT_LATEX : FMT_TEXT;
		symbol_fn sym = display_symbol;
		int n, *deps = display_named_deps(&c.t, &c.root[index], 1, &n);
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
		free(deps);
	}
	fn_release(&c);
	derivation_clear(&d);
	return 0;
}

static int is_identifier(const char *s)
{
	if (!*s || isdigit((unsigned char)*s))
		return 0;
	for (; *s; s++)
		if (!isalnum((unsigned char)*s) && *s != '_')
			return 0;
	return 1;
}

/* The copies of the --only lists (argv stays whole for the banner), and
   the array of names: kept to exit, and freed then. */
static char **only_lists;
static int nonly_lists;
static const char **only_names;

static void free_only_lists(void)
{
	while (nonly_lists > 0)
		free(only_lists[--nonly_lists]);
	free(only_lists);
	free((void *)only_names);
}

/* Split a comma list into o->only. */
static void add_only(emit_opts_t *o, const char *arg)
{
	char *list;
	if (nonly_lists == 0)
		atexit(free_only_lists);
	only_lists = xrealloc(only_lists, (size_t)(nonly_lists + 1) * sizeof *only_lists);
	list = only_lists[nonly_lists++] = xstrdup(arg);
	for (char *p = strtok(list, ","); p; p = strtok(NULL, ",")) {
		only_names = xrealloc((void *)only_names, (size_t)(o->nonly + 1) * sizeof *only_names);
		only_names[o->nonly++] = p;
	}
	o->only = only_names;
}

/* Every name of --only is a function: the catalog's, or a product of the
   data file's own.  Returns 0 after a usage error naming the valid ones. */
static int check_only(const emit_opts_t *o, derivation_t *d)
{
	fn_spec_t *user = NULL;
	int nuser = 0, ok = 1;
	if (!fn_user_products(d, &user, &nuser))
		return 0;
	for (int k = 0; k < o->nonly && ok; k++) {
		int found = fn_by_name(o->only[k]) != NULL;
		for (int i = 0; i < nuser; i++)
			found |= strcmp(user[i].name, o->only[k]) == 0;
		if (!found) {
			fprintf(stderr, "axisrot-gen: --only: no function named '%s'; the functions are ", o->only[k]);
			fn_print_names(stderr, ", ");
			for (int i = 0; i < nuser; i++)
				fprintf(stderr, ", %s", user[i].name);
			fputc('\n', stderr);
			ok = 0;
		}
	}
	fn_user_products_free(user, nuser);
	if (!ok)
		usage_error(NULL);
	return ok;
}

/* The options of `c` (and of `verify`, which proves what `c` would emit):
   the rest of argv from index `from`.  Files go to files[], at most max.
   Returns 0 after a usage error (reported). */
static int parse_c_options(int argc, char **argv, int from, emit_opts_t *o, const char **outpath,
			   const char **files, int max, int *nfiles, int *customized)
{
	int library = 0, types = 0, styles = 0, user = 0;
	emit_opts_user(o);
	*nfiles = 0;
	for (int i = from; i < argc; i++) {
		const char *a = argv[i], *v = i + 1 < argc ? argv[i + 1] : NULL;
		if (strcmp(a, "--library") == 0) {
			library = 1;
		} else if (strcmp(a, "--header-only") == 0) {
			o->header_only = user = 1;
		} else if (strcmp(a, "--fma") == 0) {
			o->fma = user = 1;
		} else if (strcmp(a, "--plain") == 0) {
			o->plain = user = 1;
		} else if (!v && a[0] == '-') {
			usage_error("an option needs a value");
			return 0;
		} else if (strcmp(a, "--type") == 0) {
			char *buf = xstrdup(argv[++i]);
			for (char *p = strtok(buf, ","); p; p = strtok(NULL, ",")) {
				const prec_t *p_ = prec_by_option(p);
				if (!p_) {
					free(buf);
					usage_error("--type takes double, float or long-double");
					return 0;
				}
				types |= 1 << (p_ - precs);
			}
			free(buf);
		} else if (strcmp(a, "--style") == 0) {
			i++;
			if (strcmp(v, "accurate") && strcmp(v, "paper")) {
				usage_error("--style takes accurate or paper");
				return 0;
			}
			styles |= STYLE_BIT(strcmp(v, "paper") == 0 ? STYLE_PAPER : STYLE_ACCURATE);
		} else if (strcmp(a, "--form") == 0) {
			i++;
			if (strcmp(v, "general") && strcmp(v, "unit")) {
				usage_error("--form takes general or unit");
				return 0;
			}
			o->forms |= strcmp(v, "unit") == 0 ? 2 : 1;
			user = 1;
		} else if (strcmp(a, "--prefix") == 0) {
			o->prefix = argv[++i];
			if (!is_identifier(o->prefix)) {
				usage_error("--prefix takes a C identifier");
				return 0;
			}
			user = 1;
		} else if (strcmp(a, "--only") == 0) {
			add_only(o, argv[++i]);
			user = 1;
		} else if (strcmp(a, "--layout") == 0) {
			i++;
			if (strcmp(v, "row-major") && strcmp(v, "column-major")) {
				usage_error("--layout takes row-major or column-major");
				return 0;
			}
			o->column_major = strcmp(v, "column-major") == 0;
			user = 1;
		} else if (strcmp(a, "--vectors") == 0) {
			i++;
			if (strcmp(v, "column") && strcmp(v, "row")) {
				usage_error("--vectors takes column or row");
				return 0;
			}
			o->row_vectors = strcmp(v, "row") == 0;
			user = 1;
		} else if (strcmp(a, "--qualifier") == 0) {
			o->qualifier = argv[++i];
			user = 1;
		} else if (strcmp(a, "-o") == 0 && outpath) {
			*outpath = argv[++i];
		} else if (a[0] == '-') {
			usage_error("unknown option");
			return 0;
		} else if (*nfiles < max) {
			files[(*nfiles)++] = a;
		} else {
			usage_error("too many files");
			return 0;
		}
	}
	if (library && user) {
		usage_error("--library takes only --type: the library's conventions are fixed");
		return 0;
	}
	if (library) {
		emit_opts_library(o);
		o->styles = styles ? styles : o->styles;
	} else if (styles) {
		o->styles = styles;
	}
	if (types)
		o->types = types;
	if (customized)
		*customized = library || user || types || styles;
	return 1;
}

static int cmd_c(int argc, char **argv)
{
	const char *outpath = NULL, *files[1];
	int nfiles, failures;
	emit_opts_t o;
	derivation_t d;
	char *banner, *tmp = NULL;
	FILE *out;
	if (!parse_c_options(argc, argv, 2, &o, &outpath, files, 1, &nfiles, NULL))
		return 2;
	if (nfiles != 1)
		return usage_error("no data file");
	if (!derive(&d, files[0])) {
		derivation_clear(&d);
		return 1;
	}
	if (!check_only(&o, &d)) {
		derivation_clear(&d);
		return error_count() ? 1 : 2;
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
	failures = emit_c(out, &d, &o, banner, NULL);
	free(banner);
	derivation_clear(&d);
	return close_output(out, outpath, tmp, failures == 0) ? 0 : 1;
}

static int cmd_verify(int argc, char **argv)
{
	derivation_t d;
	proof_log_t log = {stdout, 0, 0};
	const char *files[2];
	int nfiles, customized;
	emit_opts_t o;
	FILE *sink;
	if (!parse_c_options(argc, argv, 2, &o, NULL, files, 2, &nfiles, &customized))
		return 2;
	if (nfiles != 2)
		return usage_error("verify takes the data file and the published formulas");
	if (!derive(&d, files[0])) {
		derivation_clear(&d);
		return 1;
	}
	if (!check_only(&o, &d)) {
		derivation_clear(&d);
		return error_count() ? 1 : 2;
	}
	sink = fopen("/dev/null", "w");
	if (!sink)
		fatal("cannot open /dev/null");
	prove_inverses(&log, &d);
	prove_properties(&log, &d);
	if (!prove_published(&log, &d, files[1]))
		log.failed++;
	if (customized) {
		/* what `c` with these options emits */
		emit_c(sink, &d, &o, "axisrot-gen verify", &log);
	} else {
		/* the library, every precision */
		emit_opts_library(&o);
		for (int p = 0; p < NPRECS; p++) {
			o.types = 1 << p;
			emit_c(sink, &d, &o, "axisrot-gen verify", &log);
		}
	}
	fclose(sink);
	derivation_clear(&d);
	if (error_count())
		log.failed++;
	printf("verify: %d identities proved, %d not\n", log.proved, log.failed);
	return log.failed ? 1 : 0;
}

static int cmd_header(int argc, char **argv)
{
	const char *outpath = NULL, *template_file = NULL;
	char *banner, *tmp = NULL;
	FILE *out;
	int ok;
	for (int i = 2; i < argc; i++) {
		if (strcmp(argv[i], "-o") == 0 && i + 1 < argc)
			outpath = argv[++i];
		else if (argv[i][0] == '-' || template_file)
			return usage_error("header: unknown option or extra file");
		else
			template_file = argv[i];
	}
	if (!template_file)
		return usage_error("header needs the template (src/axisrot.h.in)");
	out = open_output(outpath, &tmp);
	if (!out)
		return 1;
	banner = join_command(argc, argv);
	ok = listing_header(out, template_file, banner);
	free(banner);
	return close_output(out, outpath, tmp, ok) ? 0 : 1;
}

static int cmd_catalog(int argc, char **argv)
{
	const char *outpath = NULL, *format = NULL;
	char *banner, *tmp = NULL;
	FILE *out;
	for (int i = 2; i < argc; i++) {
		if (strcmp(argv[i], "-o") == 0 && i + 1 < argc)
			outpath = argv[++i];
		else if (strcmp(argv[i], "--format") == 0 && i + 1 < argc)
			format = argv[++i];
		else
			return usage_error("catalog: unknown option");
	}
	if (!format || (strcmp(format, "c") && strcmp(format, "markdown")))
		return usage_error("catalog needs --format c or markdown");
	out = open_output(outpath, &tmp);
	if (!out)
		return 1;
	banner = join_command(argc, argv);
	if (strcmp(format, "c") == 0)
		listing_table(out, banner);
	else
		listing_markdown(out, banner);
	free(banner);
	return close_output(out, outpath, tmp, 1) ? 0 : 1;
}

int main(int argc, char **argv)
{
	if (argc < 2)
		return usage_error(NULL);
	if (strcmp(argv[1], "--help") == 0) {
		print_usage(stdout);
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
	if (strcmp(argv[1], "header") == 0)
		return cmd_header(argc, argv);
	if (strcmp(argv[1], "catalog") == 0)
		return cmd_catalog(argc, argv);
	return usage_error("unknown command");
}
