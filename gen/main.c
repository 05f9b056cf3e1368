/* axisrot-gen -- derive the article's rotations and emit, prove and
   document them */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "derive.h"
#include "emit.h"
#include "util.h"

static const char usage[] =
	"usage: axisrot-gen c [--type double|float|long-double] [-o FILE] DATA\n"
	"       axisrot-gen verify DATA\n"
	"       axisrot-gen --help\n"
	"\n"
	"DATA is the article's step matrices (gen/murray.txt).\n"
	"  c       emit the library's C for one precision (default double), proving\n"
	"          every expression equal to the product of the step matrices;\n"
	"          with -o, write FILE only if its contents change\n"
	"  verify  prove the article's inverses and every emitted expression, one\n"
	"          line each\n";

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

/* T T^-1 = I for each pair the data file names. */
static int prove_inverses(derivation_t *d, FILE *log)
{
	int bad = 0;
	rat_t p[4][4], a[4][4], b[4][4];
	matrix_init(p);
	matrix_init(a);
	matrix_init(b);
	for (int i = 0; i < d->art.ninverses; i++) {
		int ok = 1;
		const art_matrix_t *ma = &d->art.matrix[d->art.inverse[i][0]];
		const art_matrix_t *mb = &d->art.matrix[d->art.inverse[i][1]];
		matrix_at_angle(a, (rat_t (*)[4])ma->m, -1);
		matrix_at_angle(b, (rat_t (*)[4])mb->m, -1);
		matrix_mul(p, a, b, &d->general);
		for (int r = 0; r < 4; r++)
			for (int c = 0; c < 4; c++) {
				rat_t id;
				rat_init(id);
				rat_set_si(id, r == c);
				if (!rat_equal_mod(p[r][c], id, &d->general)) {
					fprintf(stderr, "%s:%d: %s %s is not the identity: entry %d,%d is ",
						d->art.file, d->art.inverse_line[i], ma->name, mb->name, r + 1, c + 1);
					rat_fprint(stderr, p[r][c]);
					fputc('\n', stderr);
					ok = 0;
				}
				rat_clear(id);
			}
		if (log)
			fprintf(log, "%s %s = I: %s\n", ma->name, mb->name, ok ? "proved" : "NOT PROVED");
		bad += !ok;
	}
	matrix_clear(p);
	matrix_clear(a);
	matrix_clear(b);
	return bad;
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

static int cmd_c(int argc, char **argv)
{
	const char *outpath = NULL, *data = NULL;
	int prec = PREC_DOUBLE, failures;
	derivation_t d;
	char *banner, *tmp = NULL;
	FILE *out = stdout;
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
	if (outpath) {
		tmp = xmalloc(strlen(outpath) + 8);
		sprintf(tmp, "%s.tmp", outpath);
		out = fopen(tmp, "w");
		if (!out) {
			error_at(NULL, 0, "cannot write %s", tmp);
			derivation_clear(&d);
			free(tmp);
			return 1;
		}
	}
	banner = join_command(argc, argv);
	if (prove_inverses(&d, NULL))
		fprintf(stderr, "axisrot-gen: warning: the data file's inverses do not hold; "
			"emitting its product all the same ('verify' fails)\n");
	failures = emit_c(out, &d, prec, banner, NULL);
	free(banner);
	derivation_clear(&d);
	if (outpath) {
		if (fclose(out) != 0 || failures) {
			remove(tmp);
			if (!failures)
				error_at(NULL, 0, "cannot write %s", tmp);
			free(tmp);
			return 1;
		}
		if (!install_if_changed(tmp, outpath)) {
			error_at(NULL, 0, "cannot replace %s", outpath);
			free(tmp);
			return 1;
		}
		free(tmp);
	}
	return failures ? 1 : 0;
}

static int cmd_verify(int argc, char **argv)
{
	derivation_t d;
	int failures;
	FILE *sink;
	if (argc != 3)
		return usage_error("verify takes one data file");
	if (!derive(&d, argv[2])) {
		derivation_clear(&d);
		return 1;
	}
	sink = fopen("/dev/null", "w");
	if (!sink)
		fatal("cannot open /dev/null");
	failures = prove_inverses(&d, stdout);
	for (int p = 0; p < NPRECS; p++)
		failures += emit_c(sink, &d, p, "axisrot-gen verify", stdout);
	fclose(sink);
	derivation_clear(&d);
	printf("%s\n", failures ? "verify: FAILED" : "verify: every identity proved");
	return failures ? 1 : 0;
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
	return usage_error("unknown command");
}
