/* axisrot-gen -- derive the article's rotations and emit, prove and
   document them */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "derive.h"
#include "emit.h"
#include "prove.h"
#include "util.h"

static const char usage[] =
	"usage: axisrot-gen c [--type double|float|long-double] [-o FILE] DATA\n"
	"       axisrot-gen verify DATA PUBLISHED\n"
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
	"          every emitted expression, all precisions and styles\n";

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
	{
		proof_log_t quiet = {NULL, 0, 0};
		prove_inverses(&quiet, &d);
		if (quiet.failed)
			fprintf(stderr, "axisrot-gen: warning: the data file's inverses do not hold; "
				"emitting its product all the same ('verify' fails)\n");
	}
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
	return usage_error("unknown command");
}
