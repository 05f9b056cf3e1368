/* SPDX-License-Identifier: MIT */
/* t-fpcore -- the FPCore the generator writes (axisrot-gen fpcore), read
   back by a small s-expression reader and evaluated in MPFR at 256 bits,
   in real arithmetic as FPCore defines it, at seeded random points of
   each core's precondition, against the library function its :name
   names: the same output to within 2^12 ulps of the problem's magnitude
   (a core of another function, output or formula is off by far more).
   With BOUNDS (docs/bounds.tsv), an output of a matrix or a point whose
   function has a proved bound is held to it, in its metric: ulps of 1 in
   a rotation's 3x3 block, else of the positions' scale (or the output's
   magnitude, if larger).  A core is the code's own exact value, so this is
   the rounding error the bound is of, also where the audit cannot tell it
   apart: the paper style's unit forms, whose formula is off the rotation
   where |<u,v,w>| is not 1 (the audit measures them against the rotation).
   Usage: t-fpcore FILE [BOUNDS].  AXISROT_SEED=N AXISROT_ITERATION=I
   replays core I. */
#include <check.h>
#include <float.h>
#include <math.h>
#include <mpfr.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "axisrot.h"
#include "catalog.h"
#include "rng.h"
#include "sexp.h"
#include "suite.h"

#define T double
#define SFX(n) n
#define TSUFFIX ""
#include "fpcore-body.h"
#undef T
#undef SFX
#undef TSUFFIX
#define T float
#define SFX(n) n##f
#define TSUFFIX "f"
#include "fpcore-body.h"
#undef T
#undef SFX
#undef TSUFFIX
#define T long double
#define SFX(n) n##l
#define TSUFFIX "l"
#include "fpcore-body.h"

enum { PREC = 256, POINTS = 16, MAX_VARS = 512, MAX_BOUNDS = 1024 };

static sexp_t **cores;
static int ncores;

/* the proved bounds: "function type style", ulps */
static struct {
	char key[160];
	double ulps;
} bounds[MAX_BOUNDS];
static int nbounds;

static void read_bounds(const char *file)
{
	FILE *f = fopen(file, "r");
	char line[512], fn[64], type[32], style[32], form[32];
	double b;
	if (!f) {
		fprintf(stderr, "t-fpcore: cannot read %s\n", file);
		exit(2);
	}
	while (fgets(line, sizeof line, f))
		if (line[0] != '#' && sscanf(line, "%63s %31s %31s %31s %lf", fn, type, style, form, &b) == 5) {
			if (nbounds == MAX_BOUNDS) {
				fprintf(stderr, "t-fpcore: %s: more than %d rows\n", file, MAX_BOUNDS);
				exit(2);
			}
			snprintf(bounds[nbounds].key, sizeof bounds[nbounds].key, "%s %s %s", fn, type, style);
			bounds[nbounds++].ulps = b;
		}
	fclose(f);
}

/* The proved bound of the library symbol sym (of bits bits), or -1. */
static double bound_of(const char *sym, int bits)
{
	char fn[64], key[160];
	const char *style = "accurate", *name = sym + strlen("axisrot_");
	size_t len;
	if (strncmp(sym, "axisrot_", strlen("axisrot_")) != 0)
		return -1;
	if (!strncmp(name, "paper_", 6))
		style = "paper", name += 6;
	else if (!strncmp(name, "fast_", 5))
		style = "fast", name += 5;
	len = strlen(name) - (bits == 53 ? 0 : 1);    /* the type's suffix */
	if (len >= sizeof fn)
		return -1;
	memcpy(fn, name, len);
	fn[len] = 0;
	snprintf(key, sizeof key, "%s %s %s", fn, bits == 24 ? "float" : bits == 53 ? "double" : "long-double", style);
	for (int i = 0; i < nbounds; i++)
		if (!strcmp(bounds[i].key, key))
			return bounds[i].ulps;
	return -1;
}

/* ---- evaluation, in real arithmetic */

typedef struct {
	const char *name[MAX_VARS];
	mpfr_t value[MAX_VARS];
	int n;
	char error[256];
} env_t;

static void bind(env_t *e, const char *name, const mpfr_t v)
{
	if (e->n == MAX_VARS) {
		snprintf(e->error, sizeof e->error, "too many variables");
		return;
	}
	e->name[e->n] = name;
	mpfr_init2(e->value[e->n], PREC);
	mpfr_set(e->value[e->n], v, MPFR_RNDN);
	e->n++;
}

