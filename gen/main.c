/* SPDX-License-Identifier: MIT */
/* axisrot-gen -- derive the article's rotations and emit, prove and
   document them */
#define _POSIX_C_SOURCE 200809L   /* readlink */
#include <ctype.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "bound-table.h"
#include "fpcore.h"
#include "gappa-table.h"
#include "derive.h"
#include "display.h"
#include "doc.h"
#include "emit.h"
#include "listing.h"
#include "output.h"
#include "prove.h"
#include "util.h"
#include "version.h"

static const char summary[] =
	"usage: axisrot-gen c [OPTIONS] [-o FILE] DATA\n"
	"       axisrot-gen verify [OPTIONS] DATA PUBLISHED\n"
	"       axisrot-gen derive --format markdown|latex|latex-body [-o FILE] DATA PUBLISHED\n"
	"       axisrot-gen expr --matrix NAME --entry I[,J] [--format c|latex|text]\n"
	"                        [--style accurate|paper|fast] [--type TYPE] DATA\n"
	"       axisrot-gen header [--bounds FILE --certified FILE] [-o FILE] TEMPLATE\n"
	"       axisrot-gen catalog --format c|markdown [-o FILE]\n"
	"       axisrot-gen bounds [--format text|tsv|markdown] [--check FILE] [OPTIONS] DATA\n"
	"       axisrot-gen gappa -o DIR [--certified FILE] [--split N] [--derivative-types TYPE,...]\n"
	"                         [OPTIONS] DATA\n"
	"       axisrot-gen fpcore [-o FILE] [OPTIONS] DATA\n"
	"       axisrot-gen --help | --version | COMMAND --help\n"
	"\n"
	"DATA is the article's step matrices (gen/murray.txt), PUBLISHED the\n"
	"author's formulas (gen/published.txt); installed, both default to\n"
	"PREFIX/share/axisrot/, beside PREFIX/bin/axisrot-gen.\n";

static const char help_c[] =
	"  c       emit C, proving every expression equal to the product of the step\n"
	"          matrices and the printed C equal to what was proved; nothing is\n"
	"          written if a proof fails.  With -o, FILE is written whole, only if\n"
	"          it changes, through a symbolic link, keeping its mode.\n"
	"          OPTIONS (also for verify, which then proves what c would emit):\n"
	"    --type double|float|long-double   (repeat, or a comma list; default double)\n"
	"    --style accurate|paper|fast   (repeat for more than one, the others then\n"
	"                               named PREFIX_paper_NAME, PREFIX_fast_NAME;\n"
	"                               default accurate; fast: the accurate style's\n"
	"                               rewrites in plain arithmetic)\n"
	"    --form general|unit        the line and axis functions of that form only\n"
	"    --only NAME,...            just these functions (see NAME below), or a\n"
	"                               product of DATA that the catalog does not have\n"
	"    --jacobian NAME,...        PREFIX_NAME_jacobian: the function and its\n"
	"                               derivatives in each of its parameters, in their\n"
	"                               order (a point's J[3][n], a matrix's D[n][r][r];\n"
	"                               radians, general forms; with --only, besides those)\n"
	"    --prefix NAME              of the names (default axisrot_; a C identifier\n"
	"                               of at most 36 characters, not beginning with _);\n"
	"                               status codes and helpers take it too (NAME_OK)\n"
	"    --layout row-major|column-major   storage of m (column-major: m[j][i])\n"
	"    --vectors column|row       M v as in the article, or v M (the transpose)\n"
	"    --header-only              one .h of static inline functions, C99 and C++\n"
	"    --fma                      fma() in the accurate style's plain arithmetic too\n"
	"                               (the fast style in double and float has it)\n"
	"    --no-fma                   no fma(), products and sums apart (for machines\n"
	"                               with no fma instruction, where libm's is slow;\n"
	"                               the results differ in their last bits)\n"
	"    --plain                    the accurate style without double-word arithmetic\n"
	"    --libm-trig                the fast style's sin and cos from libm, not from its\n"
	"                               own helper (PREFIX_sincos, gen/fast-trig.c)\n"
	"    --qualifier STRING         before each function, e.g. '__host__ __device__'\n"
	"    --unproved                 emit even where a proof fails, marked so\n"
	"    --bounds FILE              state in each function's comment the bound\n"
	"                               FILE (docs/bounds.tsv) proves for its code, where\n"
	"                               FILE's row is this very code's\n"
	"    --certified FILE           and the bound Gappa certifies (docs/gappa.tsv)\n"
	"    --library                  the library's own file (src/gen-*.c)\n";

static const char help_verify[] =
	"  verify  prove, exactly, one line each: the article's inverses; that its\n"
	"          rotations are rotations (R R^T = I, det R = 1, M(theta) M(-theta) = I,\n"
	"          the line fixed, T_z T_xz <u,v,w> = (0,0,sqrt L)); the published\n"
	"          formulas PUBLISHED against the derivation; every emitted expression\n"
	"          and the C printed for it, all precisions and styles of the library,\n"
	"          or what c emits with the OPTIONS given\n";

static const char help_derive[] =
	"  derive  write the whole derivation, in the order of the article, as\n"
	"          Markdown, a standalone LaTeX document, or a LaTeX body to \\input\n";

static const char help_expr[] =
	"  expr    print one entry of a matrix or point function as the code computes\n"
	"          it, with the symbols it uses; a point's entry is one number (1 to 3)\n";

static const char help_header[] =
	"  header  the library's header: TEMPLATE (src/axisrot.h.in) with each\n"
	"          '@functions STYLE GROUP@' line replaced by the declarations, and an\n"
	"          '@bounds@' line by the tables of --bounds FILE (docs/bounds.tsv) and\n"
	"          --certified FILE (docs/gappa.tsv)\n";

static const char help_catalog[] =
	"  catalog the catalog of functions as the X-macro table of the tests, the\n"
	"          audit and the benchmark (c), or as the docs' table (markdown)\n";

