/* SPDX-License-Identifier: MIT */
/* cases-body.h -- the author's test cases, for one precision.  Included by
   t-cases.c with T (the type), SFX(name) (name with the libm suffix), EPS
   (the type's epsilon), TNAME, COS and SIN (long double libm, for the
   expected values). */

/* A rotation of (x,y,z) by theta about the line through (a,b,c) along the
   unit <u,v,w>, and its expected image, computed from the elementary
   rotation it is (the axis is a coordinate axis). */
typedef struct {
	const char *name;
	long double x, y, z, a, b, c, u, v, w, theta;
} SFX(case_t);

/* the exact rotation about a coordinate axis, in long double */
static void SFX(expected)(long double out[3], const SFX(case_t) *k, T theta)
{
	long double p[3] = {k->x - k->a, k->y - k->b, k->z - k->c};
	long double cs = cosl((long double)theta), sn = sinl((long double)theta);
	long double q[3];
	int axis = k->u != 0 ? 0 : k->v != 0 ? 1 : 2;
	long double s = (axis == 0 ? k->u : axis == 1 ? k->v : k->w) > 0 ? 1 : -1;
	int i = (axis + 1) % 3, j = (axis + 2) % 3;
	sn *= s;
	q[axis] = p[axis];
	q[i] = p[i] * cs - p[j] * sn;
	q[j] = p[i] * sn + p[j] * cs;
	out[0] = q[0] + k->a;
	out[1] = q[1] + k->b;
	out[2] = q[2] + k->c;
}

static void SFX(check_point)(const char *fn, const SFX(case_t) *k, const T got[3],
			     long double bound)
{
	long double want[3], scale = 1;
	T theta = (T)k->theta;
	SFX(expected)(want, k, theta);
	for (int i = 0; i < 3; i++) {
		long double m = fabsl(want[i]);
		if (m > scale)
			scale = m;
	}
	for (int i = 0; i < 3; i++) {
		long double d = ulps_of(got[i], want[i], scale, EPS);
		if (!(d <= bound))
			ck_abort_msg("%s %s, case %s: component %d is %La, expected %La (%.2Lf ulps > %.1Lf);"
				     " x,y,z = %La %La %La, a,b,c = %La %La %La, u,v,w = %La %La %La, theta = %La",
				     TNAME, fn, k->name, i, (long double)got[i], want[i], d, bound,
				     k->x, k->y, k->z, k->a, k->b, k->c, k->u, k->v, k->w, (long double)theta);
	}
}

static void SFX(apply4)(T out[3], T m[4][4], T x, T y, T z)
{
	for (int i = 0; i < 3; i++)
		out[i] = m[i][0] * x + m[i][1] * y + m[i][2] * z + m[i][3];
}

static void SFX(apply3)(T out[3], T m[3][3], T x, T y, T z)
{
	for (int i = 0; i < 3; i++)
		out[i] = m[i][0] * x + m[i][1] * y + m[i][2] * z;
}

/* The Jacobian of the case (in both styles, direction of length 3)
   against central differences in MPFR: each column within bound ulps of
   its largest entry, or of 1 (x, y, z, P1), the largest magnitude s
   (theta) or s / 3 (u, v, w) if larger. */
static void SFX(check_jacobian)(const SFX(case_t) *k, T U, T V, T W)
{
	T x = (T)k->x, y = (T)k->y, z = (T)k->z, a = (T)k->a, b = (T)k->b, c = (T)k->c, th = (T)k->theta;
	T p[3], J[3][10];
	long double Jc[3][10], s = 1;
	int (*const f[2])(T[3], T[3][10], T, T, T, T, T, T, T, T, T, T) = {
		SFX(axisrot_line_point_jacobian), SFX(axisrot_fast_line_point_jacobian)};
	static const char *const names[2] = {"line_point_jacobian", "fast_line_point_jacobian"};
	const long double bounds[2] = {1, 4};
	ref_point_central(Jc, x, y, z, a, b, c, U, V, W, th);
	for (int st = 0; st < 2; st++) {
		ck_assert_int_eq(f[st](p, J, x, y, z, a, b, c, U, V, W, th), AXISROT_OK);
		for (int i = 0; i < 3; i++)
			s = fmaxl(s, fmaxl(fmaxl(fabsl((long double)p[i]), fabsl(k->a)), fmaxl(fabsl(k->b), fabsl(k->c))));
		for (int col = 0; col < 10; col++) {
			long double scale = col < 6 ? 1 : col < 9 ? s / 3 : s;
			for (int i = 0; i < 3; i++)
				scale = fmaxl(scale, fabsl(Jc[i][col]));
			for (int i = 0; i < 3; i++) {
				long double d = ulps_of(J[i][col], Jc[i][col], scale, EPS);
				if (!(d <= bounds[st]))
					ck_abort_msg("%s %s, case %s: J[%d][%d] = %La, central differences %La (%.2Lf ulps > %.0Lf)",
						     TNAME, names[st], k->name, i, col, (long double)J[i][col], Jc[i][col], d,
						     bounds[st]);
			}
		}
	}
}