static void unbind_to(env_t *e, int n)
{
	while (e->n > n)
		mpfr_clear(e->value[--e->n]);
}

static int eval(env_t *e, const sexp_t *s, mpfr_t r);

static int eval_args(env_t *e, const sexp_t *s, mpfr_t *a, int n)
{
	if (s->n != n + 1) {
		snprintf(e->error, sizeof e->error, "line %d: %s takes %d arguments", s->line, s->item[0]->text, n);
		return 0;
	}
	for (int k = 0; k < n; k++)
		if (!eval(e, s->item[k + 1], a[k]))
			return 0;
	return 1;
}

static int eval_list(env_t *e, const sexp_t *s, mpfr_t r)
{
	const char *op;
	mpfr_t a[3];
	int ok = 1;
	if (s->n == 0 || s->item[0]->kind != SEXP_ATOM) {
		snprintf(e->error, sizeof e->error, "line %d: not an operation", s->line);
		return 0;
	}
	op = s->item[0]->text;
	if (strcmp(op, "let*") == 0) {
		int mark = e->n;
		const sexp_t *b = s->item[1];
		if (s->n != 3 || b->kind != SEXP_LIST) {
			snprintf(e->error, sizeof e->error, "line %d: let* takes bindings and a body", s->line);
			return 0;
		}
		for (int k = 0; k < b->n && ok; k++) {
			const sexp_t *p = b->item[k];
			mpfr_t v;
			if (p->kind != SEXP_LIST || p->n != 2 || p->item[0]->kind != SEXP_ATOM) {
				snprintf(e->error, sizeof e->error, "line %d: a binding is [name expr]", p->line);
				return 0;
			}
			mpfr_init2(v, PREC);
			ok = eval(e, p->item[1], v);
			if (ok)
				bind(e, p->item[0]->text, v);
			mpfr_clear(v);
		}
		ok = ok && !e->error[0] && eval(e, s->item[2], r);
		unbind_to(e, mark);
		return ok;
	}
	if (strcmp(op, "if") == 0) {
		mpfr_t c;
		if (s->n != 4) {
			snprintf(e->error, sizeof e->error, "line %d: if takes 3 arguments", s->line);
			return 0;
		}
		mpfr_init2(c, PREC);
		ok = eval(e, s->item[1], c);
		ok = ok && eval(e, s->item[mpfr_zero_p(c) ? 3 : 2], r);
		mpfr_clear(c);
		return ok;
	}
	if (strcmp(op, "and") == 0 || strcmp(op, "or") == 0) {
		int and = op[0] == 'a', value = and;
		mpfr_t c;
		mpfr_init2(c, PREC);
		for (int k = 1; k < s->n && ok; k++) {
			ok = eval(e, s->item[k], c);
			value = and ? value && !mpfr_zero_p(c) : value || !mpfr_zero_p(c);
		}
		mpfr_set_si(r, value, MPFR_RNDN);
		mpfr_clear(c);
		return ok;
	}
	mpfr_init2(a[0], PREC);
	mpfr_init2(a[1], PREC);
	mpfr_init2(a[2], PREC);
	if (strcmp(op, "-") == 0 && s->n == 2) {
		ok = eval_args(e, s, a, 1) && (mpfr_neg(r, a[0], MPFR_RNDN), 1);
	} else if (strchr("+-*/", op[0]) && !op[1]) {
		ok = eval_args(e, s, a, 2);
		if (ok && op[0] == '+')
			mpfr_add(r, a[0], a[1], MPFR_RNDN);
		else if (ok && op[0] == '-')
			mpfr_sub(r, a[0], a[1], MPFR_RNDN);
		else if (ok && op[0] == '*')
			mpfr_mul(r, a[0], a[1], MPFR_RNDN);
		else if (ok)
			mpfr_div(r, a[0], a[1], MPFR_RNDN);
	} else if (!strcmp(op, "sqrt") || !strcmp(op, "sin") || !strcmp(op, "cos") || !strcmp(op, "fabs")
		   || !strcmp(op, "floor") || !strcmp(op, "log2") || !strcmp(op, "not")) {
		ok = eval_args(e, s, a, 1);
		if (!ok)
			;
		else if (!strcmp(op, "sqrt"))
			mpfr_sqrt(r, a[0], MPFR_RNDN);
		else if (!strcmp(op, "sin"))
			mpfr_sin(r, a[0], MPFR_RNDN);
		else if (!strcmp(op, "cos"))
			mpfr_cos(r, a[0], MPFR_RNDN);
		else if (!strcmp(op, "fabs"))
			mpfr_abs(r, a[0], MPFR_RNDN);
		else if (!strcmp(op, "floor"))
			mpfr_floor(r, a[0]);
		else if (!strcmp(op, "log2"))
			mpfr_log2(r, a[0], MPFR_RNDN);
		else
			mpfr_set_si(r, mpfr_zero_p(a[0]), MPFR_RNDN);
	} else if (!strcmp(op, "fmax") || !strcmp(op, "hypot") || !strcmp(op, "pow") || !strcmp(op, "==")
		   || !strcmp(op, ">=") || !strcmp(op, "<=") || !strcmp(op, "<") || !strcmp(op, ">")) {
		ok = eval_args(e, s, a, 2);
		if (!ok)
			;
		else if (!strcmp(op, "fmax"))
			mpfr_max(r, a[0], a[1], MPFR_RNDN);
		else if (!strcmp(op, "hypot"))
			mpfr_hypot(r, a[0], a[1], MPFR_RNDN);
		else if (!strcmp(op, "pow"))
			mpfr_pow(r, a[0], a[1], MPFR_RNDN);
		else if (!strcmp(op, "=="))
			mpfr_set_si(r, mpfr_equal_p(a[0], a[1]), MPFR_RNDN);
		else if (!strcmp(op, ">="))
			mpfr_set_si(r, mpfr_greaterequal_p(a[0], a[1]), MPFR_RNDN);
		else if (!strcmp(op, "<="))
			mpfr_set_si(r, mpfr_lessequal_p(a[0], a[1]), MPFR_RNDN);
		else if (!strcmp(op, "<"))
			mpfr_set_si(r, mpfr_less_p(a[0], a[1]), MPFR_RNDN);
		else
			mpfr_set_si(r, mpfr_greater_p(a[0], a[1]), MPFR_RNDN);
	} else if (!strcmp(op, "fma")) {
		ok = eval_args(e, s, a, 3) && (mpfr_fma(r, a[0], a[1], a[2], MPFR_RNDN), 1);
	} else {
		snprintf(e->error, sizeof e->error, "line %d: unknown operation '%s'", s->line, op);
		ok = 0;
	}
	mpfr_clear(a[0]);
	mpfr_clear(a[1]);
	mpfr_clear(a[2]);
	return ok;
}