static const char help_bounds[] =
	"  bounds  prove a bound on the rounding error of each function of the library\n"
	"          (normwise, in ulps of the problem's scale, over every input of its\n"
	"          contract), from the expression graph of its code; one row each\n"
	"          (docs/bounds.md says what the bounds rest on).  With --check FILE,\n"
	"          compare FILE, a tsv table, with the code instead: a row whose\n"
	"          function's code changed is stale.  OPTIONS:\n"
	"    --type TYPE,...            double, float, long-double (default every one)\n"
	"    --style STYLE,...          paper, fast, accurate (default every one)\n"
	"    --only NAME,...            just these functions\n"
	"    --libm-ulps F,D,L          sin and cos within F, D, L ulps in float,\n"
	"                               double, long double (default 1,1,2: glibc's\n"
	"                               on x86-64)\n"
	"    --hypot-ulps F,D,L         hypot within F, D, L ulps (default 1,1,1:\n"
	"                               glibc's; float's T_xz and T_z call double's)\n"
	"    --boxes N                  the branch and bound's budget (default 3000;\n"
	"                               30 N where no output depends on a position;\n"
	"                               fewer where the boxes would cost too much,\n"
	"                               as a Jacobian's would)\n"
	"    --unit-tolerance D         the unit forms' directions: |u^2+v^2+w^2 - 1|\n"
	"                               at most D, in (0, 2^-8] (default 2^-20)\n"
	"    --markdown FILE            the table as markdown into FILE too\n"
	"    --certified FILE           the bounds Gappa certifies (docs/gappa.tsv,\n"
	"                               make gappa-bounds): a column of the markdown\n"
	"    --table FILE               print FILE's rows (a tsv table, docs/bounds.tsv)\n"
	"                               instead of computing them: docs/bounds.md\n"
	"    -o FILE                    the table into FILE (written only if it changes)\n";

static const char help_gappa[] =
	"  gappa   write a Gappa script for each function that bounds has (and each\n"
	"          face of its direction's domain), DIR/NAME-TYPE-STYLE[-FACE].g: its\n"
	"          code rounded beside the same in exact arithmetic, the hypotheses,\n"
	"          and the goal that every output is within the bound of its exact\n"
	"          value (docs/bounds.md, \"Gappa certificates\").  OPTIONS: --type,\n"
	"          --style, --only, --libm-ulps and --hypot-ulps as for bounds, and\n"
	"    --certified FILE           the bound each script states: FILE's rows,\n"
	"                               \"function type style ulps\" (docs/gappa.tsv);\n"
	"                               without it, each goal asks Gappa for its own\n"
	"    --split N                  each direction component in N pieces (the\n"
	"                               largest in N/2; default 8)\n"
	"    --derivative-types TYPE,...  the derivatives' scripts (dM/dtheta, the\n"
	"                               Jacobians) in these of the types only\n"
	"    -o DIR                     the directory the scripts are written in\n";

static const char help_fpcore[] =
	"  fpcore  write each output of each function as an FPCore 2.0 core (the\n"
	"          FPBench format of Herbie, FPTaylor, Daisy): the expression graph its\n"
	"          code is printed from, its type's precision (real for the accurate\n"
	"          style), the contract as :pre.  OPTIONS: --type, --style, --only\n"
	"          as for bounds (default every one), -o FILE\n";

static void print_names(FILE *out)
{
	fputs("\nNAME, of --only and --matrix, is one of the library's functions:\n", out);
	fn_print_names_wrapped(out, "  ", 79);
}

static int full_help(void)
{
	printf("%s\n%s%s%s%s%s%s%s%s%s", summary, help_c, help_verify, help_derive, help_expr, help_header,
	       help_catalog, help_bounds, help_gappa, help_fpcore);
	print_names(stdout);
	return 0;
}

/* The start of CMD's usage line in summary, just after "axisrot-gen ":
   the line whose first word is CMD ("c" is also in "catalog"). */
static const char *usage_line(const char *cmd)
{
	static const char prog[] = "axisrot-gen ";
	size_t n = strlen(cmd);
	for (const char *p = strstr(summary, prog); p; p = strstr(p + 1, prog)) {
		p += sizeof prog - 1;
		if (strncmp(p, cmd, n) == 0 && p[n] == ' ')
			return p;
	}
	return "";   /* not reached: every command has a usage line */
}

/* The length of the usage starting at LINE, with its newline: through the
   lines that continue it (indented past "       axisrot-gen "). */
static size_t usage_length(const char *line)
{
	const char *end = line;
	do {
		end += strcspn(end, "\n");
		if (*end == '\n')
			end++;
	} while (strncmp(end, "                   ", 19) == 0 && end[19] == ' ');
	return (size_t)(end - line);
}

static int command_help(const char *cmd)
{
	static const struct {
		const char *cmd, *text;
		int names;
	} helps[] = {
		{"c", help_c, 1}, {"verify", help_verify, 1}, {"derive", help_derive, 0},
		{"expr", help_expr, 1}, {"header", help_header, 0}, {"catalog", help_catalog, 0},
		{"bounds", help_bounds, 1}, {"gappa", help_gappa, 1},
		{"fpcore", help_fpcore, 1},
	};
	for (size_t i = 0; i < sizeof helps / sizeof helps[0]; i++)
		if (strcmp(helps[i].cmd, cmd) == 0) {
			/* the command's usage line, and the lines that continue it,
			   then its text */
			const char *line = usage_line(cmd);
			printf("usage: axisrot-gen %.*s\n%s", (int)usage_length(line), line, helps[i].text);
			if (strcmp(cmd, "verify") == 0)
				fputs("          OPTIONS: those of c (axisrot-gen c --help)\n", stdout);
			if (helps[i].names)
				print_names(stdout);
			return 0;
		}
	return 2;
}

/* A usage error: one line, and where to read more.  Returns 2. */
static int usage_error(const char *cmd, const char *fmt, ...) __attribute__((format(printf, 2, 3)));

static int usage_error(const char *cmd, const char *fmt, ...)
{
	va_list ap;
	fprintf(stderr, "axisrot-gen: %s%s", cmd ? cmd : "", cmd ? ": " : "");
	va_start(ap, fmt);
	vfprintf(stderr, fmt, ap);
	va_end(ap);
	fprintf(stderr, "\nTry 'axisrot-gen %s%s--help' for more information.\n", cmd ? cmd : "", cmd ? " " : "");
	return 2;
}

