/* SPDX-License-Identifier: MIT */
/* status-body.h -- bad input for one precision: the status, and the output
   left untouched.  Included by t-status.c with T, SFX, TNAME, BIG (a
   finite value whose square overflows T's evaluation), TINY. */

#define SENTINEL ((T)-7.25)

static void SFX(fill)(T *x, int n)
{
	for (int i = 0; i < n; i++)
		x[i] = SENTINEL;
}

static void SFX(assert_untouched)(const T *x, int n, const char *fn, int pos, long double bad)
{
	for (int i = 0; i < n; i++)
		if (x[i] != SENTINEL)
			ck_abort_msg("%s %s: output %d written on bad input %La in argument %d",
				     TNAME, fn, i, bad, pos);
}

/* Call a function with 10 scalar arguments, taking the first n. */
typedef int (*SFX(caller_t))(T *out, const T *arg);

typedef struct {
	const char *name;
	SFX(caller_t) call;
	int nargs, nout;
	int dir;          /* index of u in the arguments; -1: two points at 0 and 3;
			     -2: no direction */
	T good[10];       /* arguments that succeed */
} SFX(fn_t);

/* Every function of the catalog (tests/catalog.h) that returns a status,
   called through one convention: a caller per function, then its row, by
   its signature; the batches have check_batch. */
