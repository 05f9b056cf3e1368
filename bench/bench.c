/* SPDX-License-Identifier: MIT */
/* bench -- ns per call of every axisrot function, beside the floors (one
   sin/cos of the same angle; memcpy of the same bytes) and the peers users
   would pick instead, all measured in one run; medians of repeated timings,
   with their spread; every result feeds a checksum that is printed.
   Usage: axisrot-bench [--quick] [--markdown FILE] [--plot MAXIMA DATA] */
#define _POSIX_C_SOURCE 200809L   /* clock_gettime, sysconf */
#include <cglm/cglm.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include <sleef.h>

#include "axisrot.h"
#include "catalog.h"
#include "fast-trig.h"    /* generated: the fast style's sin and cos helper */
/* generated: the accurate style's double-word helpers, their exact
   products by fma() as in the library's clones */
#define AXISROT__FMA 1
#include "dd-trig.h"
#include "peers-cxx.h"
#include "peers.h"

#define NIN 1024            /* parameter sets, cycled */

static int quick;
static double checksum;

typedef struct {
	double a, b, c, u, v, w, du, dv, dw, x, y, z, theta;
} input_t;
static input_t inputs[NIN];

static uint64_t rng = 20261212;
static double uniform(double lo, double hi)
{
	rng = rng * 6364136223846793005ULL + 1442695040888963407ULL;
	return lo + (hi - lo) * (double)(rng >> 11) / 9007199254740992.0;
}

static void make_inputs(void)
{
	for (int k = 0; k < NIN; k++) {
		input_t *p = &inputs[k];
		double n, f = uniform(0.1, 10);
		p->u = uniform(-1, 1), p->v = uniform(-1, 1), p->w = uniform(-1, 1);
		n = sqrt(p->u * p->u + p->v * p->v + p->w * p->w);
		p->u /= n, p->v /= n, p->w /= n;
		p->du = p->u * f, p->dv = p->v * f, p->dw = p->w * f;
		p->a = uniform(-10, 10), p->b = uniform(-10, 10), p->c = uniform(-10, 10);
		p->x = uniform(-10, 10), p->y = uniform(-10, 10), p->z = uniform(-10, 10);
		p->theta = uniform(-3.14, 3.14);
	}
}

static double now_ns(void)
{
	struct timespec ts;
	clock_gettime(CLOCK_MONOTONIC, &ts);
	return (double)ts.tv_sec * 1e9 + (double)ts.tv_nsec;
}

/* ------------------------------------------------------------- the cases */

typedef void (*body_fn)(size_t iters);

/* one case per function, precision and style: a loop over the inputs */
#define SCALAR_CASE(NAME, T, STMT)                                                   \
	static void NAME(size_t iters)                                                  \
	{                                                                               \
		double sum = 0;                                                         \
		for (size_t k = 0; k < iters; k++) {                                    \
			const input_t *p = &inputs[k & (NIN - 1)];                      \
			const T a = (T)p->a, b = (T)p->b, c = (T)p->c, u = (T)p->u;     \
			const T v = (T)p->v, w = (T)p->w, du = (T)p->du, dv = (T)p->dv; \
			const T dw = (T)p->dw, x = (T)p->x, y = (T)p->y, z = (T)p->z;   \
			const T th = (T)p->theta;                                       \
			T m[4][4], m3[3][3], q[3];                                      \
			(void)a, (void)b, (void)c, (void)u, (void)v, (void)w, (void)du;  \
			(void)dv, (void)dw, (void)x, (void)y, (void)z, (void)m, (void)m3; \
			(void)q, (void)th;                                              \
			STMT;                                                           \
		}                                                                       \
		checksum += sum;                                                        \
	}

/* every function of the catalog (tests/catalog.h) but the batches, by its
   signature: general forms get a direction of length 0.1 to 10, unit forms
   a unit one */