static int eval(env_t *e, const sexp_t *s, mpfr_t r)
{
	if (s->kind == SEXP_LIST)
		return eval_list(e, s, r);
	if (s->kind == SEXP_STRING) {
		snprintf(e->error, sizeof e->error, "line %d: a string in an expression", s->line);
		return 0;
	}
	for (int k = e->n - 1; k >= 0; k--)
		if (strcmp(e->name[k], s->text) == 0)
			return mpfr_set(r, e->value[k], MPFR_RNDN), 1;
	if (strcmp(s->text, "PI") == 0)
		return mpfr_const_pi(r, MPFR_RNDN), 1;
	{
		/* an integer or a rational n/d */
		mpq_t q;
		int ok;
		mpq_init(q);
		ok = mpq_set_str(q, s->text, 10) == 0 && mpz_sgn(mpq_denref(q)) != 0;
		if (ok)
			mpfr_set_q(r, q, MPFR_RNDN);
		else
			snprintf(e->error, sizeof e->error, "line %d: unknown variable '%s'", s->line, s->text);
		mpq_clear(q);
		return ok;
	}
}

/* ---- a core */

typedef struct {
	const sexp_t *args, *pre, *body;
	char sym[64], output[32];
	int line;
} core_t;

static int parse_core(const sexp_t *s, core_t *c, char *err, size_t size)
{
	int k = 1;
	const char *name = NULL;
	memset(c, 0, sizeof *c);
	c->line = s->line;
	if (s->kind != SEXP_LIST || s->n < 3 || !sexp_is(s->item[0], "FPCore")) {
		snprintf(err, size, "line %d: not an FPCore", s->line);
		return 0;
	}
	if (s->item[1]->kind == SEXP_ATOM)    /* FPCore 2.0's optional identifier */
		k++;
	c->args = s->item[k++];
	while (k + 1 < s->n && s->item[k]->kind == SEXP_ATOM && s->item[k]->text[0] == ':') {
		if (sexp_is(s->item[k], ":name") && s->item[k + 1]->kind == SEXP_STRING)
			name = s->item[k + 1]->text;
		else if (sexp_is(s->item[k], ":pre"))
			c->pre = s->item[k + 1];
		k += 2;
	}
	if (k != s->n - 1 || c->args->kind != SEXP_LIST || !name
	    || sscanf(name, "%63s %31s", c->sym, c->output) != 2) {
		snprintf(err, size, "line %d: an FPCore needs (args), :name \"SYMBOL OUTPUT\" and a body", s->line);
		return 0;
	}
	c->body = s->item[k];
	return 1;
}