/* The value of option argv[*i], or NULL after a usage error. */
static const char *value_of(int argc, char **argv, int *i, const char *cmd)
{
	if (*i + 1 >= argc) {
		usage_error(cmd, "option %s needs a value", argv[*i]);
		return NULL;
	}
	return argv[++*i];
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

/* An argument that is no option: a file.  "-" is refused (nothing is read
   from standard input). */
static int is_file_arg(const char *a)
{
	return a[0] != '-';
}

static int help_asked(const char *a)
{
	return strcmp(a, "--help") == 0 || strcmp(a, "-h") == 0;
}

static int article_holds(derivation_t *d);

/* The data installed with the program, PREFIX/share/axisrot/NAME beside
   PREFIX/bin/axisrot-gen (found from /proc/self/exe, so that any prefix
   works), or NULL: the default where the command line names no file. */
static const char *installed_data(const char *name)
{
	static char paths[2][4200];
	static int next;
	char exe[4096], *slash, *path;
	ssize_t n = readlink("/proc/self/exe", exe, sizeof exe - 1);
	if (n <= 0)
		return NULL;
	exe[n] = 0;
	slash = strrchr(exe, '/');
	if (!slash)
		return NULL;
	*slash = 0;
	path = paths[next++ & 1];
	snprintf(path, sizeof paths[0], "%s/../share/axisrot/%s", exe, name);
	return access(path, R_OK) == 0 ? path : NULL;
}

/* files[] given nfiles of want: the missing ones from the installed data
   (murray.txt, then published.txt); 1 if all are there then. */
static int default_files(const char **files, int *nfiles, int want)
{
	static const char *const names[2] = {"murray.txt", "published.txt"};
	for (int k = *nfiles; k < want; k++) {
		if (!(files[k] = installed_data(names[k])))
			return 0;
		(*nfiles)++;
	}
	return 1;
}

static int cmd_derive(int argc, char **argv)
{
	const char *outpath = NULL, *files[2] = {NULL, NULL};
	int nfiles = 0, format = -1, failures;
	derivation_t d;
	output_t o;
	char *banner;
	FILE *out;
	for (int i = 2; i < argc; i++) {
		if (help_asked(argv[i])) {
			return command_help("derive");
		} else if (strcmp(argv[i], "--format") == 0) {
			const char *f = value_of(argc, argv, &i, "derive");
			if (!f)
				return 2;
			format = !strcmp(f, "markdown") ? DOC_MARKDOWN : !strcmp(f, "latex") ? DOC_LATEX
				 : !strcmp(f, "latex-body") ? DOC_LATEX_BODY : -2;
			if (format == -2)
				return usage_error("derive", "--format takes markdown, latex or latex-body, not '%s'", f);
		} else if (strcmp(argv[i], "-o") == 0) {
			if (!(outpath = value_of(argc, argv, &i, "derive")))
				return 2;
		} else if (!is_file_arg(argv[i])) {
			return usage_error("derive", "unknown option '%s'", argv[i]);
		} else if (nfiles == 2) {
			return usage_error("derive", "one file too many: '%s'", argv[i]);
		} else {
			files[nfiles++] = argv[i];
		}
	}
	if (format < 0)
		return usage_error("derive", "--format is needed");
	if (nfiles < 2 && !default_files(files, &nfiles, 2))
		return usage_error("derive", "the data file and the published formulas are needed");
	if (nfiles != 2)
		return usage_error("derive", "the data file and the published formulas are needed");
	if (!derive(&d, files[0]) || !article_holds(&d)) {
		derivation_clear(&d);
		return 1;
	}
	out = output_open(&o, outpath);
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
	return output_close(&o, failures == 0 && error_count() == 0) ? 0 : 1;
}

/* "I,J" or "I": exactly, with nothing after. */
static int parse_entry(const char *s, int *i, int *j)
{
	char *end;
	long a = strtol(s, &end, 10), b = 0;
	if (end == s || a < 1 || a > 4)
		return 0;
	if (*end == ',') {
		const char *t = end + 1;
		b = strtol(t, &end, 10);
		if (end == t || b < 1 || b > 4)
			return 0;
	}
	if (*end)
		return 0;
	*i = (int)a;
	*j = (int)b;
	return 1;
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
		const char *a = argv[k], **slot = NULL;
		if (help_asked(a))
			return command_help("expr");
		if (strcmp(a, "--matrix") == 0)
			slot = &matrix;
		else if (strcmp(a, "--entry") == 0)
			slot = &entry;
		else if (strcmp(a, "--format") == 0)
			slot = &format;
		if (slot) {
			if (!(*slot = value_of(argc, argv, &k, "expr")))
				return 2;
		} else if (strcmp(a, "--style") == 0) {
			const char *s = value_of(argc, argv, &k, "expr");
			if (!s)
				return 2;
			if (style_by_name(s) < 0)
				return usage_error("expr", "--style takes accurate, paper or fast, not '%s'", s);
			style = (style_t)style_by_name(s);
		} else if (strcmp(a, "--type") == 0) {
			const char *t = value_of(argc, argv, &k, "expr");
			if (!t)
				return 2;
			if (!(prec = prec_by_option(t)))
				return usage_error("expr", "--type takes double, float or long-double, not '%s'", t);
		} else if (!is_file_arg(a)) {
			return usage_error("expr", "unknown option '%s'", a);
		} else if (data) {
			return usage_error("expr", "one file too many: '%s'", a);
		} else {
			data = a;
		}
	}
	if (!data)
		data = installed_data("murray.txt");
	if (!matrix || !entry || !data)
		return usage_error("expr", "--matrix, --entry and the data file are needed");
	if (strcmp(format, "c") && strcmp(format, "latex") && strcmp(format, "text"))
		return usage_error("expr", "--format takes c, latex or text, not '%s'", format);
	fn = fn_by_name(matrix);
	if (!fn) {
		fprintf(stderr, "axisrot-gen: expr: no function named '%s'; the functions are ", matrix);
		fn_print_names(stderr, ", ");
		fputs("\nTry 'axisrot-gen expr --help' for more information.\n", stderr);
		return 2;
	}
	if (!parse_entry(entry, &i, &j))
		return usage_error("expr", "--entry takes I,J for a matrix or I for a point (1 to 4), not '%s'", entry);
	if (!(fn->styles & STYLE_BIT(style)))
		return usage_error("expr", "%s has no %s style", fn->name, style_name(style));
	if (!derive(&d, data) || !article_holds(&d)) {
		derivation_clear(&d);
		return 1;
	}
	fn_build(&c, &d, fn, style, (prec_id)(prec - precs), NULL);
	index = c.cols ? (i - 1) * c.cols + (j - 1) : i - 1;
	if (c.cols ? (j < 1 || i > c.rows || j > c.cols) : (j != 0 || i > 3)) {
		fn_release(&c);
		derivation_clear(&d);
		return usage_error("expr", "--entry %s is outside %s's %s", entry, fn->name,
				   c.cols ? "matrix" : "point (one number, 1 to 3)");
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

/* A prefix the names can begin with: a C identifier, not reserved (no
   leading underscore), short enough that every name it makes stays within
   the 63 significant characters C guarantees. */
static const char *prefix_problem(const char *s)
{
	if (!*s)
		return "is empty";
	if (strlen(s) > 36)
		return "is longer than 36 characters (every name it makes must stay within the 63 significant characters C guarantees)";
	if (s[0] == '_')
		return "begins with an underscore (such names are reserved to the C implementation)";
	if (isdigit((unsigned char)*s))
		return "begins with a digit";
	for (; *s; s++)
		if (!isalnum((unsigned char)*s) && *s != '_')
			return "has a character that is not a letter, a digit or _";
	return NULL;
}

/* The copies of the --only lists (argv stays whole for the banner), and
   the array of names: kept to exit, and freed then. */
static char **only_lists;
static int nonly_lists;
static const char **only_names, **jacobian_names;

static void free_only_lists(void)
{
	while (nonly_lists > 0)
		free(only_lists[--nonly_lists]);
	free(only_lists);
	free((void *)only_names);
	free((void *)jacobian_names);
}

/* Split a comma list into a list of names (o->only or o->jacobian); 0 for
   an empty name. */
static int add_names(const char ***names, int *count, const char *arg);


static int add_only(emit_opts_t *o, const char *arg)
{
	return add_names(&only_names, &o->nonly, arg) && (o->only = only_names, 1);
}

static int add_jacobian(emit_opts_t *o, const char *arg)
{
	return add_names(&jacobian_names, &o->njacobian, arg) && (o->jacobian = jacobian_names, 1);
}

static int add_names(const char ***names, int *count, const char *arg)
{
	char *list, *p;
	if (nonly_lists == 0)
		atexit(free_only_lists);
	only_lists = xrealloc(only_lists, (size_t)(nonly_lists + 1) * sizeof *only_lists);
	list = only_lists[nonly_lists++] = xstrdup(arg);
	for (p = list;; p++) {
		char *comma = strchr(p, ',');
		if (comma)
			*comma = 0;
		if (!*p)
			return 0;
		*names = xrealloc((void *)*names, (size_t)(*count + 1) * sizeof **names);
		(*names)[(*count)++] = p;
		if (!comma)
			break;
		p = comma;
	}
	return 1;
}

/* Every name of --only is a function: the catalog's, or a product of the
   data file's own; and what the options select is not empty.  Returns 0
   after a usage error naming the valid ones. */
static int check_selection(const emit_opts_t *o, derivation_t *d, const char *cmd)
{
	fn_spec_t *user = NULL;
	int nuser = 0, ok = 1, any = 0;
	if (!fn_user_products(d, &user, &nuser))
		return 0;
	for (int k = 0; k < o->nonly && ok; k++) {
		int found = fn_by_name(o->only[k]) != NULL;
		for (int i = 0; i < nuser; i++)
			found |= strcmp(user[i].name, o->only[k]) == 0;
		if (!found) {
			fprintf(stderr, "axisrot-gen: %s: --only: no function named '%s'; the functions are ", cmd,
				o->only[k]);
			fn_print_names(stderr, ", ");
			for (int i = 0; i < nuser; i++)
				fprintf(stderr, ", %s", user[i].name);
			fprintf(stderr, "\nTry 'axisrot-gen %s --help' for more information.\n", cmd);
			ok = 0;
		}
	}
	/* each function named must be selected by the rest of the options */
	for (int k = 0; k < o->nonly && ok; k++) {
		const fn_spec_t *fn = fn_by_name(o->only[k]);
		for (int i = 0; !fn && i < nuser; i++)
			if (strcmp(user[i].name, o->only[k]) == 0)
				fn = &user[i];
		if (!emit_selects(o, fn)) {
			usage_error(cmd, "--only %s and --form %s select nothing: %s is of the %s form", fn->name,
				    o->forms == 2 ? "unit" : "general", fn->name,
				    fn->form == FORM_UNIT ? "unit" : "general");
			ok = 0;
		} else if (!(o->styles & fn->styles)) {
			usage_error(cmd, "%s has no %s style", fn->name,
				    style_name((o->styles & STYLE_BIT(STYLE_PAPER)) ? STYLE_PAPER : STYLE_FAST));
			ok = 0;
		}
	}
	for (int i = 0; i < fn_count && ok; i++)
		any |= emit_selects(o, &fn_catalog[i]) && (o->styles & fn_catalog[i].styles);
	for (int i = 0; i < nuser && ok; i++)
		any |= emit_selects(o, &user[i]) && (o->styles & user[i].styles);
	if (ok && !any) {
		usage_error(cmd, "the options select no function");
		ok = 0;
	}
	fn_user_products_free(user, nuser);
	return ok;
}

/* The options of `c` (and of `verify`, which proves what `c` would emit):
   the rest of argv from index `from`.  Files go to files[], at most max.
   Returns 0 after a usage error (reported). */
static int parse_c_options(int argc, char **argv, const char *cmd, emit_opts_t *o, const char **outpath,
			   const char **files, int max, int *nfiles, int *customized, int *unproved)
{
	int library = 0, types = 0, styles = 0, user = 0;
	emit_opts_user(o);
	*nfiles = 0;
	for (int i = 2; i < argc; i++) {
		const char *a = argv[i], *v;
		if (help_asked(a)) {
			command_help(cmd);
			exit(0);
		} else if (strcmp(a, "--library") == 0) {
			library = 1;
		} else if (strcmp(a, "--header-only") == 0) {
			o->header_only = user = 1;
		} else if (strcmp(a, "--fma") == 0) {
			o->fma = user = 1;
		} else if (strcmp(a, "--no-fma") == 0) {
			o->fma = -1;
			user = 1;
		} else if (strcmp(a, "--plain") == 0) {
			o->plain = user = 1;
		} else if (strcmp(a, "--libm-trig") == 0) {
			o->libm_trig = user = 1;
		} else if (strcmp(a, "--unproved") == 0 && unproved) {
			*unproved = 1;
		} else if (strcmp(a, "--type") == 0) {
			char *buf, *p;
			if (!(v = value_of(argc, argv, &i, cmd)))
				return 0;
			buf = xstrdup(v);
			for (p = buf;; p++) {
				char *comma = strchr(p, ',');
				const prec_t *p_;
				if (comma)
					*comma = 0;
				if (!(p_ = prec_by_option(p))) {
					usage_error(cmd, "--type takes double, float or long-double (or a comma list), not '%s'", p);
					free(buf);
					return 0;
				}
				types |= 1 << (p_ - precs);
				if (!comma)
					break;
				p = comma;
			}
			free(buf);
		} else if (strcmp(a, "--style") == 0) {
			if (!(v = value_of(argc, argv, &i, cmd)))
				return 0;
			if (style_by_name(v) < 0) {
				usage_error(cmd, "--style takes accurate, paper or fast, not '%s'", v);
				return 0;
			}
			styles |= STYLE_BIT(style_by_name(v));
		} else if (strcmp(a, "--form") == 0) {
			if (!(v = value_of(argc, argv, &i, cmd)))
				return 0;
			if (strcmp(v, "general") && strcmp(v, "unit")) {
				usage_error(cmd, "--form takes general or unit, not '%s'", v);
				return 0;
			}
			o->forms |= strcmp(v, "unit") == 0 ? 2 : 1;
			user = 1;
		} else if (strcmp(a, "--prefix") == 0) {
			const char *why;
			if (!(v = value_of(argc, argv, &i, cmd)))
				return 0;
			if ((why = prefix_problem(v))) {
				usage_error(cmd, "--prefix '%s' %s", v, why);
				return 0;
			}
			o->prefix = v;
			user = 1;
		} else if (strcmp(a, "--only") == 0) {
			if (!(v = value_of(argc, argv, &i, cmd)))
				return 0;
			if (!add_only(o, v)) {
				usage_error(cmd, "--only '%s' has an empty name", v);
				return 0;
			}
			user = 1;
		} else if (strcmp(a, "--jacobian") == 0) {
			if (!(v = value_of(argc, argv, &i, cmd)))
				return 0;
			if (!add_jacobian(o, v)) {
				usage_error(cmd, "--jacobian '%s' has an empty name", v);
				return 0;
			}
			user = 1;
		} else if (strcmp(a, "--layout") == 0) {
			if (!(v = value_of(argc, argv, &i, cmd)))
				return 0;
			if (strcmp(v, "row-major") && strcmp(v, "column-major")) {
				usage_error(cmd, "--layout takes row-major or column-major, not '%s'", v);
				return 0;
			}
			o->column_major = strcmp(v, "column-major") == 0;
			user = 1;
		} else if (strcmp(a, "--vectors") == 0) {
			if (!(v = value_of(argc, argv, &i, cmd)))
				return 0;
			if (strcmp(v, "column") && strcmp(v, "row")) {
				usage_error(cmd, "--vectors takes column or row, not '%s'", v);
				return 0;
			}
			o->row_vectors = strcmp(v, "row") == 0;
			user = 1;
		} else if (strcmp(a, "--qualifier") == 0) {
			if (!(v = value_of(argc, argv, &i, cmd)))
				return 0;
			if (strpbrk(v, "\n\r;{}#") || strstr(v, "/*") || strstr(v, "*/")) {
				usage_error(cmd, "--qualifier '%s' is not a list of declaration specifiers", v);
				return 0;
			}
			o->qualifier = v;
			user = 1;
		} else if (strcmp(a, "--bounds") == 0 || strcmp(a, "--certified") == 0) {
			if (!(v = value_of(argc, argv, &i, cmd)))
				return 0;
			if (a[2] == 'b')
				o->bounds = v;
			else
				o->certified = v;
		} else if (strcmp(a, "-o") == 0 && outpath) {
			if (!(*outpath = value_of(argc, argv, &i, cmd)))
				return 0;
		} else if (strcmp(a, "-") == 0) {
			usage_error(cmd, "'-': the data is read from a file, not from standard input");
			return 0;
		} else if (a[0] == '-') {
			usage_error(cmd, "unknown option '%s'", a);
			return 0;
		} else if (*nfiles < max) {
			files[(*nfiles)++] = a;
		} else {
			usage_error(cmd, "one file too many: '%s'", a);
			return 0;
		}
	}
	if (library && user) {
		usage_error(cmd, "--library takes only --type and --style: the library's conventions are fixed");
		return 0;
	}
	if (library) {
		const char *bounds = o->bounds, *certified = o->certified;
		emit_opts_library(o);
		o->styles = styles ? styles : o->styles;
		o->bounds = bounds;
		o->certified = certified;
	} else if (styles) {
		o->styles = styles;
	}
	if (types)
		o->types = types;
	if (o->plain && !(o->styles & STYLE_BIT(STYLE_ACCURATE))) {
		usage_error(cmd, "--plain changes the accurate style only, and --style selects %s",
			    (o->styles & STYLE_BIT(STYLE_FAST)) ? "others" : "the paper style alone");
		return 0;
	}
	if (o->libm_trig && !(o->styles & STYLE_BIT(STYLE_FAST))) {
		usage_error(cmd, "--libm-trig changes the fast style only, and --style does not select it");
		return 0;
	}
	if (o->fma < 0 && !(o->styles & STYLE_BIT(STYLE_FAST))) {
		usage_error(cmd, "--no-fma changes the fast style only, and --style does not select it");
		return 0;
	}
	if (o->fma > 0 && !(o->styles & (STYLE_BIT(STYLE_ACCURATE) | STYLE_BIT(STYLE_FAST)))) {
		usage_error(cmd, "--fma changes the accurate and fast styles only, and --style paper selects the "
			    "paper style alone");
		return 0;
	}
	if (customized)
		*customized = library || user || types || styles;
	return 1;
}

/* The article's identities the output rests on (its inverses and the
   rotations' properties): 1 if they hold; else the first that fails is
   reported at its line of the data file, and 0. */
static int article_holds(derivation_t *d)
{
	proof_log_t log = {NULL, 0, 0, NULL, NULL, 0, ""};
	log.art = &d->art;
	prove_inverses(&log, d);
	prove_properties(&log, d);
	proof_log_report(&log, d->art.file);
	return log.failed == 0;
}

static int cmd_c(int argc, char **argv)
{
	const char *outpath = NULL, *files[1];
	int nfiles, failures, unproved = 0, article;
	(void)article;
	emit_opts_t o;
	derivation_t d;
	output_t out;
	char *banner;
	FILE *f;
	if (argc == 2)
		return usage_error("c", "the data file is needed");
	if (!parse_c_options(argc, argv, "c", &o, &outpath, files, 1, &nfiles, NULL, &unproved))
		return 2;
	if (nfiles == 0 && !default_files(files, &nfiles, 1))
		return usage_error("c", "the data file is needed (none is installed beside axisrot-gen)");
	if (nfiles != 1)
		return usage_error("c", "the data file is needed");
	if (!derive(&d, files[0])) {
		derivation_clear(&d);
		return 1;
	}
	if (!check_selection(&o, &d, "c")) {
		derivation_clear(&d);
		return error_count() ? 1 : 2;
	}
	/* the code rests on the article's identities: none may fail */
	article = !article_holds(&d);
	if (article && !unproved) {
		error_at(files[0], d.art.lines ? d.art.lines : 1, "nothing written: the article's identities "
			 "do not hold (--unproved emits all the same)");
		derivation_clear(&d);
		return 1;
	}
	f = output_open(&out, outpath);
	if (!f) {
		derivation_clear(&d);
		return 1;
	}
	banner = join_command(argc, argv);
	/* the file says so, so that no one takes it for proved */
	o.unproved = unproved;
	failures = emit_c(f, &d, &o, banner, NULL);
	free(banner);
	derivation_clear(&d);
	if (failures && unproved) {
		fprintf(stderr, "axisrot-gen: warning: %d functions not proved, emitted as --unproved asks\n", failures);
		failures = 0;
	}
	return output_close(&out, unproved || (failures == 0 && error_count() == 0)) ? 0 : 1;
}

static int cmd_verify(int argc, char **argv)
{
	derivation_t d;
	proof_log_t log = {stdout, 0, 0, NULL, NULL, 0, ""};
	const char *files[2];
	int nfiles, customized;
	emit_opts_t o;
	FILE *sink, *published;
	if (argc == 2)
		return usage_error("verify", "the data file and the published formulas are needed");
	if (!parse_c_options(argc, argv, "verify", &o, NULL, files, 2, &nfiles, &customized, NULL))
		return 2;
	if (nfiles < 2 && !default_files(files, &nfiles, 2))
		return usage_error("verify", "the data file and the published formulas are needed");
	if (nfiles != 2)
		return usage_error("verify", "the data file and the published formulas are needed");
	/* every file can be read before anything is proved */
	if (!(published = fopen(files[1], "r"))) {
		error_at(NULL, 0, "cannot open %s", files[1]);
		return 1;
	}
	fclose(published);
	if (!derive(&d, files[0])) {
		derivation_clear(&d);
		return 1;
	}
	if (!check_selection(&o, &d, "verify")) {
		derivation_clear(&d);
		return error_count() ? 1 : 2;
	}
	sink = fopen("/dev/null", "w");
	if (!sink)
		fatal("cannot open /dev/null");
	log.art = &d.art;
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
	if (error_count() && !log.failed)
		proof_log_fail(&log, files[0], 1, "an error above");
	printf("verify: %d identities proved, %d not\n", log.proved, log.failed);
	proof_log_report(&log, files[0]);
	derivation_clear(&d);
	return log.failed ? 1 : 0;
}

static int cmd_header(int argc, char **argv)
{
	const char *outpath = NULL, *template_file = NULL, *bounds = NULL, *certified = NULL;
	output_t o;
	char *banner;
	FILE *out;
	int ok;
	for (int i = 2; i < argc; i++) {
		if (help_asked(argv[i]))
			return command_help("header");
		else if (strcmp(argv[i], "-o") == 0) {
			if (!(outpath = value_of(argc, argv, &i, "header")))
				return 2;
		} else if (strcmp(argv[i], "--bounds") == 0) {
			if (!(bounds = value_of(argc, argv, &i, "header")))
				return 2;
		} else if (strcmp(argv[i], "--certified") == 0) {
			if (!(certified = value_of(argc, argv, &i, "header")))
				return 2;
		} else if (!is_file_arg(argv[i]))
			return usage_error("header", "unknown option '%s'", argv[i]);
		else if (template_file)
			return usage_error("header", "one file too many: '%s'", argv[i]);
		else
			template_file = argv[i];
	}
	if (!template_file)
		return usage_error("header", "the template (src/axisrot.h.in) is needed");
	out = output_open(&o, outpath);
	if (!out)
		return 1;
	banner = join_command(argc, argv);
	ok = listing_header(out, template_file, banner, bounds, certified);
	free(banner);
	return output_close(&o, ok) ? 0 : 1;
}

static int cmd_catalog(int argc, char **argv)
{
	const char *outpath = NULL, *format = NULL;
	output_t o;
	char *banner;
	FILE *out;
	for (int i = 2; i < argc; i++) {
		if (help_asked(argv[i]))
			return command_help("catalog");
		else if (strcmp(argv[i], "-o") == 0) {
			if (!(outpath = value_of(argc, argv, &i, "catalog")))
				return 2;
		} else if (strcmp(argv[i], "--format") == 0) {
			if (!(format = value_of(argc, argv, &i, "catalog")))
				return 2;
		} else
			return usage_error("catalog", "unknown argument '%s'", argv[i]);
	}
	if (!format || (strcmp(format, "c") && strcmp(format, "markdown")))
		return usage_error("catalog", "--format c or --format markdown is needed");
	out = output_open(&o, outpath);
	if (!out)
		return 1;
	banner = join_command(argc, argv);
	if (strcmp(format, "c") == 0)
		listing_table(out, banner);
	else
		listing_markdown(out, banner);
	free(banner);
	return output_close(&o, 1) ? 0 : 1;
}

/* A comma list of names into bits (1 << index by lookup); 0 after a usage error. */
static int name_bits(const char *list, int (*lookup)(const char *), int *bits)
{
	char *copy = xstrdup(list), *save = NULL;
	for (char *t = strtok_r(copy, ",", &save); t; t = strtok_r(NULL, ",", &save)) {
		int k = lookup(t);
		if (k < 0) {
			free(copy);
			return 0;
		}
		*bits |= 1 << k;
	}
	free(copy);
	return 1;
}

static int prec_index(const char *name)
{
	const prec_t *p = prec_by_option(name);
	return p ? (int)(p - precs) : -1;
}

/* A command's data file: a, which is no option of cmd, into *data.
   Returns 0, or 2 after a usage error. */
static int take_data(const char *cmd, const char *a, const char **data)
{
	if (!is_file_arg(a))
		return usage_error(cmd, "unknown option '%s'", a);
	if (*data)
		return usage_error(cmd, "one file too many: '%s'", a);
	*data = a;
	return 0;
}

/* The data file named, or the installed one; NULL after a usage error. */
static const char *data_file(const char *cmd, const char *data)
{
	if (!data)
		data = installed_data("murray.txt");
	if (!data)
		usage_error(cmd, "the data file is needed");
	return data;
}

/* The value v of option name, a number from lo to hi; -1 after a usage
   error. */
static long take_count(const char *cmd, const char *name, const char *v, long lo, long hi)
{
	char *end;
	long n = strtol(v, &end, 10);
	if (*end || !*v || n < lo || n > hi) {
		usage_error(cmd, "%s takes a number from %ld to %ld, not '%s'", name, lo, hi, v);
		return -1;
	}
	return n;
}

/* The assumptions on libm: sin and cos's error, hypot's */
static int is_ulps_option(const char *a)
{
	return !strcmp(a, "--libm-ulps") || !strcmp(a, "--hypot-ulps");
}

/* The options that choose functions, which bounds and gappa share:
   --type, --style, --only, --libm-ulps, --hypot-ulps. */
static int is_selection_option(const char *a)
{
	return !strcmp(a, "--type") || !strcmp(a, "--style") || !strcmp(a, "--only") || is_ulps_option(a);
}

/* Take one (a, its value v) into o; the names of --only are kept in *only
   until select_only.  Returns 0, or 2 after a usage error. */
static int take_selection(const char *cmd, const char *a, const char *v, table_opts_t *o, char **only)
{
	if (strcmp(a, "--type") == 0) {
		if (!name_bits(v, prec_index, &o->types))
			return usage_error(cmd, "--type takes double, float or long-double (or a comma list), not '%s'", v);
	} else if (strcmp(a, "--style") == 0) {
		if (!name_bits(v, style_by_name, &o->styles))
			return usage_error(cmd, "--style takes accurate, paper or fast (or a comma list), not '%s'", v);
	} else if (strcmp(a, "--only") == 0) {
		free(*only);
		*only = xstrdup(v);
	} else {
		double f, dd, l;
		char end;
		double *ulps = strcmp(a, "--libm-ulps") == 0 ? o->bound.libm_ulps : o->bound.hypot_ulps;
		if (sscanf(v, "%lf,%lf,%lf%c", &f, &dd, &l, &end) != 3 || !(f >= 0 && dd >= 0 && l >= 0))
			return usage_error(cmd, "%s takes FLOAT,DOUBLE,LONG-DOUBLE, three numbers >= 0, not '%s'", a, v);
		ulps[PREC_FLOAT] = f;
		ulps[PREC_DOUBLE] = dd;
		ulps[PREC_LONG_DOUBLE] = l;
	}
	return 0;
}

/* Split --only's names (in only, which o then points into) into o.
   Returns 0, or 2 after a usage error. */
static int select_only(const char *cmd, char *only, table_opts_t *o)
{
	char *save = NULL;
	if (!only)
		return 0;
	o->only = xmalloc((strlen(only) / 2 + 2) * sizeof *o->only);
	for (char *t = strtok_r(only, ",", &save); t; t = strtok_r(NULL, ",", &save)) {
		if (!fn_by_name(t))
			return usage_error(cmd, "--only: no function named '%s'", t);
		o->only[o->nonly++] = t;
	}
	return 0;
}

static int cmd_bounds(int argc, char **argv)
{
	const char *data = NULL, *outpath = NULL, *check = NULL, *format = "text", *mdpath = NULL;
	table_opts_t o;
	derivation_t d;
	char *only = NULL;
	int rc = 2;
	memset(&o, 0, sizeof o);
	bound_opts_default(&o.bound);
	for (int k = 2; k < argc; k++) {
		const char *a = argv[k], *v = NULL;
		if (help_asked(a)) {
			free(only);
			return command_help("bounds");
		}
		if (strcmp(a, "--format") && !is_selection_option(a) && strcmp(a, "--boxes") && strcmp(a, "--unit-tolerance") && strcmp(a, "--check")
		    && strcmp(a, "-o") && strcmp(a, "--markdown") && strcmp(a, "--certified") && strcmp(a, "--table")) {
			if (take_data("bounds", a, &data))
				goto done;
			continue;
		}
		if (!(v = value_of(argc, argv, &k, "bounds")))
			goto done;
		if (is_selection_option(a)) {
			if (take_selection("bounds", a, v, &o, &only))
				goto done;
		} else if (strcmp(a, "--format") == 0) {
			format = v;
		} else if (strcmp(a, "--boxes") == 0) {
			long n = take_count("bounds", a, v, 1, 10000000);
			if (n < 0)
				goto done;
			o.bound.max_boxes = (int)n;
		} else if (strcmp(a, "--unit-tolerance") == 0) {
			char *end;
			double t = strtod(v, &end);
			if (*end || end == v || !(t > 0 && t <= 0x1p-8)) {
				usage_error("bounds", "--unit-tolerance takes a number in (0, 2^-8], not '%s'", v);
				goto done;
			}
			o.bound.unit_tolerance = t;
		} else if (strcmp(a, "--check") == 0) {
			check = v;
		} else if (strcmp(a, "--markdown") == 0) {
			mdpath = v;
		} else if (strcmp(a, "--certified") == 0) {
			o.certified = v;
		} else if (strcmp(a, "--table") == 0) {
			o.table = v;
		} else {
			outpath = v;
		}
	}
	o.format = !strcmp(format, "tsv") ? TABLE_TSV : !strcmp(format, "markdown") ? TABLE_MARKDOWN
		   : !strcmp(format, "text") ? TABLE_TEXT : (table_format_t)-1;
	if ((int)o.format < 0) {
		usage_error("bounds", "--format takes text, tsv or markdown, not '%s'", format);
		goto done;
	}
	if (select_only("bounds", only, &o))
		goto done;
	if (!(data = data_file("bounds", data)))
		goto done;
	rc = 1;
	if (!derive(&d, data)) {
		derivation_clear(&d);
		goto done;
	}
	if (check) {
		int bad = bound_table_check(check, &d, &o);
		if (bad < 0)
			error_at(check, 0, "cannot read it");
		else if (bad == 0)
			printf("bounds: every row of %s is the code's, and every bounded function has one\n", check);
		rc = bad == 0 ? 0 : 1;
	} else {
		output_t out, md;
		FILE *f = output_open(&out, outpath), *m = f && mdpath ? output_open(&md, mdpath) : NULL;
		if (f && (m || !mdpath)) {
			o.banner = join_command(argc, argv);
			bound_table(f, m, &d, &o);
			rc = output_close(&out, error_count() == 0) ? 0 : 1;
			if (m && !output_close(&md, error_count() == 0))
				rc = 1;
			free((char *)o.banner);
		} else if (f) {
			output_close(&out, 0);
		}
	}
	derivation_clear(&d);
done:
	free(o.only);
	free(only);
	return rc;
}

static int cmd_gappa(int argc, char **argv)
{
	const char *data = NULL, *dir = NULL, *certified = NULL;
	table_opts_t o;
	gappa_opts_t g;
	derivation_t d;
	char *only = NULL;
	int rc = 2;
	memset(&o, 0, sizeof o);
	bound_opts_default(&o.bound);
	gappa_opts_default(&g);
	for (int k = 2; k < argc; k++) {
		const char *a = argv[k], *v = NULL;
		if (help_asked(a)) {
			free(only);
			return command_help("gappa");
		}
		if (!is_selection_option(a) && strcmp(a, "--split") && strcmp(a, "--certified") && strcmp(a, "-o")
		    && strcmp(a, "--derivative-types")) {
			if (take_data("gappa", a, &data))
				goto done;
			continue;
		}
		if (!(v = value_of(argc, argv, &k, "gappa")))
			goto done;
		if (is_selection_option(a)) {
			if (take_selection("gappa", a, v, &o, &only))
				goto done;
		} else if (strcmp(a, "--split") == 0) {
			long n = take_count("gappa", a, v, 1, 64);
			if (n < 0)
				goto done;
			g.split = (int)n;
		} else if (strcmp(a, "--certified") == 0) {
			certified = v;
		} else if (strcmp(a, "--derivative-types") == 0) {
			if (!name_bits(v, prec_index, &g.derivative_types)) {
				usage_error("gappa", "--derivative-types takes double, float or long-double (or a comma "
					    "list), not '%s'", v);
				goto done;
			}
		} else {
			dir = v;
		}
	}
	if (select_only("gappa", only, &o))
		goto done;
	if (!dir) {
		usage_error("gappa", "-o DIR is needed: the scripts are written there");
		goto done;
	}
	if (!(data = data_file("gappa", data)))
		goto done;
	memcpy(g.libm_ulps, o.bound.libm_ulps, sizeof g.libm_ulps);
	memcpy(g.hypot_ulps, o.bound.hypot_ulps, sizeof g.hypot_ulps);
	rc = 1;
	if (!derive(&d, data)) {
		derivation_clear(&d);
		goto done;
	}
	o.banner = join_command(argc, argv);
	rc = gappa_write(dir, certified, &d, &o, &g) ? 0 : 1;
	free((char *)o.banner);
	derivation_clear(&d);
done:
	free(o.only);
	free(only);
	return rc;
}

static int cmd_fpcore(int argc, char **argv)
{
	const char *data = NULL, *outpath = NULL;
	table_opts_t o;
	derivation_t d;
	char *only = NULL;
	int rc = 2;
	memset(&o, 0, sizeof o);
	for (int k = 2; k < argc; k++) {
		const char *a = argv[k], *v = NULL;
		if (help_asked(a)) {
			free(only);
			return command_help("fpcore");
		}
		if ((!is_selection_option(a) || is_ulps_option(a)) && strcmp(a, "-o")) {
			if (take_data("fpcore", a, &data))
				goto done;
			continue;
		}
		if (!(v = value_of(argc, argv, &k, "fpcore")))
			goto done;
		if (strcmp(a, "-o") == 0)
			outpath = v;
		else if (take_selection("fpcore", a, v, &o, &only))
			goto done;
	}
	if (select_only("fpcore", only, &o))
		goto done;
	if (!(data = data_file("fpcore", data)))
		goto done;
	rc = 1;
	if (derive(&d, data)) {
		output_t out;
		FILE *f = output_open(&out, outpath);
		if (f) {
			o.banner = join_command(argc, argv);
			fpcore_write(f, &d, &o);
			rc = output_close(&out, error_count() == 0) ? 0 : 1;
			free((char *)o.banner);
		}
	}
	derivation_clear(&d);
done:
	free(o.only);
	free(only);
	return rc;
}

int main(int argc, char **argv)
{
	static const struct {
		const char *name;
		int (*run)(int, char **);
	} commands[] = {
		{"c", cmd_c}, {"verify", cmd_verify}, {"derive", cmd_derive}, {"expr", cmd_expr},
		{"header", cmd_header}, {"catalog", cmd_catalog}, {"bounds", cmd_bounds}, {"gappa", cmd_gappa}, {"fpcore", cmd_fpcore},
	};
	if (argc < 2)
		return usage_error(NULL, "a command is needed");
	if (help_asked(argv[1]))
		return full_help();
	if (strcmp(argv[1], "--version") == 0) {
		printf("axisrot-gen %s\n", AXISROT_VERSION_STRING);
		return 0;
	}
	for (size_t i = 0; i < sizeof commands / sizeof commands[0]; i++)
		if (strcmp(argv[1], commands[i].name) == 0)
			return commands[i].run(argc, argv);
	return usage_error(NULL, "unknown command '%s'", argv[1]);
}
