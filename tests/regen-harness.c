/* SPDX-License-Identifier: MIT */
/* regen-harness -- a file that `axisrot-gen c` emitted in a caller's
   conventions, against the library, on seeded inputs (every coordinate
   below 2 in magnitude, a zero direction now and then).  Built by
   t-regen.sh with GENERATED (the file), PREFIX, STATUS_PREFIX, TYPE_ID (0
   double, 1 float, 2 long double),
   COLMAJOR, ROWVEC, STYLE (0 accurate, 1 paper, 2 fast, 3 all
   three), FORM (0 every function, 1 general, 2 unit), FMA,
   SAMPLES (200 unless defined) and EXTREME (inputs of every exponent, half
   the time).
   Without FMA each entry must equal the library's bit for bit, stored
   where the conventions say; with FMA, within 8 ulps of the results'
   magnitude. */
#include <float.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "axisrot.h"
#include "catalog.h"
#include GENERATED

#if TYPE_ID == 0
#define T double
#define SFX
#elif TYPE_ID == 1
#define T float
#define SFX f
#else
#define T long double
#define SFX l
#endif

#define CAT_(a, b) a##b
#define CAT(a, b) CAT_(a, b)
#define GEN(name) CAT(CAT(PREFIX, name), SFX)
#define STATUS(name) CAT(STATUS_PREFIX, name)

static int failures, checks;
static unsigned long long state = 20261212;

static T rnd(void)
{
	state = state * 6364136223846793005ULL + 1442695040888963407ULL;
#if EXTREME
	/* half the time of any binary exponent, subnormals and the largest
	   included (positions stay below MAX/32, where the checked functions
	   take them) */
	if (state >> 63) {
		int lo = TYPE_ID == 0 ? -1074 : TYPE_ID == 1 ? -149 : -16445;
		int hi = TYPE_ID == 0 ? 1016 : TYPE_ID == 1 ? 120 : 16376;
		long double m = (long double)((state >> 11) & 0xfffffffffffffULL) / 4503599627370496.0L + 1;
		int k = lo + (int)((state >> 20) % (unsigned long long)(hi - lo));
		return (T)(((state >> 10) & 1 ? -1 : 1) * ldexpl(m, k));
	}
#endif
	return (T)(((long double)(state >> 11) / 9007199254740992.0L) * 4 - 2);
}

static int same(T x, T y)
{
#if FMA
	/* fma rounds differently: within 8 ulps normwise (inputs are below 2
	   in magnitude, results below 8) */
	long double d = fabsl((long double)x - y), s = fabsl((long double)y);
	return x == y || d <= 8 * (s > 8 ? s : 8) * (sizeof(T) == sizeof(float) ? FLT_EPSILON
						    : sizeof(T) == sizeof(double) ? DBL_EPSILON : LDBL_EPSILON);
#else
	return x == y || (x != x && y != y);
#endif
}

/* stored cell (r, c) of the generated matrix holds, by the conventions:
   column-major stores S[c][r], row vectors S = M^T */
static T expected(T m[4][4], int r, int c)
{
	int sr = COLMAJOR ? c : r, sc = COLMAJOR ? r : c;
	return ROWVEC ? m[sc][sr] : m[sr][sc];
}

static void compare4(const char *fn, int sg, int sl, T g[4][4], T l[4][4], int n)
{
	checks++;
	if (sg != sl) {
		printf("%s: status %d, library %d\n", fn, sg, sl);
		failures++;
		return;
	}
	if (sg != 0)
		return;
	for (int r = 0; r < n; r++)
		for (int c = 0; c < n; c++)
			if (!same(g[r][c], expected(l, r, c))) {
				printf("%s: m[%d][%d] = %La, expected %La\n", fn, r, c, (long double)g[r][c],
				       (long double)expected(l, r, c));
				failures++;
				return;
			}
}

static void compare_point(const char *fn, int sg, int sl, const T g[3], const T l[3])
{
	checks++;
	if (sg != sl || (sg == 0 && (!same(g[0], l[0]) || !same(g[1], l[1]) || !same(g[2], l[2])))) {
		printf("%s: status %d (library %d), (%La, %La, %La) vs (%La, %La, %La)\n", fn, sg, sl,
		       (long double)g[0], (long double)g[1], (long double)g[2], (long double)l[0],
		       (long double)l[1], (long double)l[2]);
		failures++;
	}
}


/* n values in a row, as a point and its Jacobian are written */
static __attribute__((unused)) void compare_flat(const char *fn, int sg, int sl, const T *g, const T *l, int n)
{
	checks++;
	if (sg != sl) {
		printf("%s: status %d, library %d\n", fn, sg, sl);
		failures++;
		return;
	}
	for (int k = 0; sg == 0 && k < n; k++)
		if (!same(g[k], l[k])) {
			printf("%s: output %d = %La, expected %La\n", fn, k, (long double)g[k], (long double)l[k]);
			failures++;
			return;
		}
}