/* The output's index in the order fp_invoke writes them; -1 if none. */
static int output_index(const core_t *c, const char *sig, int n)
{
	int i, j, k;
	int cols = sig[0] == 'M' && sig[1] == '3' ? 3 : 4;
	if (sscanf(c->output, "m[%d][%d]", &i, &j) == 2)
		return i * cols + j;
	if (sscanf(c->output, "J[%d][%d]", &i, &k) == 2)
		return 3 + i * n + k;
	if (sscanf(c->output, "p[%d]", &i) == 1)
		return i;
	return -1;
}

static const char *sig_of(const char *sym, int *bits)
{
	size_t len = strlen(sym);
#define FP_SIG(name, style, s, sig, ret, form) \
	if (!strncmp(sym, #s, strlen(#s)) && (len == strlen(#s) || len == strlen(#s) + 1)) { \
		*bits = len == strlen(#s) ? 53 : sym[len - 1] == 'f' ? 24 : 64; \
		if (len == strlen(#s) || sym[len - 1] == 'f' || sym[len - 1] == 'l') \
			return #sig; \
	}
	AXISROT_CATALOG(FP_SIG)
#undef FP_SIG
	return NULL;
}

/* An input of the role its name says, random. */
static long double draw(const char *name, int degrees, const long double dir[3])
{
	if (strchr("xyzabcdef", name[0]) && !name[1])
		return rnd_logu(1e-3L, 1e2L);
	if (strchr("uvw", name[0]) && !name[1])
		return dir[name[0] - 'u'];
	return degrees ? 720 * (2 * rnd_unit() - 1) : 8 * (2 * rnd_unit() - 1);
}

static long double round_to(long double x, int bits)
{
	return bits == 24 ? (float)x : bits == 53 ? (double)x : x;
}

START_TEST(each_core)
{
	core_t c;
	char err[256];
	const char *sig;
	int bits, n, idx, status, block, row, col;
	double proved;
	env_t *e = calloc(1, sizeof *e);
	ck_assert(e);
	rng_start_at(_i);
	ck_assert_msg(parse_core(cores[_i], &c, err, sizeof err), "%s", err);
	sig = sig_of(c.sym, &bits);
	ck_assert_msg(sig, "line %d: no library function is named %s", c.line, c.sym);
	n = c.args->n;
	idx = output_index(&c, sig, n);
	ck_assert_msg(idx >= 0, "line %d: %s: no output %s", c.line, c.sym, c.output);
	/* a matrix's or a point's output (not a derivative's) held to its
	   function's proved bound; in the rotation's 3x3 block, in ulps of 1 */
	proved = sig[0] == 'M' || sig[0] == 'P' ? bound_of(c.sym, bits) : -1;
	block = sig[0] == 'M' && sscanf(c.output, "m[%d][%d]", &row, &col) == 2 && row < 3 && col < 3;
	for (int point = 0; point < POINTS; point++) {
		long double in[16], out[64], dir[3], scale = 1, lib;
		mpfr_t v, x;
		int tries = 0, accept;
		double err_ulps;
		mpfr_init2(v, PREC);
		mpfr_init2(x, PREC);
		do {
			long double r = rnd_logu(1e-2L, 1e2L);
			int unit = strstr(c.sym, "_unit") != NULL;
			rnd_direction(dir);
			for (int k = 0; k < 3; k++)
				dir[k] = unit ? dir[k] : dir[k] * r;
			unbind_to(e, 0);
			for (int k = 0; k < n; k++) {
				in[k] = round_to(draw(c.args->item[k]->text, strchr(sig, 'G') != NULL, dir), bits);
				mpfr_set_ld(x, in[k], MPFR_RNDN);
				bind(e, c.args->item[k]->text, x);
			}
			accept = 1;
			if (c.pre) {
				ck_assert_msg(eval(e, c.pre, v), "line %d: :pre: %s", c.line, e->error);
				accept = !mpfr_zero_p(v);
			}
		} while (!accept && ++tries < 100);
		ck_assert_msg(accept, "line %d: %s: no point of its :pre found", c.line, c.sym);
		ck_assert_msg(eval(e, c.body, v), "%s", e->error);
		status = bits == 53 ? fp_call(c.sym, n, in, out, 64)
			 : bits == 24 ? fp_callf(c.sym, n, in, out, 64) : fp_calll(c.sym, n, in, out, 64);
		ck_assert_msg(status != -100 && status != -200, "line %d: %s cannot be called", c.line, c.sym);
		lib = out[idx];
		if (proved >= 0) {
			/* the bound's scale: the positions' (and the output's, where
			   larger; none in the 3x3 block, or without positions: 1) */
			int positions = 0;
			scale = 0;
			for (int k = 0; k < n; k++)
				if (strchr("xyzabcdef", c.args->item[k]->text[0]) && !c.args->item[k]->text[1]) {
					scale = fmaxl(scale, fabsl(in[k]));
					positions = 1;
				}
			if (block || !positions)
				scale = 1;
			else
				scale = fmaxl(scale, fabsl(mpfr_get_ld(v, MPFR_RNDN)));
		} else {
			for (int k = 0; k < n; k++)
				if (strchr("xyzabcdef", c.args->item[k]->text[0]))
					scale = fmaxl(scale, fabsl(in[k]));
			scale = fmaxl(scale, fabsl(mpfr_get_ld(v, MPFR_RNDN)));
		}
		mpfr_set_ld(x, lib, MPFR_RNDN);
		mpfr_sub(x, x, v, MPFR_RNDN);
		err_ulps = fabs(mpfr_get_d(x, MPFR_RNDN)) / (double)(scale * ldexpl(1, 1 - bits));
		if (status != 0 || !(err_ulps <= (proved >= 0 ? proved : 4096))) {
			fprintf(stderr, "t-fpcore: seed %llu core %d (line %d) %s %s, point %d: status %d, library %La, core %La (%.3g ulps%s%.4g); inputs",
				(unsigned long long)rng_seed, _i, c.line, c.sym, c.output, point, status, lib,
				mpfr_get_ld(v, MPFR_RNDN), err_ulps, proved >= 0 ? ", proved " : ", allowed ",
				proved >= 0 ? proved : 4096);
			for (int k = 0; k < n; k++)
				fprintf(stderr, " %s=%La", c.args->item[k]->text, in[k]);
			fputc('\n', stderr);
			ck_abort_msg("%s %s: %s", c.sym, c.output,
				     proved >= 0 ? "the library's error exceeds its proved bound" : "the core and the library disagree");
		}
		mpfr_clear(v);
		mpfr_clear(x);
	}
	unbind_to(e, 0);
	free(e);
}
END_TEST

int main(int argc, char **argv)
{
	Suite *s = suite_create("fpcore");
	TCase *tc = tcase_create("cores");
	char err[512];
	int first, end, rc;
	if (argc != 2 && argc != 3) {
		fputs("usage: t-fpcore FILE.fpcore [BOUNDS.tsv]\n", stderr);
		return 2;
	}
	if (argc == 3)
		read_bounds(argv[2]);
	if ((ncores = sexp_read_file(argv[1], &cores, err, sizeof err)) < 0) {
		fprintf(stderr, "%s\n", err);
		return 1;
	}
	if (ncores == 0) {
		fprintf(stderr, "%s: no cores\n", argv[1]);
		return 1;
	}
	rng_range(ncores, &first, &end);
	tcase_add_loop_test(tc, each_core, first, end);
	tcase_set_timeout(tc, 600);
	suite_add_tcase(s, tc);
	rc = run_suite(s, CK_NOFORK);
	printf("t-fpcore: %d cores of %s read back and evaluated at %d points each%s%s\n", end - first, argv[1], POINTS,
	       argc == 3 ? ", the matrices' and points' held to the bounds of " : "", argc == 3 ? argv[2] : "");
	for (int i = 0; i < ncores; i++)
		sexp_free(cores[i]);
	free(cores);
	return rc;
}
