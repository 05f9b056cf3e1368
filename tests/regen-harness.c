/* regen-harness -- a file that `axisrot-gen c` emitted in a caller's
   conventions, against the library, on seeded inputs (every coordinate
   below 2 in magnitude, a zero direction now and then).  Built by
   t-regen.sh with GENERATED (the file), PREFIX, STATUS_PREFIX, TYPE_ID (0
   double, 1 float, 2 long double),
   COLMAJOR, ROWVEC, PAPER, FORM (0 every function, 1 general, 2 unit), FMA,
   and SAMPLES (200 unless defined).
   Without FMA each entry must equal the library's bit for bit, stored
   where the conventions say; with FMA, within 8 ulps of the results'
   magnitude. */
#include <float.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "axisrot.h"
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
#if PAPER
#define LIB(name) CAT(CAT(axisrot_paper_, name), SFX)
#else
#define LIB(name) CAT(CAT(axisrot_, name), SFX)
#endif
#define STATUS(name) CAT(STATUS_PREFIX, name)

static int failures, checks;
static unsigned long long state = 20261212;

static T rnd(void)
{
	state = state * 6364136223846793005ULL + 1442695040888963407ULL;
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


static void pad3(T out[4][4], T in[3][3])
{
	for (int i = 0; i < 4; i++)
		for (int j = 0; j < 4; j++)
			out[i][j] = i < 3 && j < 3 ? in[i][j] : 0;
}

/* The batch functions on 13 points (a block of 8 and a remainder), as
   triples and as three arrays, against the library's. */
#define NB 13
static void compare_batch(int unit, T a, T b, T c, T u, T v, T w, T th)
{
	T in[NB][3], g[NB][3], l[NB][3], gx[NB], gy[NB], gz[NB], lx[NB], ly[NB], lz[NB];
	int sg = 0, sl = 0;
	for (int k = 0; k < NB; k++) {
		in[k][0] = gx[k] = lx[k] = rnd();
		in[k][1] = gy[k] = ly[k] = rnd();
		in[k][2] = gz[k] = lz[k] = rnd();
	}
#if FORM != 1
	if (unit) {
		GEN(line_points_unit)(g, (const T (*)[3])in, NB, a, b, c, u, v, w, th);
		LIB(line_points_unit)(l, (const T (*)[3])in, NB, a, b, c, u, v, w, th);
		GEN(line_points_soa_unit)(gx, gy, gz, NB, a, b, c, u, v, w, th);
		LIB(line_points_soa_unit)(lx, ly, lz, NB, a, b, c, u, v, w, th);
	}
#endif
#if FORM != 2
	if (!unit) {
		sg = GEN(line_points)(g, (const T (*)[3])in, NB, a, b, c, u, v, w, th);
		sl = LIB(line_points)(l, (const T (*)[3])in, NB, a, b, c, u, v, w, th);
		sg |= GEN(line_points_soa)(gx, gy, gz, NB, a, b, c, u, v, w, th);
		sl |= LIB(line_points_soa)(lx, ly, lz, NB, a, b, c, u, v, w, th);
	}
#endif
	for (int k = 0; k < NB; k++) {
		T gs[3], ls[3];
		gs[0] = gx[k], gs[1] = gy[k], gs[2] = gz[k];
		ls[0] = lx[k], ls[1] = ly[k], ls[2] = lz[k];
		compare_point(unit ? "line_points_unit" : "line_points", sg, sl, g[k], l[k]);
		compare_point(unit ? "line_points_soa_unit" : "line_points_soa", sg, sl, gs, ls);
	}
}

static void sample(int zero_direction)
{
	T a = rnd(), b = rnd(), c = rnd(), x = rnd(), y = rnd(), z = rnd(), th = rnd() * 3;
	T u = zero_direction ? 0 : rnd(), v = zero_direction ? 0 : rnd(), w = zero_direction ? 0 : rnd();
	T n = (T)sqrtl((long double)u * u + (long double)v * v + (long double)w * w);
	T uu = n ? u / n : 1, uv = n ? v / n : 0, uw = n ? w / n : 0;
	T g[4][4], l[4][4], g3[3][3], l3[3][3], pg[3], pl[3];
	int sg, sl;
	(void)g3; (void)l3; (void)pg; (void)pl; (void)sg; (void)sl; (void)uu; (void)uv; (void)uw;
#if FORM != 2
	sg = GEN(line_matrix)(g, a, b, c, u, v, w, th);
	sl = LIB(line_matrix)(l, a, b, c, u, v, w, th);
	compare4("line_matrix", sg, sl, g, l, 4);
	sg = GEN(line_point)(pg, x, y, z, a, b, c, u, v, w, th);
	sl = LIB(line_point)(pl, x, y, z, a, b, c, u, v, w, th);
	compare_point("line_point", sg, sl, pg, pl);
	sg = GEN(axis_matrix)(g3, u, v, w, th);
	sl = LIB(axis_matrix)(l3, u, v, w, th);
	pad3(g, g3);
	pad3(l, l3);
	compare4("axis_matrix", sg, sl, g, l, 3);
	sg = GEN(axis_point)(pg, x, y, z, u, v, w, th);
	sl = LIB(axis_point)(pl, x, y, z, u, v, w, th);
	compare_point("axis_point", sg, sl, pg, pl);
	sg = GEN(two_point_matrix)(g, a, b, c, a + u, b + v, c + w, th);
	sl = LIB(two_point_matrix)(l, a, b, c, a + u, b + v, c + w, th);
	compare4("two_point_matrix", sg, sl, g, l, 4);
	compare_batch(0, a, b, c, u, v, w, th);
#endif
#if FORM != 1
	if (!zero_direction) {
		GEN(line_matrix_unit)(g, a, b, c, uu, uv, uw, th);
		LIB(line_matrix_unit)(l, a, b, c, uu, uv, uw, th);
		compare4("line_matrix_unit", 0, 0, g, l, 4);
		GEN(line_point_unit)(pg, x, y, z, a, b, c, uu, uv, uw, th);
		LIB(line_point_unit)(pl, x, y, z, a, b, c, uu, uv, uw, th);
		compare_point("line_point_unit", 0, 0, pg, pl);
		GEN(axis_matrix_unit)(g3, uu, uv, uw, th);
		LIB(axis_matrix_unit)(l3, uu, uv, uw, th);
		pad3(g, g3);
		pad3(l, l3);
		compare4("axis_matrix_unit", 0, 0, g, l, 3);
		GEN(axis_point_unit)(pg, x, y, z, uu, uv, uw, th);
		LIB(axis_point_unit)(pl, x, y, z, uu, uv, uw, th);
		compare_point("axis_point_unit", 0, 0, pg, pl);
		compare_batch(1, a, b, c, uu, uv, uw, th);
	}
#endif
#if FORM == 0
	GEN(rx)(g, th); LIB(rx)(l, th); compare4("rx", 0, 0, g, l, 4);
	GEN(ry)(g, th); LIB(ry)(l, th); compare4("ry", 0, 0, g, l, 4);
	GEN(rz)(g, th); LIB(rz)(l, th); compare4("rz", 0, 0, g, l, 4);
	GEN(xyz)(g, a, b, c); LIB(xyz)(l, a, b, c); compare4("xyz", 0, 0, g, l, 4);
	GEN(zyx)(g, a, b, c); LIB(zyx)(l, a, b, c); compare4("zyx", 0, 0, g, l, 4);
#if !PAPER
	GEN(t_p1)(g, a, b, c); LIB(t_p1)(l, a, b, c); compare4("t_p1", 0, 0, g, l, 4);
	sg = GEN(t_xz)(g, u, v, w); sl = LIB(t_xz)(l, u, v, w); compare4("t_xz", sg, sl, g, l, 4);
	sg = GEN(t_z)(g, u, v, w); sl = LIB(t_z)(l, u, v, w); compare4("t_z", sg, sl, g, l, 4);
#endif
#endif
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