static void pad3(T out[4][4], T in[3][3])
{
	for (int i = 0; i < 4; i++)
		for (int j = 0; j < 4; j++)
			out[i][j] = i < 3 && j < 3 ? in[i][j] : 0;
}

/* Every function the file emits, from the catalog (tests/catalog.h): those
   of the style (STYLE) and the form (FORM) the options selected, each
   called with the sample's inputs by its signature's macro below, and
   compared with the library's. */
#if STYLE == 1 || STYLE == 3
#define IN_STYLE_paper(x) x
#else
#define IN_STYLE_paper(x)
#endif
#if STYLE == 2 || STYLE == 3
#define IN_STYLE_fast(x) x
#else
#define IN_STYLE_fast(x)
#endif
#if STYLE == 0 || STYLE == 3
#define IN_STYLE_accurate(x) x
#else
#define IN_STYLE_accurate(x)
#endif
/* STYLE 3: every style, emitted together, so named with their infixes */
#define INFIX_accurate
#if STYLE == 3
#define INFIX_paper paper_
#define INFIX_fast fast_
#else
#define INFIX_paper
#define INFIX_fast
#endif
#if FORM == 0
#define IN_FORM_none(x) x
#else
#define IN_FORM_none(x)
#endif
#if FORM != 2
#define IN_FORM_general(x) x
#else
#define IN_FORM_general(x)
#endif
#if FORM != 1
#define IN_FORM_unit(x) x
#else
#define IN_FORM_unit(x)
#endif
/* a status, or 0 for a function that returns none */
#define STATUS_int(call) (call)
#define STATUS_void(call) ((call), 0)
/* the direction the form takes */
#define U_general u, v, w
#define U_unit uu, uv, uw
#define U_none u, v, w
#define SKIP_general 0
#define SKIP_unit zero_direction
#define SKIP_none 0

#define LIB(sym) CAT(sym, SFX)
#define CALLS(name, sym, ret, form, G, L, ...)                                                     \
	int sg = STATUS_##ret(GEN(name)(G, __VA_ARGS__));                                          \
	int sl = STATUS_##ret(LIB(sym)(L, __VA_ARGS__))