/* Every function that can express the case, both styles. */
static void SFX(run_case)(const SFX(case_t) *k)
{
	T x = (T)k->x, y = (T)k->y, z = (T)k->z, a = (T)k->a, b = (T)k->b, c = (T)k->c;
	T u = (T)k->u, v = (T)k->v, w = (T)k->w, th = (T)k->theta;
	T m[4][4], m3[3][3], p[3], q[3];
	/* a direction of length 3: the general forms must not care */
	T U = 3 * u, V = 3 * v, W = 3 * w;
	const long double bound = 4;   /* ulps of the largest magnitude */

	SFX(check_jacobian)(k, U, V, W);
	ck_assert_int_eq(SFX(axisrot_line_matrix)(m, a, b, c, U, V, W, th), AXISROT_OK);
	SFX(apply4)(q, m, x, y, z);
	SFX(check_point)("line_matrix", k, q, bound);
	ck_assert_int_eq(SFX(axisrot_paper_line_matrix)(m, a, b, c, U, V, W, th), AXISROT_OK);
	SFX(apply4)(q, m, x, y, z);
	SFX(check_point)("paper_line_matrix", k, q, bound);
	SFX(axisrot_line_matrix_unit)(m, a, b, c, u, v, w, th);
	SFX(apply4)(q, m, x, y, z);
	SFX(check_point)("line_matrix_unit", k, q, bound);
	SFX(axisrot_paper_line_matrix_unit)(m, a, b, c, u, v, w, th);
	SFX(apply4)(q, m, x, y, z);
	SFX(check_point)("paper_line_matrix_unit", k, q, bound);

	ck_assert_int_eq(SFX(axisrot_line_point)(p, x, y, z, a, b, c, U, V, W, th), AXISROT_OK);
	SFX(check_point)("line_point", k, p, bound);
	ck_assert_int_eq(SFX(axisrot_paper_line_point)(p, x, y, z, a, b, c, U, V, W, th), AXISROT_OK);
	SFX(check_point)("paper_line_point", k, p, bound);
	SFX(axisrot_line_point_unit)(p, x, y, z, a, b, c, u, v, w, th);
	SFX(check_point)("line_point_unit", k, p, bound);
	SFX(axisrot_paper_line_point_unit)(p, x, y, z, a, b, c, u, v, w, th);
	SFX(check_point)("paper_line_point_unit", k, p, bound);

	/* P2 = P1 + s <u,v,w> with s a power of two above |P1|, so that P2 - P1
	   is exact: otherwise the direction itself is rounded */
	{
		long double big = fmaxl(fmaxl(fabsl(k->a), fabsl(k->b)), fabsl(k->c));
		T s = big > 1 ? (T)ldexpl(1, ilogbl(big) + 1) : 2;
		U = s * u, V = s * v, W = s * w;
	}
	ck_assert_int_eq(SFX(axisrot_two_point_matrix)(m, a, b, c, a + U, b + V, c + W, th), AXISROT_OK);
	SFX(apply4)(q, m, x, y, z);
	SFX(check_point)("two_point_matrix", k, q, bound);
	ck_assert_int_eq(SFX(axisrot_paper_two_point_matrix)(m, a, b, c, a + U, b + V, c + W, th),
			 AXISROT_OK);
	SFX(apply4)(q, m, x, y, z);
	SFX(check_point)("paper_two_point_matrix", k, q, bound);
	U = 3 * u, V = 3 * v, W = 3 * w;

	if (a == 0 && b == 0 && c == 0) {
		ck_assert_int_eq(SFX(axisrot_axis_matrix)(m3, U, V, W, th), AXISROT_OK);
		SFX(apply3)(q, m3, x, y, z);
		SFX(check_point)("axis_matrix", k, q, bound);
		ck_assert_int_eq(SFX(axisrot_paper_axis_matrix)(m3, U, V, W, th), AXISROT_OK);
		SFX(apply3)(q, m3, x, y, z);
		SFX(check_point)("paper_axis_matrix", k, q, bound);
		SFX(axisrot_axis_matrix_unit)(m3, u, v, w, th);
		SFX(apply3)(q, m3, x, y, z);
		SFX(check_point)("axis_matrix_unit", k, q, bound);
		SFX(axisrot_paper_axis_matrix_unit)(m3, u, v, w, th);
		SFX(apply3)(q, m3, x, y, z);
		SFX(check_point)("paper_axis_matrix_unit", k, q, bound);
		ck_assert_int_eq(SFX(axisrot_axis_point)(p, x, y, z, U, V, W, th), AXISROT_OK);
		SFX(check_point)("axis_point", k, p, bound);
		ck_assert_int_eq(SFX(axisrot_paper_axis_point)(p, x, y, z, U, V, W, th), AXISROT_OK);
		SFX(check_point)("paper_axis_point", k, p, bound);
		SFX(axisrot_axis_point_unit)(p, x, y, z, u, v, w, th);
		SFX(check_point)("axis_point_unit", k, p, bound);
		SFX(axisrot_paper_axis_point_unit)(p, x, y, z, u, v, w, th);
		SFX(check_point)("paper_axis_point_unit", k, p, bound);

		/* the elementary rotations about the positive axes */
		if (u + v + w == 1) {
			void (*elem)(T[4][4], T) = u ? SFX(axisrot_rx) : v ? SFX(axisrot_ry) : SFX(axisrot_rz);
			void (*pelem)(T[4][4], T) = u ? SFX(axisrot_paper_rx) : v ? SFX(axisrot_paper_ry)
						  : SFX(axisrot_paper_rz);
			elem(m, th);
			SFX(apply4)(q, m, x, y, z);
			SFX(check_point)("rx/ry/rz", k, q, bound);
			pelem(m, th);
			SFX(apply4)(q, m, x, y, z);
			SFX(check_point)("paper_rx/ry/rz", k, q, bound);
			SFX(axisrot_xyz)(m, u ? th : 0, v ? th : 0, w ? th : 0);
			SFX(apply4)(q, m, x, y, z);
			SFX(check_point)("xyz", k, q, bound);
			SFX(axisrot_zyx)(m, u ? th : 0, v ? th : 0, w ? th : 0);
			SFX(apply4)(q, m, x, y, z);
			SFX(check_point)("zyx", k, q, bound);
			SFX(axisrot_paper_xyz)(m, u ? th : 0, v ? th : 0, w ? th : 0);
			SFX(apply4)(q, m, x, y, z);
			SFX(check_point)("paper_xyz", k, q, bound);
			SFX(axisrot_paper_zyx)(m, u ? th : 0, v ? th : 0, w ? th : 0);
			SFX(apply4)(q, m, x, y, z);
			SFX(check_point)("paper_zyx", k, q, bound);
		}
	}
}