#ifndef STATUS_TABLES
#define STATUS_TABLES
#define ST_CALL_M4_LDA(f) f((T (*)[4])o, x[0], x[1], x[2], x[3], x[4], x[5], x[6])
#define ST_CALL_M4_LQA ST_CALL_M4_LDA
#define ST_CALL_P3_XLDA(f) f(o, x[0], x[1], x[2], x[3], x[4], x[5], x[6], x[7], x[8], x[9])
#define ST_CALL_M3_DA(f) f((T (*)[3])o, x[0], x[1], x[2], x[3])
#define ST_CALL_P3_XDA(f) f(o, x[0], x[1], x[2], x[3], x[4], x[5], x[6])
#define ST_CALL_M4_D(f) f((T (*)[4])o, x[0], x[1], x[2])
#define ST_CALL_M4_L ST_CALL_M4_D
#define ST_CALL_M4_A(f) f((T (*)[4])o, x[0])
#define ST_CALL_M4_AAA ST_CALL_M4_D
#define ST_ROW_M4_LDA 7, 16, 3, {1, 2, 3, 0.5, -1, 2, 0.25}
#define ST_ROW_M4_LQA 7, 16, -1, {1, 2, 3, 0.5, -1, 2, 0.25}
#define ST_ROW_P3_XLDA 10, 3, 6, {4, 5, 6, 1, 2, 3, 0.5, -1, 2, 0.25}
#define ST_ROW_M3_DA 4, 9, 0, {0.5, -1, 2, 0.25}
#define ST_ROW_P3_XDA 7, 3, 3, {4, 5, 6, 0.5, -1, 2, 0.25}
#define ST_ROW_M4_D 3, 16, 0, {0.5, -1, 2}
#define ST_ROW_M4_L 3, 16, -2, {1, 2, 3}
#define ST_ROW_M4_A 1, 16, -2, {0.25}
#define ST_ROW_M4_AAA 3, 16, -2, {0.25, 0.5, 0.75}
#define ST_NOT_BATCH(sig, ...) ST_NOT_BATCH_##sig(__VA_ARGS__)
#define ST_NOT_BATCH_AOS_LDA(...)
#define ST_NOT_BATCH_SOA_LDA(...)
#define ST_NOT_BATCH_M4_LDA(...) __VA_ARGS__
#define ST_NOT_BATCH_M4_LQA(...) __VA_ARGS__
#define ST_NOT_BATCH_P3_XLDA(...) __VA_ARGS__
#define ST_NOT_BATCH_M3_DA(...) __VA_ARGS__
#define ST_NOT_BATCH_P3_XDA(...) __VA_ARGS__
#define ST_NOT_BATCH_M4_D(...) __VA_ARGS__
#define ST_NOT_BATCH_M4_L(...) __VA_ARGS__
#define ST_NOT_BATCH_M4_A(...) __VA_ARGS__
#define ST_NOT_BATCH_M4_AAA(...) __VA_ARGS__
/* angles in degrees: the same calls and rows */
#define ST_CALL_M4_LDG ST_CALL_M4_LDA
#define ST_ROW_M4_LDG ST_ROW_M4_LDA
#define ST_NOT_BATCH_M4_LDG ST_NOT_BATCH_M4_LDA
#define ST_AOS_M4_LDG ST_AOS_M4_LDA
#define ST_SOA_M4_LDG ST_SOA_M4_LDA
#define ST_CALL_P3_XLDG ST_CALL_P3_XLDA
#define ST_ROW_P3_XLDG ST_ROW_P3_XLDA
#define ST_NOT_BATCH_P3_XLDG ST_NOT_BATCH_P3_XLDA
#define ST_AOS_P3_XLDG ST_AOS_P3_XLDA
#define ST_SOA_P3_XLDG ST_SOA_P3_XLDA
#define ST_CALL_M3_DG ST_CALL_M3_DA
#define ST_ROW_M3_DG ST_ROW_M3_DA
#define ST_NOT_BATCH_M3_DG ST_NOT_BATCH_M3_DA
#define ST_AOS_M3_DG ST_AOS_M3_DA
#define ST_SOA_M3_DG ST_SOA_M3_DA
#define ST_CALL_P3_XDG ST_CALL_P3_XDA
#define ST_ROW_P3_XDG ST_ROW_P3_XDA
#define ST_NOT_BATCH_P3_XDG ST_NOT_BATCH_P3_XDA
#define ST_AOS_P3_XDG ST_AOS_P3_XDA
#define ST_SOA_P3_XDG ST_SOA_P3_XDA
#define ST_CALL_M4_G ST_CALL_M4_A
#define ST_ROW_M4_G ST_ROW_M4_A
#define ST_NOT_BATCH_M4_G ST_NOT_BATCH_M4_A
#define ST_AOS_M4_G ST_AOS_M4_A
#define ST_SOA_M4_G ST_SOA_M4_A
#define ST_CALL_M4_GGG ST_CALL_M4_AAA
#define ST_ROW_M4_GGG ST_ROW_M4_AAA
#define ST_NOT_BATCH_M4_GGG ST_NOT_BATCH_M4_AAA
#define ST_AOS_M4_GGG ST_AOS_M4_AAA
#define ST_SOA_M4_GGG ST_SOA_M4_AAA
/* a point and its Jacobian: o holds p, then J */
#define ST_CALL_J3_XLDA(f) f(o, (T (*)[10])(o + 3), x[0], x[1], x[2], x[3], x[4], x[5], x[6], x[7], x[8], x[9])
#define ST_CALL_J3_XDA(f) f(o, (T (*)[7])(o + 3), x[0], x[1], x[2], x[3], x[4], x[5], x[6])
#define ST_ROW_J3_XLDA 10, 33, 6, {4, 5, 6, 1, 2, 3, 0.5, -1, 2, 0.25}
#define ST_ROW_J3_XDA 7, 24, 3, {4, 5, 6, 0.5, -1, 2, 0.25}
#define ST_CALL_D4_LDA ST_CALL_M4_LDA
#define ST_ROW_D4_LDA ST_ROW_M4_LDA
#define ST_NOT_BATCH_J3_XLDA(...) __VA_ARGS__
#define ST_AOS_J3_XLDA(f)
#define ST_SOA_J3_XLDA(f)
#define ST_NOT_BATCH_J3_XDA(...) __VA_ARGS__
#define ST_AOS_J3_XDA(f)
#define ST_SOA_J3_XDA(f)
#define ST_NOT_BATCH_D4_LDA(...) __VA_ARGS__
#define ST_AOS_D4_LDA(f)
#define ST_SOA_D4_LDA(f)
#define ST_IF_int(...) __VA_ARGS__
#define ST_IF_void(...)
#define ST_CALLER(name, style, sym, sig, ret, form)                                                  \
	ST_IF_##ret(ST_NOT_BATCH(sig, static int SFX(call_##style##_##name)(T *o, const T *x)        \
				 { return ST_CALL_##sig(SFX(sym)); }))
#define ST_ROW(name, style, sym, sig, ret, form)                                                     \
	ST_IF_##ret(ST_NOT_BATCH(sig, {#style " " #name, SFX(call_##style##_##name), ST_ROW_##sig},))
/* the checked batches, as triples and as three arrays */
#define ST_AOS_ROW(name, style, sym, sig, ret, form) ST_IF_##ret(ST_AOS_##sig(SFX(sym)))
#define ST_SOA_ROW(name, style, sym, sig, ret, form) ST_IF_##ret(ST_SOA_##sig(SFX(sym)))
#define ST_AOS_AOS_LDA(f) f,
#define ST_SOA_SOA_LDA(f) f,
#define ST_AOS_SOA_LDA(f)
#define ST_SOA_AOS_LDA(f)
#define ST_AOS_M4_LDA(f)
#define ST_AOS_M4_LQA(f)
#define ST_AOS_P3_XLDA(f)
#define ST_AOS_M3_DA(f)
#define ST_AOS_P3_XDA(f)
#define ST_AOS_M4_D(f)
#define ST_AOS_M4_L(f)
#define ST_AOS_M4_A(f)
#define ST_AOS_M4_AAA(f)
#define ST_SOA_M4_LDA(f)
#define ST_SOA_M4_LQA(f)
#define ST_SOA_P3_XLDA(f)
#define ST_SOA_M3_DA(f)
#define ST_SOA_P3_XDA(f)
#define ST_SOA_M4_D(f)
#define ST_SOA_M4_L(f)
#define ST_SOA_M4_A(f)
#define ST_SOA_M4_AAA(f)
#endif

AXISROT_CATALOG(ST_CALLER)

static const SFX(fn_t) SFX(fns)[] = {AXISROT_CATALOG(ST_ROW)};

static int (*const SFX(batch_aos)[])(T (*)[3], const T (*)[3], size_t, T, T, T, T, T, T, T) = {
	AXISROT_CATALOG(ST_AOS_ROW)};
static int (*const SFX(batch_soa)[])(T *, T *, T *, size_t, T, T, T, T, T, T, T) = {
	AXISROT_CATALOG(ST_SOA_ROW)};

/* The largest position the accurate and fast styles take: T's MAX/32 */
static T SFX(position_limit)(void)
{
	return sizeof(T) == sizeof(float) ? (T)(FLT_MAX / 32) :
		sizeof(T) == sizeof(double) ? (T)(DBL_MAX / 32) : (T)(LDBL_MAX / 32);
}

/* Where a function bounds the positions (AXISROT_ERANGE past MAX/32: the
   accurate and fast styles; the paper style and the derivatives check
   their results instead), each position argument in turn just past
   MAX/32, and at twice it, of either sign: the status, nothing written;
   at MAX/32, success.  The positions are the arguments before the
   direction (all six of the line through two points). */
static void SFX(check_position_bound)(const SFX(fn_t) *f)
{
	const T lim = SFX(position_limit)();
	const T eps = (sizeof(T) == sizeof(float) ? (T)FLT_EPSILON :
		sizeof(T) == sizeof(double) ? (T)DBL_EPSILON : (T)LDBL_EPSILON);
	const T past[2] = {lim + lim * (eps / 2), 2 * lim};    /* the next value after lim; twice it */
	int npos = f->dir >= 0 ? f->dir : f->dir == -1 ? 6 : 0;
	T out[40], arg[10];
	if (strncmp(f->name, "paper ", 6) == 0 || strstr(f->name, "jacobian") || strstr(f->name, "dtheta"))
		return;
	ck_assert(past[0] > lim);
	for (int pos = 0; pos < npos; pos++) {
		for (int k = 0; k < 4; k++) {
			memcpy(arg, f->good, sizeof arg);
			arg[pos] = k % 2 ? -past[k / 2] : past[k / 2];
			SFX(fill)(out, f->nout);
			ck_assert_msg(f->call(out, arg) == AXISROT_ERANGE, "%s %s: argument %d = %La",
				      TNAME, f->name, pos, (long double)arg[pos]);
			SFX(assert_untouched)(out, f->nout, f->name, pos, (long double)arg[pos]);
		}
		memcpy(arg, f->good, sizeof arg);
		arg[pos] = lim;
		ck_assert_msg(f->call(out, arg) == AXISROT_OK, "%s %s: argument %d = MAX/32", TNAME, f->name, pos);
	}
}

/* NaN and both infinities in every argument position in turn; then a zero
   direction (P1 = P2); the good arguments succeed. */
static void SFX(check_bad_input)(int i)
{
	const SFX(fn_t) *f = &SFX(fns)[i];
	const T bad[3] = {(T)NAN, (T)INFINITY, -(T)INFINITY};
	T out[40], arg[10];
	for (int pos = 0; pos < f->nargs; pos++)
		for (int k = 0; k < 3; k++) {
			memcpy(arg, f->good, sizeof arg);
			arg[pos] = bad[k];
			SFX(fill)(out, f->nout);
			ck_assert_msg(f->call(out, arg) == AXISROT_EINVAL, "%s %s: argument %d = %La",
				      TNAME, f->name, pos, (long double)bad[k]);
			SFX(assert_untouched)(out, f->nout, f->name, pos, (long double)bad[k]);
		}
	memcpy(arg, f->good, sizeof arg);
	if (f->dir >= 0) {
		arg[f->dir] = arg[f->dir + 1] = arg[f->dir + 2] = 0;
	} else if (f->dir == -1) {
		arg[3] = arg[0];
		arg[4] = arg[1];
		arg[5] = arg[2];
	}
	if (f->dir != -2) {
		SFX(fill)(out, f->nout);
		ck_assert_msg(f->call(out, arg) == AXISROT_EZERO, "%s %s: zero direction", TNAME, f->name);
		SFX(assert_untouched)(out, f->nout, f->name, f->dir, 0);
	}
	memcpy(arg, f->good, sizeof arg);
	ck_assert_msg(f->call(out, arg) == AXISROT_OK, "%s %s: good input", TNAME, f->name);
	for (int k = 0; k < f->nout; k++)
		ck_assert(isfinite(out[k]));
	SFX(check_position_bound)(f);
}

/* The batch functions: a bad argument, a bad coordinate in any point, a
   zero direction, a magnitude near overflow: the status, nothing written. */
static void SFX(check_batch)(void)
{
	T in[4][3] = {{1, 2, 3}, {4, 5, 6}, {7, 8, 9}, {-1, -2, -3}}, out[4][3];
	T x[4] = {1, 4, 7, -1}, y[4] = {2, 5, 8, -2}, z[4] = {3, 6, 9, -3};
	const T bad[3] = {(T)NAN, (T)INFINITY, -(T)INFINITY};
	ck_assert(sizeof SFX(batch_aos) == sizeof SFX(batch_soa));
	for (size_t api = 0; api < sizeof SFX(batch_aos) / sizeof SFX(batch_aos)[0]; api++) {
		int (*points)(T (*)[3], const T (*)[3], size_t, T, T, T, T, T, T, T) = SFX(batch_aos)[api];
		int (*soa)(T *, T *, T *, size_t, T, T, T, T, T, T, T) = SFX(batch_soa)[api];
		for (int k = 0; k < 3; k++)
			for (int p = 0; p < 4; p++)
				for (int c = 0; c < 3; c++) {
					T keep = in[p][c], keepx = x[p];
					SFX(fill)(&out[0][0], 12);
					in[p][c] = bad[k];
					ck_assert_int_eq(points(out, (const T (*)[3])in, 4, 0, 0, 0, 0, 0, 1, 1), AXISROT_EINVAL);
					SFX(assert_untouched)(&out[0][0], 12, "line_points", p, (long double)bad[k]);
					in[p][c] = keep;
					if (c == 0) {
						x[p] = bad[k];
						ck_assert_int_eq(soa(x, y, z, 4, 0, 0, 0, 0, 0, 1, 1), AXISROT_EINVAL);
						ck_assert(y[0] == 2 && z[3] == -3);
						x[p] = keepx;
					}
				}
		SFX(fill)(&out[0][0], 12);
		ck_assert_int_eq(points(out, (const T (*)[3])in, 4, 0, 0, 0, 0, 0, 0, 1), AXISROT_EZERO);
		ck_assert_int_eq(points(out, (const T (*)[3])in, 4, (T)NAN, 0, 0, 0, 0, 1, 1), AXISROT_EINVAL);
		ck_assert_int_eq(points(out, (const T (*)[3])in, 4, 0, 0, 0, 0, 0, 1, (T)INFINITY), AXISROT_EINVAL);
		in[2][1] = BIG;
		ck_assert_int_eq(points(out, (const T (*)[3])in, 4, 0, 0, 0, 0, 0, 1, 1), AXISROT_ERANGE);
		SFX(assert_untouched)(&out[0][0], 12, "line_points", 0, BIG);
		in[2][1] = 8;
		ck_assert(x[0] == 1 && y[1] == 5 && z[2] == 9);
		ck_assert_int_eq(points(out, (const T (*)[3])in, 0, 0, 0, 0, 0, 0, 1, 1), AXISROT_OK);
		ck_assert_int_eq(points(out, (const T (*)[3])in, 4, 0, 0, 0, 0, 0, 1, 1), AXISROT_OK);
	}
}

/* Results out of range, and the paper style's L out of range. */
static void SFX(check_range)(void)
{
	T out[40];
	SFX(fill)(out, 3);
	/* X = x - a overflows */
	ck_assert_int_eq(SFX(axisrot_line_point)(out, BIG, 0, 0, -BIG, 0, 0, 0, 0, 1, 1), AXISROT_ERANGE);
	SFX(assert_untouched)(out, 3, "line_point", 0, BIG);
	/* a direction so short that dp/du = O(|p - P1| / |u|) overflows */
	SFX(fill)(out, 33);
	ck_assert_int_eq(SFX(axisrot_line_point_jacobian)(out, (T (*)[10])(out + 3), BIG / 64, 0, 0, 0, 0, 0, 0,
							    TINY, 0, 1), AXISROT_ERANGE);
	SFX(assert_untouched)(out, 33, "line_point_jacobian", 7, TINY);
	SFX(fill)(out, 33);
	ck_assert_int_eq(SFX(axisrot_fast_line_point_jacobian)(out, (T (*)[10])(out + 3), BIG / 64, 0, 0, 0, 0, 0, 0,
								 TINY, 0, 1), AXISROT_ERANGE);
	SFX(assert_untouched)(out, 33, "fast_line_point_jacobian", 7, TINY);
	/* the paper style's matrix: L = BIG/8 holds, a (v^2 + w^2) = 2 BIG does
	   not; the point function fails, and so does the batch, which computes
	   the matrix once (nothing written) */
	{
		T half = SQRTL_OF(BIG / 16), q[2][3] = {{1, 2, 3}, {4, 5, 6}}, r[2][3];
		SFX(fill)(out, 3);
		ck_assert_int_eq(SFX(axisrot_paper_line_point)(out, 1, 2, 3, 16, 0, 0, 0, half, half, 1), AXISROT_ERANGE);
		SFX(fill)(&r[0][0], 6);
		ck_assert_int_eq(SFX(axisrot_paper_line_points)(r, (const T (*)[3])q, 2, 16, 0, 0, 0, half, half, 1),
				 AXISROT_ERANGE);
		SFX(assert_untouched)(&r[0][0], 6, "paper_line_points", 3, half);
		ck_assert_int_eq(SFX(axisrot_line_points)(r, (const T (*)[3])q, 2, 16, 0, 0, 0, half, half, 1), AXISROT_OK);
		ck_assert(isfinite(r[0][0]) && isfinite(r[1][2]));
	}
	/* the paper style squares u: L overflows; the accurate style scales */
	SFX(fill)(out, 16);
	ck_assert_int_eq(SFX(axisrot_paper_line_matrix)((T (*)[4])out, 0, 0, 0, BIG, BIG, 0, 1), AXISROT_ERANGE);
	SFX(assert_untouched)(out, 16, "paper_line_matrix", 3, BIG);
	ck_assert_int_eq(SFX(axisrot_line_matrix)((T (*)[4])out, 0, 0, 0, BIG, BIG, 0, 1), AXISROT_OK);
	ck_assert_int_eq(SFX(axisrot_line_matrix)((T (*)[4])out, 0, 0, 0, TINY, TINY, 0, 1), AXISROT_OK);
	SFX(fill)(out, 9);
	ck_assert_int_eq(SFX(axisrot_paper_axis_matrix)((T (*)[3])out, TINY, TINY, 0, 1), AXISROT_ERANGE);
	SFX(assert_untouched)(out, 9, "paper_axis_matrix", 0, TINY);
	/* just below MAX/32: every result finite, at the largest displacement */
	{
		const T lim = SFX(position_limit)();
		const T s = lim * (T)0.99;
		T p[3], m4[4][4], pts[2][3] = {{s, -s, s}, {-s, s, -s}};
		const T dirs[3][3] = {{1, 0, 0}, {(T)0.6, (T)0.8, 0}, {(T)0.48, (T)0.6, (T)0.64}};
		for (int k = 0; k < 3; k++) {
			ck_assert_int_eq(SFX(axisrot_line_point)(p, s, -s, s, -s, s, -s, dirs[k][0], dirs[k][1], dirs[k][2],
								 (T)3.14159), AXISROT_OK);
			ck_assert(isfinite(p[0]) && isfinite(p[1]) && isfinite(p[2]));
			ck_assert_int_eq(SFX(axisrot_line_matrix)(m4, -s, s, -s, dirs[k][0], dirs[k][1], dirs[k][2], (T)3.14159),
					 AXISROT_OK);
			for (int i = 0; i < 16; i++)
				ck_assert(isfinite((&m4[0][0])[i]));
			ck_assert_int_eq(SFX(axisrot_line_points)(pts, (const T (*)[3])pts, 2, -s, s, -s, dirs[k][0],
								  dirs[k][1], dirs[k][2], (T)3.14159), AXISROT_OK);
			for (int i = 0; i < 6; i++)
				ck_assert(isfinite((&pts[0][0])[i]));
			pts[0][0] = s, pts[0][1] = -s, pts[0][2] = s, pts[1][0] = -s, pts[1][1] = s, pts[1][2] = -s;
		}
		ck_assert_int_eq(SFX(axisrot_line_point)(p, lim * 2, 0, 0, 0, 0, 0, 1, 0, 0, 1), AXISROT_ERANGE);
	}
	/* T_xz and T_z along z */
	SFX(fill)(out, 16);
	ck_assert_int_eq(SFX(axisrot_t_xz)((T (*)[4])out, 0, 0, 2), AXISROT_EPARALLEL);
	ck_assert_int_eq(SFX(axisrot_t_z)((T (*)[4])out, 0, 0, -2), AXISROT_EPARALLEL);
	SFX(assert_untouched)(out, 16, "t_xz", 2, 2);
}