#define CHECK_M4_LDA(name, sym, ret, form)                                                          \
	if (!SKIP_##form) {                                                                         \
		T g[4][4], l[4][4];                                                                 \
		CALLS(name, sym, ret, form, g, l, a, b, c, U_##form, th);                           \
		compare4(#name, sg, sl, g, l, 4);                                                    \
	}
#define CHECK_M4_LQA(name, sym, ret, form)                                                          \
	{                                                                                           \
		T g[4][4], l[4][4];                                                                 \
		CALLS(name, sym, ret, form, g, l, a, b, c, a + u, b + v, c + w, th);                \
		compare4(#name, sg, sl, g, l, 4);                                                    \
	}
#define CHECK_M3_DA(name, sym, ret, form)                                                           \
	if (!SKIP_##form) {                                                                         \
		T g3[3][3], l3[3][3], g[4][4], l[4][4];                                             \
		CALLS(name, sym, ret, form, g3, l3, U_##form, th);                                  \
		pad3(g, g3);                                                                        \
		pad3(l, l3);                                                                        \
		compare4(#name, sg, sl, g, l, 3);                                                    \
	}
#define CHECK_P3_XLDA(name, sym, ret, form)                                                         \
	if (!SKIP_##form) {                                                                         \
		T g[3] = {0}, l[3] = {0};                                                           \
		CALLS(name, sym, ret, form, g, l, x, y, z, a, b, c, U_##form, th);                  \
		compare_point(#name, sg, sl, g, l);                                                  \
	}
#define CHECK_P3_XDA(name, sym, ret, form)                                                          \
	if (!SKIP_##form) {                                                                         \
		T g[3] = {0}, l[3] = {0};                                                           \
		CALLS(name, sym, ret, form, g, l, x, y, z, U_##form, th);                           \
		compare_point(#name, sg, sl, g, l);                                                  \
	}
#define CHECK_M4_A(name, sym, ret, form)                                                            \
	{                                                                                           \
		T g[4][4], l[4][4];                                                                 \
		CALLS(name, sym, ret, form, g, l, th);                                              \
		compare4(#name, sg, sl, g, l, 4);                                                    \
	}
#define CHECK_M4_AAA(name, sym, ret, form)                                                          \
	{                                                                                           \
		T g[4][4], l[4][4];                                                                 \
		CALLS(name, sym, ret, form, g, l, a, b, c);                                         \
		compare4(#name, sg, sl, g, l, 4);                                                    \
	}
#define CHECK_M4_L CHECK_M4_AAA
/* a point and its Jacobian; the derivative of the matrix in theta */
#define CHECK_J3_XLDA(name, sym, ret, form)                                                         \
	{                                                                                           \
		T g[33] = {0}, l[33] = {0};                                                         \
		int sg = STATUS_##ret(GEN(name)(g, (T (*)[10])(g + 3), x, y, z, a, b, c, u, v, w, th)); \
		int sl = STATUS_##ret(LIB(sym)(l, (T (*)[10])(l + 3), x, y, z, a, b, c, u, v, w, th)); \
		compare_flat(#name, sg, sl, g, l, 33);                                               \
	}
#define CHECK_J3_XDA(name, sym, ret, form)                                                          \
	{                                                                                           \
		T g[24] = {0}, l[24] = {0};                                                         \
		int sg = STATUS_##ret(GEN(name)(g, (T (*)[7])(g + 3), x, y, z, u, v, w, th));         \
		int sl = STATUS_##ret(LIB(sym)(l, (T (*)[7])(l + 3), x, y, z, u, v, w, th));          \
		compare_flat(#name, sg, sl, g, l, 24);                                               \
	}
#define CHECK_D4_LDA CHECK_M4_LDA
/* angles in degrees: the same calls */
#define CHECK_M4_LDG CHECK_M4_LDA
#define CHECK_P3_XLDG CHECK_P3_XLDA
#define CHECK_M3_DG CHECK_M3_DA
#define CHECK_P3_XDG CHECK_P3_XDA
#define CHECK_M4_G CHECK_M4_A
#define CHECK_M4_GGG CHECK_M4_AAA
#define CHECK_M4_D(name, sym, ret, form)                                                            \
	{                                                                                           \
		T g[4][4], l[4][4];                                                                 \
		CALLS(name, sym, ret, form, g, l, u, v, w);                                         \
		compare4(#name, sg, sl, g, l, 4);                                                    \
	}
/* the batches on 13 points: a block of 8 and a remainder */
#define NB 13
#define CHECK_AOS_LDA(name, sym, ret, form)                                                         \
	if (!SKIP_##form) {                                                                         \
		T in[NB][3], g[NB][3], l[NB][3];                                                    \
		for (int k = 0; k < NB; k++)                                                        \
			in[k][0] = rnd(), in[k][1] = rnd(), in[k][2] = rnd();                       \
		CALLS(name, sym, ret, form, g, l, (const T (*)[3])in, NB, a, b, c, U_##form, th);   \
		for (int k = 0; k < NB; k++)                                                        \
			compare_point(#name, sg, sl, g[k], l[k]);                                   \
	}
#define CHECK_SOA_LDA(name, sym, ret, form)                                                         \
	if (!SKIP_##form) {                                                                         \
		T gx[NB], gy[NB], gz[NB], lx[NB], ly[NB], lz[NB];                                   \
		for (int k = 0; k < NB; k++)                                                        \
			gx[k] = lx[k] = rnd(), gy[k] = ly[k] = rnd(), gz[k] = lz[k] = rnd();        \
		int sg = STATUS_##ret(GEN(name)(gx, gy, gz, NB, a, b, c, U_##form, th));            \
		int sl = STATUS_##ret(LIB(sym)(lx, ly, lz, NB, a, b, c, U_##form, th));             \
		for (int k = 0; k < NB; k++) {                                                      \
			T gs[3] = {gx[k], gy[k], gz[k]}, ls[3] = {lx[k], ly[k], lz[k]};             \
			compare_point(#name, sg, sl, gs, ls);                                       \
		}                                                                                   \
	}
#define CHECK_NAMED(sig, name, sym, ret, form) CHECK_##sig(name, sym, ret, form)
#define CHECK(name, style, sym, sig, ret, form) \
	IN_STYLE_##style(IN_FORM_##form(CHECK_NAMED(sig, CAT(INFIX_##style, name), sym, ret, form)))

static void sample(int zero_direction)
{
	T a = rnd(), b = rnd(), c = rnd(), x = rnd(), y = rnd(), z = rnd(), th = rnd() * 3;
	T u = zero_direction ? 0 : rnd(), v = zero_direction ? 0 : rnd(), w = zero_direction ? 0 : rnd();
	T n = (T)sqrtl((long double)u * u + (long double)v * v + (long double)w * w);
	T uu = n ? u / n : 1, uv = n ? v / n : 0, uw = n ? w / n : 0;
	(void)uu, (void)uv, (void)uw, (void)x, (void)y, (void)z;
	AXISROT_CATALOG(CHECK)
}

#ifndef SAMPLES
#define SAMPLES 200
#endif

int main(void)
{
	for (long i = 0; i < SAMPLES; i++)
		sample(i % 50 == 49);
	printf("regen-harness %s: %d checks, %d failed\n", GENERATED, checks, failures);
	return failures != 0;
}