#define PI 3.14159265358979323846264338327950288L
static const SFX(case_t) SFX(cases)[] = {
	{"identity at 0", 1, 2, 3, 0.5L, -1, 2, 0, 0, 1, 0},
	{"x by pi/2", 1, 1, 0, 0, 0, 0, 1, 0, 0, PI / 2},
	{"x by -pi/2", 1, 1, 0, 0, 0, 0, 1, 0, 0, -PI / 2},
	{"x by pi", 1, 1, 0, 0, 0, 0, 1, 0, 0, PI},
	{"x by -pi", 1, 1, 0, 0, 0, 0, 1, 0, 0, -PI},
	{"x by pi/4", 1, 1, 0, 0, 0, 0, 1, 0, 0, PI / 4},
	{"x by -3pi/4", 1, 1, 0, 0, 0, 0, 1, 0, 0, -3 * PI / 4},
	{"y by 2pi", 1, 1, 0, 0, 0, 0, 0, 1, 0, 2 * PI},
	{"y by 12pi", 1, 1, 0, 0, 0, 0, 0, 1, 0, 12 * PI},
	{"y by pi", 1, 1, 0, 0, 0, 0, 0, 1, 0, PI},
	{"y by pi/2", 1, 1, 0, 0, 0, 0, 0, 1, 0, PI / 2},
	{"y by pi/4", 1, 1, 0, 0, 0, 0, 0, 1, 0, PI / 4},
	{"z by 2pi", 1, 1, 0, 0, 0, 0, 0, 0, 1, 2 * PI},
	{"z by pi", 1, 1, 0, 0, 0, 0, 0, 0, 1, PI},
	{"z by pi/2", 1, 1, 0, 0, 0, 0, 0, 0, 1, PI / 2},
	{"z by pi/4", 1, 1, 0, 0, 0, 0, 0, 0, 1, PI / 4},
	{"z by 3pi/4", 1, 1, 0, 0, 0, 0, 0, 0, 1, 3 * PI / 4},
	{"z by -3pi/4", 1, 1, 0, 0, 0, 0, 0, 0, 1, -3 * PI / 4},
	{"-x by pi/2", 1, 1, 0, 0, 0, 0, -1, 0, 0, PI / 2},
	{"-y by pi/3", 1, 1, 0, 0, 0, 0, 0, -1, 0, PI / 3},
	{"-z by 1", 1, 1, 0, 0, 0, 0, 0, 0, -1, 1},
	{"line y=1 by 2pi", 1, 2, 0, 0, 1, 0, 1, 0, 0, 2 * PI},
	{"line y=1 by pi", 1, 2, 0, 0, 1, 0, 1, 0, 0, PI},
	{"line y=1 by pi/2", 1, 2, 0, 0, 1, 0, 1, 0, 0, PI / 2},
	{"line y=1 by -pi/2", 1, 2, 0, 0, 1, 0, 1, 0, 0, -PI / 2},
	{"line y=1 by pi/4", 1, 2, 0, 0, 1, 0, 1, 0, 0, PI / 4},
	{"line far away", 1e8L + 1, 2e8L, -3e8L + 2, 1e8L, 2e8L, -3e8L, 0, 1, 0, 0.75L},
	/* the hand cases of the property suites */
	{"x by 0", 1, 1, 0, 0, 0, 0, 1, 0, 0, 0},
	{"-x by pi", 1, 1, 0, 0, 0, 0, -1, 0, 0, PI},
	{"-y by -pi/2", 1, 1, 0, 0, 0, 0, 0, -1, 0, -PI / 2},
	{"-z by 12pi", 1, 1, 0, 0, 0, 0, 0, 0, -1, 12 * PI},
	{"x by 1e-300", 0.5L, -2, 3, 0, 0, 0, 1, 0, 0, 1e-300L},
	{"y by a subnormal", 0.5L, -2, 3, 0, 0, 0, 0, 1, 0, 0x1p-1070L},
	{"z by 1e-12", 0.5L, -2, 3, 0, 0, 0, 0, 0, 1, 1e-12L},
	{"z by 1e10", 0.5L, -2, 3, 0, 0, 0, 0, 0, 1, 1e10L},
	{"-x by -1e10", 0.5L, -2, 3, 0, 0, 0, -1, 0, 0, -1e10L},
	{"far z line by pi/3", 1e8L + 1, -1e8L + 2, 5e7L + 3, 1e8L, -1e8L, 5e7L, 0, 0, 1, PI / 3},
	{"far -x line by -2", -3e8L, 1e8L - 0.5L, 2e8L + 0.25L, -3e8L, 1e8L, 2e8L, -1, 0, 0, -2},
	{"far y line by 1e-9", 1e8L + 4, 1e8L, 1e8L - 4, 1e8L, -2e8L, 1e8L, 0, 1, 0, 1e-9L},
};