#define CAT_(a, b) a##b
#define CAT(a, b) CAT_(a, b)
#define CASE_ID(S, style, name) CAT(CAT(CAT(case_, style), CAT(_, name)), S)
#define DIR_general du, dv, dw
#define DIR_unit u, v, w
#define DIR_none du, dv, dw
#define BENCH_M4_LDA(S, T, ID, f, form) SCALAR_CASE(ID, T, f(m, a, b, c, DIR_##form, th); sum += m[0][0] + m[2][3])
#define BENCH_M4_LQA(S, T, ID, f, form) SCALAR_CASE(ID, T, f(m, a, b, c, a + du, b + dv, c + dw, th); sum += m[0][0] + m[2][3])
#define BENCH_M3_DA(S, T, ID, f, form) SCALAR_CASE(ID, T, f(m3, DIR_##form, th); sum += m3[0][0] + m3[2][1])
#define BENCH_P3_XLDA(S, T, ID, f, form) SCALAR_CASE(ID, T, f(q, x, y, z, a, b, c, DIR_##form, th); sum += q[0] + q[2])
#define BENCH_P3_XDA(S, T, ID, f, form) SCALAR_CASE(ID, T, f(q, x, y, z, DIR_##form, th); sum += q[0] + q[2])
#define BENCH_M4_A(S, T, ID, f, form) SCALAR_CASE(ID, T, f(m, th); sum += m[1][1])
#define BENCH_M4_AAA(S, T, ID, f, form) SCALAR_CASE(ID, T, f(m, th, a, b); sum += m[0][0] + m[1][2])
#define BENCH_M4_L(S, T, ID, f, form) SCALAR_CASE(ID, T, f(m, a, b, c); sum += m[0][3])
#define BENCH_M4_D(S, T, ID, f, form) SCALAR_CASE(ID, T, f(m, du, dv, dw); sum += m[0][0])
#define BENCH_AOS_LDA(S, T, ID, f, form)
/* the derivatives: the point and its Jacobian, dM/dtheta */
#define BENCH_J3_XLDA(S, T, ID, f, form) \
	SCALAR_CASE(ID, T, T J[3][10]; f(q, J, x, y, z, a, b, c, DIR_##form, th); sum += q[0] + J[1][7])
#define BATCH_J3_XLDA(S, T, ID, f, form)
#define BROW_J3_XLDA(S, group, name, style)
#define BENCH_J3_XDA(S, T, ID, f, form) \
	SCALAR_CASE(ID, T, T J[3][7]; f(q, J, x, y, z, DIR_##form, th); sum += q[0] + J[1][4])
#define BATCH_J3_XDA(S, T, ID, f, form)
#define BROW_J3_XDA(S, group, name, style)
#define BENCH_D4_LDA(S, T, ID, f, form) SCALAR_CASE(ID, T, f(m, a, b, c, DIR_##form, th); sum += m[0][1] + m[2][3])
#define BATCH_D4_LDA(S, T, ID, f, form)
#define BROW_D4_LDA(S, group, name, style)
/* angles in degrees: the same calls (theta is a number of degrees) */
#define BENCH_M4_LDG BENCH_M4_LDA
#define BENCH_P3_XLDG BENCH_P3_XLDA
#define BENCH_M3_DG BENCH_M3_DA
#define BENCH_P3_XDG BENCH_P3_XDA
#define BENCH_M4_G BENCH_M4_A
#define BENCH_M4_GGG BENCH_M4_AAA
#define BENCH_SOA_LDA(S, T, ID, f, form)
#define CASE_D(name, style, sym, sig, ret, form) BENCH_##sig(, double, CASE_ID(, style, name), sym, form)
#define CASE_F(name, style, sym, sig, ret, form) BENCH_##sig(f, float, CASE_ID(f, style, name), CAT(sym, f), form)
#define CASE_L(name, style, sym, sig, ret, form) BENCH_##sig(l, long double, CASE_ID(l, style, name), CAT(sym, l), form)
AXISROT_CATALOG(CASE_D)
AXISROT_CATALOG(CASE_F)
AXISROT_CATALOG(CASE_L)
SCALAR_CASE(floor_sincos, double, sum += sin(th) + cos(th))
SCALAR_CASE(floor_sincosf, float, sum += sinf(th) + cosf(th))
SCALAR_CASE(floor_sincosl, long double, sum += sinl(th) + cosl(th))
/* the accurate style's double-word sin and cos in double (gen/dd.c), and
   the fast style's own (gen/fast-trig.c), its polynomials by fma,
   compiled as the library compiles its double-word and fast functions:
   for AVX-512, for AVX2 with FMA and for the baseline, chosen at load
   time */
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__) && defined(__linux__)
#define BENCH_CLONES __attribute__((target_clones("arch=x86-64-v4", "arch=x86-64-v3", "default"), \
	optimize("no-tree-slp-vectorize", "fp-contract=off")))
#else
#define BENCH_CLONES
#endif
BENCH_CLONES SCALAR_CASE(fast_sincos, double, bft__sc r = bft__sincos(th); sum += r.s + r.c)
BENCH_CLONES SCALAR_CASE(dd_sincos, double, bdd__dd_sc r = bdd__dd_sincos(th); sum += r.s.hi + r.c.hi + (r.s.lo + r.c.lo))
/* SLEEF's scalar sincos (1.0 ulp), the candidate replacement for libm's */
SCALAR_CASE(sleef_sincos, double, Sleef_double2 r = Sleef_sincos_u10(th); sum += r.x + r.y)
SCALAR_CASE(sleef_sincosf, float, Sleef_float2 r = Sleef_sincosf_u10(th); sum += r.x + r.y)

/* the peers */
SCALAR_CASE(peer_rodrigues_d, double, peer_rodrigues(m, a, b, c, u, v, w, th); sum += m[0][0] + m[2][3])
SCALAR_CASE(peer_product_d, double, peer_product(m, a, b, c, du, dv, dw, th); sum += m[0][0] + m[2][3])
SCALAR_CASE(peer_eigen_d, double, peer_eigen_line(m, a, b, c, u, v, w, th); sum += m[0][0] + m[2][3])
SCALAR_CASE(peer_glm_d, double, peer_glm_line(m, a, b, c, u, v, w, th); sum += m[0][0] + m[2][3])
SCALAR_CASE(peer_eigen_axis_d, double, peer_eigen_axis(m3, u, v, w, th); sum += m3[0][0] + m3[2][1])
SCALAR_CASE(peer_eigen_f, float, peer_eigen_linef(m, a, b, c, u, v, w, th); sum += m[0][0] + m[2][3])
SCALAR_CASE(peer_glm_f, float, peer_glm_linef(m, a, b, c, u, v, w, th); sum += m[0][0] + m[2][3])
static void peer_cglm_f(size_t iters)
{
	double sum = 0;
	for (size_t k = 0; k < iters; k++) {
		const input_t *p = &inputs[k & (NIN - 1)];
		mat4 m;
		vec3 pivot = {(float)p->a, (float)p->b, (float)p->c}, axis = {(float)p->u, (float)p->v, (float)p->w};
		glm_rotate_atm(m, pivot, (float)p->theta, axis);
		sum += m[0][0] + m[3][2];
	}
	checksum += sum;
}

/* ----------------------------------------------------------- the batches */

static size_t batch_n;
static void *buf_in, *buf_out, *buf_x, *buf_y, *buf_z;

/* the batch functions of the catalog, about one line, and the floors */
#define BATCH_AOS_LDA(S, T, ID, f, form)                                                         \
	static void ID(size_t iters)                                                             \
	{                                                                                        \
		for (size_t k = 0; k < iters; k++)                                               \
			(void)f((T (*)[3])buf_out, (const T (*)[3])buf_in, batch_n, 1, 2, 3, (T)0.48, \
				(T)0.6, (T)0.64, (T)0.3);                                        \
		checksum += ((T *)buf_out)[batch_n];                                             \
	}
#define BATCH_SOA_LDA(S, T, ID, f, form)                                                         \
	static void ID(size_t iters)                                                             \
	{                                                                                        \
		for (size_t k = 0; k < iters; k++)                                               \
			(void)f((T *)buf_x, (T *)buf_y, (T *)buf_z, batch_n, 1, 2, 3, (T)0.48,    \
				(T)0.6, (T)0.64, (T)0.3);                                        \
		checksum += ((T *)buf_x)[batch_n / 2];                                           \
	}
#define BATCH_M4_LDA(S, T, ID, f, form)
#define BATCH_M4_LQA(S, T, ID, f, form)
#define BATCH_M3_DA(S, T, ID, f, form)
#define BATCH_P3_XLDA(S, T, ID, f, form)
#define BATCH_P3_XDA(S, T, ID, f, form)
#define BATCH_M4_A(S, T, ID, f, form)
#define BATCH_M4_AAA(S, T, ID, f, form)
#define BATCH_M4_L(S, T, ID, f, form)
#define BATCH_M4_D(S, T, ID, f, form)
#define BATCH_M4_LDG BATCH_M4_LDA
#define BATCH_P3_XLDG BATCH_P3_XLDA
#define BATCH_M3_DG BATCH_M3_DA
#define BATCH_P3_XDG BATCH_P3_XDA
#define BATCH_M4_G BATCH_M4_A
#define BATCH_M4_GGG BATCH_M4_AAA
#define BATCH_D(name, style, sym, sig, ret, form) BATCH_##sig(, double, CASE_ID(, style, name), sym, form)
#define BATCH_F(name, style, sym, sig, ret, form) BATCH_##sig(f, float, CASE_ID(f, style, name), CAT(sym, f), form)
AXISROT_CATALOG(BATCH_D)
AXISROT_CATALOG(BATCH_F)

#define BATCH_CASES(S, T)                                                                        \
	static void batch_memcpy##S(size_t iters)                                                 \
	{                                                                                         \
		for (size_t k = 0; k < iters; k++) {                                              \
			memcpy(buf_out, buf_in, batch_n * 3 * sizeof(T));                          \
			((T *)buf_in)[k % batch_n] += 1;                                           \
		}                                                                                 \
		checksum += ((T *)buf_out)[batch_n];                                              \
	}                                                                                         \
	static void batch_plain##S(size_t iters)                                                  \
	{                                                                                         \
		T m[4][4];                                                                        \
		axisrot_line_matrix_unit##S(m, 1, 2, 3, (T)0.48, (T)0.6, (T)0.64, (T)0.3);         \
		for (size_t k = 0; k < iters; k++) {                                              \
			const T (*in)[3] = (const T (*)[3])buf_in;                                 \
			T (*out)[3] = (T (*)[3])buf_out;                                           \
			for (size_t i = 0; i < batch_n; i++) {                                     \
				T x = in[i][0], y = in[i][1], z = in[i][2];                        \
				out[i][0] = m[0][0] * x + m[0][1] * y + m[0][2] * z + m[0][3];     \
				out[i][1] = m[1][0] * x + m[1][1] * y + m[1][2] * z + m[1][3];     \
				out[i][2] = m[2][0] * x + m[2][1] * y + m[2][2] * z + m[2][3];     \
			}                                                                         \
		}                                                                                 \
		checksum += ((T *)buf_out)[batch_n];                                              \
	}

BATCH_CASES(, double)
BATCH_CASES(f, float)

static void batch_cglm(size_t iters)
{
	for (size_t k = 0; k < iters; k++) {
		mat4 m;
		vec3 pivot = {1, 2, 3}, axis = {0.48f, 0.6f, 0.64f};
		const float (*in)[3] = (const float (*)[3])buf_in;
		float (*out)[3] = (float (*)[3])buf_out;
		glm_rotate_atm(m, pivot, 0.3f, axis);
		for (size_t i = 0; i < batch_n; i++)
			glm_mat4_mulv3(m, (float *)in[i], 1, out[i]);
	}
	checksum += ((float *)buf_out)[batch_n];
}

/* --------------------------------------------------------------- timing */

typedef struct {
	const char *name, *group;
	body_fn body;
	double median, lo, hi;      /* ns per call */
} result_t;

static int cmp_double(const void *x, const void *y)
{
	double a = *(const double *)x, b = *(const double *)y;
	return (a > b) - (a < b);
}

/* median, 10th and 90th percentile of reps timings t (ns per call) */
static void summarize(result_t *r, double *t, int reps)
{
	qsort(t, (size_t)reps, sizeof t[0], cmp_double);
	r->median = t[reps / 2];
	r->lo = t[reps / 10];
	r->hi = t[reps - 1 - reps / 10];
}

/* ns per call of one call of a case's body, iters calls timed at once */
static double time_once(const result_t *r, size_t iters)
{
	double t0 = now_ns();
	r->body(iters);
	return (now_ns() - t0) / (double)iters;
}

/* REPS timings of iters calls */
#define MAX_REPS 256
static void measure(result_t *r, size_t iters, int reps)
{
	double t[MAX_REPS];
	if (reps > MAX_REPS)
		reps = MAX_REPS;
	r->body(iters < 8 ? iters : 8);     /* warm up */
	for (int k = 0; k < reps; k++)
		t[k] = time_once(r, iters);
	summarize(r, t, reps);
}

/* The same for n cases, their timings taken in turn, one of each case a
   round: a load that comes and goes on a shared machine falls on every
   case alike, the floors included, so that the ratios hold. */
static void measure_all(result_t *r, size_t n, size_t iters, int reps)
{
	double *t = malloc(n * (size_t)reps * sizeof *t);
	if (!t) {
		fputs("axisrot-bench: out of memory\n", stderr);
		exit(1);
	}
	for (size_t k = 0; k < n; k++)
		r[k].body(iters < 8 ? iters : 8);     /* warm up */
	for (int j = 0; j < reps; j++) {
		if (reps > 3)
			fprintf(stderr, "axisrot-bench: round %d of %d\n", j + 1, reps);
		for (size_t k = 0; k < n; k++)
			t[k * (size_t)reps + (size_t)j] = time_once(&r[k], iters);
	}
	for (size_t k = 0; k < n; k++)
		summarize(&r[k], t + k * (size_t)reps, reps);
	free(t);
}

#define R(name, group) {#name, group, name, 0, 0, 0}
#define NAME_accurate(name) #name
#define NAME_paper(name) "paper_" #name
#define NAME_fast(name) "fast_" #name
#define STR_(x) #x
#define STR(x) STR_(x)
#define ROW_SCALAR(S, group, name, style) {NAME_##style(name) STR(S), group, CASE_ID(S, style, name), 0, 0, 0},
#define ROW_M4_LDA ROW_SCALAR
#define ROW_M4_LQA ROW_SCALAR
#define ROW_M3_DA ROW_SCALAR
#define ROW_P3_XLDA ROW_SCALAR
#define ROW_P3_XDA ROW_SCALAR
#define ROW_M4_A ROW_SCALAR
#define ROW_M4_AAA ROW_SCALAR
#define ROW_M4_L ROW_SCALAR
#define ROW_M4_D ROW_SCALAR
#define ROW_J3_XLDA ROW_SCALAR
#define ROW_J3_XDA ROW_SCALAR
#define ROW_D4_LDA ROW_SCALAR
#define ROW_M4_LDG ROW_M4_LDA
#define ROW_P3_XLDG ROW_P3_XLDA
#define ROW_M3_DG ROW_M3_DA
#define ROW_P3_XDG ROW_P3_XDA
#define ROW_M4_G ROW_M4_A
#define ROW_M4_GGG ROW_M4_AAA
#define ROW_AOS_LDA(S, group, name, style)
#define ROW_SOA_LDA(S, group, name, style)
#define ROW_D(name, style, sym, sig, ret, form) ROW_##sig(, "double", name, style)
#define ROW_F(name, style, sym, sig, ret, form) ROW_##sig(f, "float", name, style)
#define ROW_L(name, style, sym, sig, ret, form) ROW_##sig(l, "long double", name, style)

static result_t scalars[] = {
	R(floor_sincos, "double"), R(fast_sincos, "double"), R(dd_sincos, "double"), R(sleef_sincos, "double"),
	AXISROT_CATALOG(ROW_D)
	R(peer_eigen_d, "double"), R(peer_glm_d, "double"), R(peer_eigen_axis_d, "double"),
	R(peer_rodrigues_d, "double"), R(peer_product_d, "double"),
	R(floor_sincosf, "float"), R(sleef_sincosf, "float"), AXISROT_CATALOG(ROW_F)
	R(peer_cglm_f, "float"), R(peer_eigen_f, "float"), R(peer_glm_f, "float"),
	R(floor_sincosl, "long double"), AXISROT_CATALOG(ROW_L)
};

#define BROW_BATCH(S, group, name, style) {NAME_##style(name), group, CASE_ID(S, style, name)},
#define BROW_AOS_LDA BROW_BATCH
#define BROW_SOA_LDA BROW_BATCH
#define BROW_M4_LDA(S, group, name, style)
#define BROW_M4_LQA(S, group, name, style)
#define BROW_M3_DA(S, group, name, style)
#define BROW_P3_XLDA(S, group, name, style)
#define BROW_P3_XDA(S, group, name, style)
#define BROW_M4_A(S, group, name, style)
#define BROW_M4_AAA(S, group, name, style)
#define BROW_M4_L(S, group, name, style)
#define BROW_M4_D(S, group, name, style)
#define BROW_M4_LDG BROW_M4_LDA
#define BROW_P3_XLDG BROW_P3_XLDA
#define BROW_M3_DG BROW_M3_DA
#define BROW_P3_XDG BROW_P3_XDA
#define BROW_M4_G BROW_M4_A
#define BROW_M4_GGG BROW_M4_AAA
#define BROW_D(name, style, sym, sig, ret, form) BROW_##sig(, "double", name, style)
#define BROW_F(name, style, sym, sig, ret, form) BROW_##sig(f, "float", name, style)

typedef struct {
	result_t r[96];
	int n;
	size_t points;
} batch_t;

static void run_batch(batch_t *b, size_t n, int reps)
{
	static const struct {
		const char *name, *group;
		body_fn body;
	} cases[] = {
		{"memcpy", "double", batch_memcpy}, AXISROT_CATALOG(BROW_D)
		{"plain 3x4 loop", "double", batch_plain},
		{"memcpy", "float", batch_memcpyf}, AXISROT_CATALOG(BROW_F)
		{"plain 3x4 loop", "float", batch_plainf}, {"cglm rotate_atm + mat4_mulv3", "float", batch_cglm},
	};
	size_t bytes = n * 3 * sizeof(double);
	buf_in = malloc(bytes), buf_out = malloc(bytes);
	buf_x = malloc(bytes / 3), buf_y = malloc(bytes / 3), buf_z = malloc(bytes / 3);
	if (!buf_in || !buf_out || !buf_x || !buf_y || !buf_z) {
		fprintf(stderr, "axisrot-bench: out of memory\n");
		exit(1);
	}
	batch_n = n;
	b->points = n;
	b->n = 0;
	for (size_t k = 0; k < sizeof cases / sizeof cases[0]; k++) {
		result_t *r = &b->r[b->n++];
		/* fresh data of the precision, touched before timing */
		for (size_t i = 0; i < 3 * n; i++) {
			if (!strcmp(cases[k].group, "double"))
				((double *)buf_in)[i] = uniform(-10, 10);
			else
				((float *)buf_in)[i] = (float)uniform(-10, 10);
		}
		memset(buf_out, 0, bytes);
		for (size_t i = 0; i < n; i++) {
			if (!strcmp(cases[k].group, "double"))
				((double *)buf_x)[i] = ((double *)buf_y)[i] = ((double *)buf_z)[i] = uniform(-10, 10);
			else
				((float *)buf_x)[i] = ((float *)buf_y)[i] = ((float *)buf_z)[i] = (float)uniform(-10, 10);
		}
		r->name = cases[k].name;
		r->group = cases[k].group;
		r->body = cases[k].body;
		measure(r, 1, reps);
	}
	free(buf_in), free(buf_out), free(buf_x), free(buf_y), free(buf_z);
}

static const result_t *find(const char *name)
{
	for (size_t k = 0; k < sizeof scalars / sizeof scalars[0]; k++)
		if (!strcmp(scalars[k].name, name))
			return &scalars[k];
	return NULL;
}

static const result_t *find_batch(const batch_t *b, const char *name, const char *group)
{
	for (int k = 0; k < b->n; k++)
		if (!strcmp(b->r[k].name, name) && !strcmp(b->r[k].group, group))
			return &b->r[k];
	return NULL;
}

/* A batch against memcpy: the ratio of their 10th percentiles.  From
   memory, memcpy's timings on this machine vary widely, from run to run and
   within one (at n = 1e7, 9.7 to 15.7 ms in five runs), the batches' far
   less: the fast end of each is what each can do. */
static double batch_ratio(const result_t *f, const result_t *m)
{
	return f->lo / m->lo;
}

static void machine(char *buf, size_t size)
{
	FILE *f = fopen("/proc/cpuinfo", "r");
	char line[256];
	snprintf(buf, size, "unknown CPU");
	while (f && fgets(line, sizeof line, f))
		if (!strncmp(line, "model name", 10)) {
			char *p = strchr(line, ':');
			if (p) {
				p[strcspn(p, "\n")] = 0;
				snprintf(buf, size, "%s", p + 2);
			}
			break;
		}
	if (f)
		fclose(f);
}

/* The plot of speed against accuracy (make bench: docs/performance.svg):
   the 4x4 matrix about a line in double and float, each style and peer,
   its median ns here beside its normwise maximum over every domain of the
   audit (docs/accuracy-maxima.tsv, written by make audit). */
static const struct {
	const char *id, *type, *style, *name, *label;
} plotted[] = {
	{"line_matrix", "double", "accurate", "line_matrix", "accurate"},
	{"fast_line_matrix", "double", "fast", "line_matrix", "fast"},
	{"paper_line_matrix", "double", "paper", "line_matrix", "paper"},
	{"line_matrix_unit", "double", "accurate", "line_matrix_unit", "accurate, unit"},
	{"fast_line_matrix_unit", "double", "fast", "line_matrix_unit", "fast, unit"},
	{"paper_line_matrix_unit", "double", "paper", "line_matrix_unit", "paper, unit"},
	{"peer_eigen_d", "double", "peer", "peer: Eigen 3.4, Translation * AngleAxis * Translation", "Eigen"},
	{"peer_glm_d", "double", "peer", "peer: GLM 0.9.9, translate * rotate * translate", "GLM"},
	{"peer_rodrigues_d", "double", "peer", "peer (hand-written): Rodrigues, p - R p (Gohlke)", "Gohlke (hand-written)"},
	{"line_matrixf", "float", "accurate", "line_matrix", "accurate"},
	{"fast_line_matrixf", "float", "fast", "line_matrix", "fast"},
	{"paper_line_matrixf", "float", "paper", "line_matrix", "paper"},
	{"line_matrix_unitf", "float", "accurate", "line_matrix_unit", "accurate, unit"},
	{"fast_line_matrix_unitf", "float", "fast", "line_matrix_unit", "fast, unit"},
	{"paper_line_matrix_unitf", "float", "paper", "line_matrix_unit", "paper, unit"},
	{"peer_cglm_f", "float", "peer", "peer: cglm 0.8, glm_rotate_atm", "cglm"},
	{"peer_eigen_f", "float", "peer", "peer: Eigen 3.4, float", "Eigen"},
	{"peer_glm_f", "float", "peer", "peer: GLM 0.9.9, float", "GLM"},
};

/* the audit's maximum for a subject, or -1 */
static double audit_max(const char *file, const char *type, const char *style, const char *name)
{
	char line[512];
	double v = -1;
	FILE *f = fopen(file, "r");
	if (!f)
		return -1;
	while (fgets(line, sizeof line, f)) {
		char *fields[4], *p = line;
		int n = 0;
		if (line[0] == '#')
			continue;
		line[strcspn(line, "\n")] = 0;
		while (n < 4 && p) {
			fields[n++] = p;
			p = strchr(p, '\t');
			if (p)
				*p++ = 0;
		}
		if (n == 4 && !strcmp(fields[0], type) && !strcmp(fields[1], style) && !strcmp(fields[2], name)) {
			v = strtod(fields[3], NULL);
			break;
		}
	}
	fclose(f);
	return v;
}

/* label, type, ns, ulps: one line a subject the audit measured */
static int write_plot_data(const char *file, const char *maxima)
{
	FILE *f = fopen(file, "w");
	int n = 0;
	if (!f)
		return 0;
	for (size_t i = 0; i < sizeof plotted / sizeof plotted[0]; i++) {
		const result_t *r = find(plotted[i].id);
		double u = audit_max(maxima, plotted[i].type, plotted[i].style, plotted[i].name);
		if (!r || u < 0)
			continue;
		fprintf(f, "%s\t%s\t%.2f\t%.3g\n", plotted[i].label, plotted[i].type, r->median, u);
		n++;
	}
	if (fclose(f) != 0 || n == 0) {
		fprintf(stderr, "axisrot-bench: no subject of the plot is in %s (run make audit)\n", maxima);
		return 0;
	}
	return 1;
}

/* A goal's row: the ratio to two decimals, or three where two would show
   it equal to the limit it misses or meets */
static void goal(FILE *out, const char *what, double ratio, double limit, const char *against)
{
	int digits = fabs(round(ratio * 100) - round(limit * 100)) < 0.5 ? 3 : 2;
	fprintf(out, "| %s | %.*f× %s | ≤ %.2f× | %s |\n", what, digits, ratio, against, limit,
		ratio <= limit ? "met" : "missed");
}

int main(int argc, char **argv)
{
	const char *md = NULL, *maxima = NULL, *plot = NULL;
	FILE *out;
	int reps;
	batch_t small, large;
	char cpu[160];
	for (int i = 1; i < argc; i++) {
		if (!strcmp(argv[i], "--quick"))
			quick = 1;
		else if (!strcmp(argv[i], "--markdown") && i + 1 < argc)
			md = argv[++i];
		else if (!strcmp(argv[i], "--plot") && i + 2 < argc)
			maxima = argv[i + 1], plot = argv[i + 2], i += 2;
		else {
			fprintf(stderr, "usage: axisrot-bench [--quick] [--markdown FILE] [--plot MAXIMA DATA]\n"
				"  --plot: the audit's maxima (docs/accuracy-maxima.tsv) joined with the timings into\n"
				"          DATA, for build-aux/performance.gp\n");
			return 2;
		}
	}
	make_inputs();
	reps = quick ? 3 : 21;
	measure_all(scalars, sizeof scalars / sizeof scalars[0], quick ? 2000 : 200000, reps);
	run_batch(&small, 1000, quick ? 3 : 201);
	run_batch(&large, quick ? 100000 : 10000000, quick ? 3 : 9);

	machine(cpu, sizeof cpu);
	out = md ? fopen(md, "w") : stdout;
	if (!out) {
		fprintf(stderr, "axisrot-bench: cannot write %s\n", md);
		return 1;
	}
	fprintf(out, "<!-- Written by `make bench` (build/axisrot-bench --markdown docs/performance.md); "
		"timings differ from run to run. -->\n");
	fprintf(out, "# Performance\n\n");
	fprintf(out, "Measured in one run on %s (%ld cores online), compiled by gcc %s with the "
		"default flags (`-O2`, ISO C11, no `-march`; the batch functions also carry AVX2 "
		"and AVX-512 clones, chosen at load time). Each figure is the median of %d timings "
		"of the same loop, with the 10th–90th percentile beside it; the machine is shared, so "
		"read the ratios, which are measured side by side: the calls' timings in rounds, one "
		"of each function and floor a round, so that a passing load weighs on all alike. "
		"Checksum of every result: %.17g.\n\n",
		cpu, sysconf(_SC_NPROCESSORS_ONLN), __VERSION__, reps, checksum);

	fprintf(out, "## Goals\n\n| goal | measured | target | |\n|---|---|---|---|\n");
	{
		const result_t *f = find("floor_sincos"), *cg = find("peer_cglm_f");
		const result_t *lb, *la;
		goal(out, "`axisrot_fast_line_matrix_unit`", find("fast_line_matrix_unit")->median / f->median, 1.3, "sin/cos");
		goal(out, "`axisrot_fast_line_matrix`", find("fast_line_matrix")->median / f->median, 1.6, "sin/cos");
		goal(out, "`axisrot_fast_line_matrix_unitf`", find("fast_line_matrix_unitf")->median / cg->median, 0.8,
		     "cglm `glm_rotate_atm`");
		goal(out, "`axisrot_fast_line_matrix_unit`", find("fast_line_matrix_unit")->median / find("peer_eigen_d")->median,
		     1.0, "Eigen");
		goal(out, "`axisrot_fast_line_matrix_unit`", find("fast_line_matrix_unit")->median / find("peer_glm_d")->median,
		     1.0, "GLM");
		goal(out, "`axisrot_fast_line_point`", find("fast_line_point")->median / f->median, 1.3, "sin/cos");
		goal(out, "`axisrot_fast_line_point_unit`", find("fast_line_point_unit")->median / f->median, 1.3, "sin/cos");
		goal(out, "`axisrot_fast_axis_matrix_unit`", find("fast_axis_matrix_unit")->median / f->median, 1.1, "sin/cos");
		goal(out, "`axisrot_line_matrix_unit` (accurate)", find("line_matrix_unit")->median / f->median, 2.5, "sin/cos");
		goal(out, "`axisrot_line_matrix` (accurate)", find("line_matrix")->median / f->median, 3.0, "sin/cos");
		la = find_batch(&large, "memcpy", "double");
		lb = find_batch(&large, "line_points_unit", "double");
		goal(out, "`axisrot_line_points_unit`, n = 1e7", batch_ratio(lb, la), 1.1, "memcpy");
		lb = find_batch(&large, "fast_line_points_unit", "double");
		goal(out, "`axisrot_fast_line_points_unit`, n = 1e7", batch_ratio(lb, la), 1.1, "memcpy");
		lb = find_batch(&large, "line_points", "double");
		goal(out, "`axisrot_line_points` (checked), n = 1e7", batch_ratio(lb, la), 1.6, "memcpy");
		lb = find_batch(&large, "fast_line_points", "double");
		goal(out, "`axisrot_fast_line_points` (checked), n = 1e7", batch_ratio(lb, la), 1.6, "memcpy");
		la = find_batch(&small, "memcpy", "double");
		lb = find_batch(&small, "line_points_unit", "double");
		goal(out, "`axisrot_line_points_unit`, n = 1e3", batch_ratio(lb, la), 2.0, "memcpy");
		lb = find_batch(&small, "fast_line_points_unit", "double");
		goal(out, "`axisrot_fast_line_points_unit`, n = 1e3", batch_ratio(lb, la), 2.0, "memcpy");
		lb = find_batch(&small, "fast_line_points_soa_unit", "double");
		goal(out, "`axisrot_fast_line_points_soa_unit`, n = 1e3", batch_ratio(lb, la), 1.5, "memcpy");
		lb = find_batch(&small, "line_points", "double");
		goal(out, "`axisrot_line_points` (checked), n = 1e3", batch_ratio(lb, la), 2.5, "memcpy");
		lb = find_batch(&small, "fast_line_points", "double");
		goal(out, "`axisrot_fast_line_points` (checked), n = 1e3", batch_ratio(lb, la), 2.5, "memcpy");
	}
	if (plot)
		fputs("\n## Speed against accuracy\n\n![ns per call against normwise max ulps](performance.svg)\n\n"
		      "The 4×4 matrix about a line, in double and float: each style's and each peer's median ns "
		      "per call in this run against its normwise maximum over every domain of the audit "
		      "(docs/accuracy.md, through docs/accuracy-maxima.tsv). Lower left is better.\n", out);

	{
		const char *groups[3] = {"double", "float", "long double"};
		const char *floors[3] = {"floor_sincos", "floor_sincosf", "floor_sincosl"};
		for (int g = 0; g < 3; g++) {
			const result_t *f = find(floors[g]);
			fprintf(out, "\n## %s: ns per call\n\n| function | median ns | 10%%–90%% | × sin/cos |\n|---|---|---|---|\n",
				groups[g]);
			for (size_t k = 0; k < sizeof scalars / sizeof scalars[0]; k++) {
				const result_t *r = &scalars[k];
				if (strcmp(r->group, groups[g]))
					continue;
				fprintf(out, "| %s%s%s | %.1f | %.1f–%.1f | %.2f |\n",
					strncmp(r->name, "floor", 5) && strncmp(r->name, "peer", 4) && strncmp(r->name, "sleef", 5) && strcmp(r->name, "fast_sincos") && strcmp(r->name, "dd_sincos") ? "`axisrot_" : "",
					!strcmp(r->name, "floor_sincos") || !strcmp(r->name, "floor_sincosf") || !strcmp(r->name, "floor_sincosl")
						? "one sin/cos of θ (the floor)"
						: !strcmp(r->name, "fast_sincos")
						? "the fast style's own sin/cos of θ (`gen/fast-trig.c`, inlined)"
						: !strcmp(r->name, "dd_sincos")
						? "the accurate style's double-word sin/cos of θ (`gen/dd.c`, inlined)"
						: !strcmp(r->name, "sleef_sincos") || !strcmp(r->name, "sleef_sincosf")
						? "SLEEF `Sleef_sincos(f)_u10`, scalar (a candidate floor)"
						: !strcmp(r->name, "peer_eigen_d") || !strcmp(r->name, "peer_eigen_f")
						? "peer: Eigen 3.4, `Translation * AngleAxis * Translation`"
						: !strcmp(r->name, "peer_eigen_axis_d") ? "peer: Eigen 3.4, `AngleAxisd::toRotationMatrix` (3×3)"
						: !strcmp(r->name, "peer_glm_d") || !strcmp(r->name, "peer_glm_f")
						? "peer: GLM 0.9.9, `translate * rotate * translate`"
						: !strcmp(r->name, "peer_rodrigues_d") ? "peer (hand-written, no library): Rodrigues, translation p − Rp (Gohlke's transformations.py)"
						: !strcmp(r->name, "peer_product_d") ? "peer (hand-written, no library): the seven step matrices multiplied numerically"
						: !strcmp(r->name, "peer_cglm_f") ? "peer: cglm 0.8, `glm_rotate_atm`" : r->name,
					strncmp(r->name, "floor", 5) && strncmp(r->name, "peer", 4) && strncmp(r->name, "sleef", 5) && strcmp(r->name, "fast_sincos") && strcmp(r->name, "dd_sincos") ? "`" : "",
					r->median, r->lo, r->hi, r->median / f->median);
			}
		}
	}
	for (int s = 0; s < 2; s++) {
		const batch_t *b = s ? &large : &small;
		fprintf(out, "\n## Batch, n = %zu points (%s)\n\n| function | type | median µs | 10%%–90%% | ns per point | × memcpy, 10%% |\n|---|---|---|---|---|---|\n",
			b->points, s ? "in memory" : "in cache");
		for (int k = 0; k < b->n; k++) {
			const result_t *r = &b->r[k], *m = find_batch(b, "memcpy", r->group);
			fprintf(out, "| %s | %s | %.1f | %.1f–%.1f | %.2f | %.2f |\n", r->name, r->group, r->median / 1e3,
				r->lo / 1e3, r->hi / 1e3, r->median / (double)b->points, batch_ratio(r, m));
		}
	}
	fprintf(out, "\n`memcpy` copies the same bytes (3n coordinates); the plain loop applies a 3×4 matrix "
		"(from `axisrot_line_matrix_unit`) to each point; cglm builds its 4×4 matrix with "
		"`glm_rotate_atm` and applies it with `glm_mat4_mulv3`. The checked batch functions (the "
		"names without `_unit`) first read every point to check it (bad input is reported before "
		"anything is written), so they read the input twice. The ratios to memcpy, here and in "
		"the goals, are of the 10th percentiles: from memory, memcpy's timings on this machine vary "
		"widely, from run to run and within one (at n = 1e7, 9.7 to 15.7 ms in five runs), the "
		"batches' far less (`fast_line_points_unit` 11.2 to 12.8 ms), and the fast end of each is "
		"what each can do; the ratios at n = 1e7 move with memcpy's.\n");
	fputs("\n## What bounds the goals that are missed\n\n"
	      "- The fast style: one sin and cos of θ/2 from its own helper (gen/fast-trig.c, inlined: "
	      "one reduction for both in plain double arithmetic, its polynomials and the reduction's "
	      "first steps by fma, proved within 0.89 ulp of 1; its "
	      "row above; those fmas, shortening the path every entry waits on, made the fast "
	      "functions 11 to 17% faster) and about 40 plain operations, a product and the sum that reads it one fma "
	      "(about 20 in the 4×4 matrix about a line: on this machine's cores, two fma pipes and two "
	      "more for additions, that moves the additions onto the multiplications' pipes, and it "
	      "made the unit forms 3 to 7% faster and the general ones 2% slower, measured against the "
	      "code without fma); every entry waits for the sine and cosine "
	      "(through K = 2 sin², S = 2 sin cos, the normalization and the products), so the "
	      "arithmetic cannot hide behind them, and the point functions add the point's products "
	      "on that path. Its accuracy (docs/accuracy.md) is that of plain arithmetic: with "
	      "sin and cos each within half an ulp and the rest exact, the 3×3 block "
	      "would be within about 0.5 ulp (sin and cos of θ) to 1.2 (of θ/2), and the translation "
	      "column within 1.2 (measured); each rounding of a product of magnitude up to 2‖P1‖ in "
	      "the translation adds up to an ulp of P1. An error-free evaluation of it (exact products "
	      "by fma, compensated sums) measured 2.8× one sin/cos for 1.2 ulps in the block and 2.4 "
	      "in the translation: no longer fast.\n"
	      "- `axisrot_line_matrix_unit` and `axisrot_line_matrix` (accurate): within 0.51 ulp "
	      "normwise in every domain (docs/accuracy.md), and that is what costs: every operation is "
	      "a double-word one (a two-sum is 6 additions, an exact product an fma and a "
	      "multiplication), about 70 of them per matrix, and its own double-word sin and cos of "
	      "θ/2 replace libm's.\n"
	      "- `axisrot_line_matrix` (general): in addition, the direction's normalization — a "
	      "double-word square root and two double-word divisions — and the checks of the inputs; "
	      "the direction scaling costs three multiplications (no libm call).\n"
	      "- The functions that return a status (the general forms) check their inputs behind one "
	      "test: the positions' magnitudes summed with q − q (0, or NaN) for every other input are "
	      "at most MAX/32, and |u| + |v| + |w| is not 0, only where every input is finite, no "
	      "position exceeds MAX/32 and the direction is not zero; only where the test fails do the "
	      "checks run one by one (gen/emit.c, print_quick_test). It has no product, which a "
	      "compiler that contracts would fuse with the sum. One by one in every call, the checks "
	      "took 14% of `axisrot_fast_line_point`'s time (42 operations and 18 branches). The "
	      "direction's scale, a power of two, is read from the bits of its largest component (with "
	      "frexp and ldexp, two libm calls, a caller's regenerated `fast_line_matrix` took a fifth "
	      "longer than the library's).\n", out);
	fputs("- The batch functions at n = 1e7: glibc's memcpy streams its stores past the cache, "
	      "while the rotation writes through it (each line read before it is written), and the "
	      "checked functions read the input a second time to validate it before writing "
	      "anything: 96 bytes of traffic per double point against memcpy's 48 to 72. The "
	      "unchecked `_unit` forms and, in place, `line_points_soa_unit` are the ones to compare "
	      "with memcpy. Past 4096 points the batches start their blocks of points on a 64-byte line of "
	      "the input (the points before it one by one): from malloc's arrays, at 16 mod 64, "
	      "blocks that straddled lines made `fast_line_points_unit` take 1.74 ns a point and "
	      "`fast_line_points_soa_unit` 1.01, on lines 1.14 to 1.21 and 0.76 to 0.78 (five runs; "
	      "memcpy 0.98 to 1.54). Streaming the batches' "
	      "stores too was measured on this machine: x86-64's movnti, 8 bytes a store, past 8 MiB "
	      "of output, was slower (`line_points_unit` 1.29× memcpy became 1.47×, and "
	      "`line_points_soa_unit` in place 0.90× became 1.38×); movntpd, 16 bytes a store, was 24% "
	      "slower at 1e6 points (24 MB), and in `fast_line_points_unit` past 64 MiB of output, "
	      "timed in turn with the plain stores at n = 1e7, from 8% slower to 8% faster from run to "
	      "run: within this machine's noise, so the batches write through the cache.\n"
	      "- At n = 1e3 the points are in L1, where memcpy runs at load/store bandwidth; the "
	      "paper style's 3 subtractions, 9 multiplications and 9 additions per point (the fast "
	      "style's: 3 subtractions, 3 multiplications, 6 fmas and 3 additions) are "
	      "vectorized (blocks of 8, of 16 in float, AVX-512 on this machine) but still take more than the copy: in "
	      "SoA, each array a vector load and store (1.5× memcpy), in AoS, whose blocks interleave "
	      "the three coordinates, also the shuffles that take them apart and put them back (other "
	      "block layouts, measured, were no faster). The accurate style's points are double-word "
	      "arithmetic (p − P1 three two-sums, R − I times it nine double-word products and six "
	      "sums, each coordinate rounded once: some 140 operations a point, vectorized the same "
	      "way), about four times the fast style's time in cache, and bound by that arithmetic "
	      "from memory too: about 2 ns a point at n = 1e7 as at 1e3 (1.8 times the fast style's). "
	      "float is "
	      "computed in double (for its accuracy), so it converts every coordinate twice.\n"
	      "- This machine runs the AVX-512 clones; the AVX2 ones are what most desktops run. "
	      "Timed by calling each clone directly (n = 1e3, in L1), until blocks of points were "
	      "read and written in place they were far slower: gcc 12, tuned generic for AVX2, "
	      "copied each block into a local array in 16-byte moves and read the copy in 32-byte "
	      "loads, which wait for both stores (no store forwarding). `fast_line_points_soa_unit`'s "
	      "AVX2 clone took 1.93 ns a point, now 0.39 (its AVX-512 clone 0.27, now 0.23), "
	      "`paper_line_points_soa_unitf`'s 2.20, now 0.22, `fast_line_points_unit`'s 1.10, now "
	      "0.75; the same bits.\n", out);
	if (md)
		fclose(out);
	if (plot && !write_plot_data(plot, maxima))
		return 1;
	printf("axisrot-bench: checksum %.17g\n", checksum);
	return 0;
}
