/* random-body.h -- agreement with the MPFR reference on seeded random
   inputs, for one precision.  Included by t-random.c with T, SFX, EPS,
   TNAME and the bounds B_ACCURATE, B_PAPER (normwise ulps). */

typedef struct {
	T a, b, c, u, v, w, x, y, z, theta;
} SFX(input_t);

static void SFX(draw)(SFX(input_t) *in, int unit)
{
	long double d[3], n = 0, len;
	int near = (int)(rnd_u64() % 4);        /* 0-2: near that axis; 3: anywhere */
	for (int k = 0; k < 3; k++) {
		d[k] = rnd_gauss();
		if (near < 3 && k != near)
			d[k] *= powl(10, -12 * rnd_unit());
		n += d[k] * d[k];
	}
	n = sqrtl(n);
	len = unit ? 1 : ldexpl(1, (int)(rnd_u64() % 41) - 20);
	in->u = (T)(d[0] / n * len);
	in->v = (T)(d[1] / n * len);
	in->w = (T)(d[2] / n * len);
	if (unit) {
		/* normalized in T, as a caller would */
		T l = (T)sqrtl((long double)in->u * in->u + (long double)in->v * in->v
			       + (long double)in->w * in->w);
		in->u /= l, in->v /= l, in->w /= l;
	}
	in->a = (T)(rnd_gauss() * powl(10, 3 * rnd_unit()));
	in->b = (T)(rnd_gauss() * powl(10, 3 * rnd_unit()));
	in->c = (T)(rnd_gauss() * powl(10, 3 * rnd_unit()));
	in->x = in->a + (T)(rnd_gauss() * 10);
	in->y = in->b + (T)(rnd_gauss() * 10);
	in->z = in->c + (T)(rnd_gauss() * 10);
	in->theta = (T)((rnd_u64() & 1 ? 1 : -1) * powl(10, -6 + 9 * rnd_unit()));
}

static void SFX(report)(const char *fn, int iter, const SFX(input_t) *in, int entry,
			long double got, long double want, long double d, long double bound)
{
	ck_abort_msg("%s %s: seed %llu iteration %d entry %d: got %La, want %La, %.2Lf ulps > %.1Lf;"
		     " a,b,c = %La %La %La u,v,w = %La %La %La x,y,z = %La %La %La theta = %La",
		     TNAME, fn, (unsigned long long)seed, iter, entry, got, want, d, bound,
		     (long double)in->a, (long double)in->b, (long double)in->c,
		     (long double)in->u, (long double)in->v, (long double)in->w,
		     (long double)in->x, (long double)in->y, (long double)in->z,
		     (long double)in->theta);
}

/* the maximum normwise error seen, per function, for the summary */
static long double SFX(worst)[16];
static const char *SFX(worst_name)[16];

static void SFX(check_matrix)(int slot, const char *fn, int iter, const SFX(input_t) *in,
			      T got[4][4], long double want[4][4], int n, long double bound)
{
	long double tscale = fmaxl(fmaxl(fabsl(in->a), fabsl(in->b)), fmaxl(fabsl(in->c), 1));
	for (int i = 0; i < n; i++)
		for (int j = 0; j < n; j++) {
			long double s = j == 3 ? fmaxl(tscale, fabsl(want[i][j])) : 1;
			long double d = ulps_of(got[i][j], want[i][j], s, EPS);
			if (d > SFX(worst)[slot])
				SFX(worst)[slot] = d;
			SFX(worst_name)[slot] = fn;
			if (!(d <= bound))
				SFX(report)(fn, iter, in, i * n + j, got[i][j], want[i][j], d, bound);
		}
}

static void SFX(check_point)(int slot, const char *fn, int iter, const SFX(input_t) *in,
			     const T got[3], int line, long double bound)
{
	long double p[3] = {in->x, in->y, in->z}, s = 0, exact[3];
	if (line)
		ref_line_point(exact, in->x, in->y, in->z, in->a, in->b, in->c, in->u, in->v, in->w, in->theta);
	else
		ref_line_point(exact, in->x, in->y, in->z, 0, 0, 0, in->u, in->v, in->w, in->theta);
	for (int i = 0; i < 3; i++)
		s = fmaxl(s, fmaxl(fabsl(p[i]), fabsl(exact[i])));
	if (line)
		s = fmaxl(s, fmaxl(fmaxl(fabsl(in->a), fabsl(in->b)), fabsl(in->c)));
	for (int i = 0; i < 3; i++) {
		long double d = ulps_of(got[i], exact[i], s, EPS);
		if (d > SFX(worst)[slot])
			SFX(worst)[slot] = d;
		SFX(worst_name)[slot] = fn;
		if (!(d <= bound))
			SFX(report)(fn, iter, in, i, got[i], exact[i], d, bound);
	}
}

static void SFX(copy3)(T m4[4][4], T m3[3][3])
{
	for (int i = 0; i < 3; i++)
		for (int j = 0; j < 3; j++)
			m4[i][j] = m3[i][j];
}

static void SFX(random_agreement)(int iter)
{
	SFX(input_t) in, un;
	long double ref[4][4], refo[4][4], refu[4][4], refuo[4][4];
	T m[4][4], m3[3][3], p[3];
	SFX(draw)(&in, 0);
	un = in;
	{
		SFX(input_t) t;
		SFX(draw)(&t, 1);
		un.u = t.u, un.v = t.v, un.w = t.w;
	}
	ref_line_matrix(ref, in.a, in.b, in.c, in.u, in.v, in.w, in.theta);
	ref_line_matrix(refo, 0, 0, 0, in.u, in.v, in.w, in.theta);
	ref_line_matrix(refu, un.a, un.b, un.c, un.u, un.v, un.w, un.theta);
	ref_line_matrix(refuo, 0, 0, 0, un.u, un.v, un.w, un.theta);

	ck_assert_int_eq(SFX(axisrot_line_matrix)(m, in.a, in.b, in.c, in.u, in.v, in.w, in.theta), 0);
	SFX(check_matrix)(0, "line_matrix", iter, &in, m, ref, 4, B_ACCURATE);
	ck_assert_int_eq(SFX(axisrot_paper_line_matrix)(m, in.a, in.b, in.c, in.u, in.v, in.w, in.theta), 0);
	SFX(check_matrix)(1, "paper_line_matrix", iter, &in, m, ref, 4, B_PAPER);
	SFX(axisrot_line_matrix_unit)(m, un.a, un.b, un.c, un.u, un.v, un.w, un.theta);
	SFX(check_matrix)(2, "line_matrix_unit", iter, &un, m, refu, 4, B_ACCURATE);
	SFX(axisrot_paper_line_matrix_unit)(m, un.a, un.b, un.c, un.u, un.v, un.w, un.theta);
	SFX(check_matrix)(3, "paper_line_matrix_unit", iter, &un, m, refu, 4, B_PAPER);

	ck_assert_int_eq(SFX(axisrot_line_point)(p, in.x, in.y, in.z, in.a, in.b, in.c, in.u, in.v, in.w, in.theta), 0);
	SFX(check_point)(4, "line_point", iter, &in, p, 1, B_ACCURATE);
	ck_assert_int_eq(SFX(axisrot_paper_line_point)(p, in.x, in.y, in.z, in.a, in.b, in.c, in.u, in.v, in.w, in.theta), 0);
	SFX(check_point)(5, "paper_line_point", iter, &in, p, 1, B_PAPER);
	SFX(axisrot_line_point_unit)(p, un.x, un.y, un.z, un.a, un.b, un.c, un.u, un.v, un.w, un.theta);
	SFX(check_point)(6, "line_point_unit", iter, &un, p, 1, B_ACCURATE);
	SFX(axisrot_paper_line_point_unit)(p, un.x, un.y, un.z, un.a, un.b, un.c, un.u, un.v, un.w, un.theta);
	SFX(check_point)(7, "paper_line_point_unit", iter, &un, p, 1, B_PAPER);

	ck_assert_int_eq(SFX(axisrot_axis_matrix)(m3, in.u, in.v, in.w, in.theta), 0);
	SFX(copy3)(m, m3);
	SFX(check_matrix)(8, "axis_matrix", iter, &in, m, refo, 3, B_ACCURATE);
	ck_assert_int_eq(SFX(axisrot_paper_axis_matrix)(m3, in.u, in.v, in.w, in.theta), 0);
	SFX(copy3)(m, m3);
	SFX(check_matrix)(9, "paper_axis_matrix", iter, &in, m, refo, 3, B_PAPER);
	SFX(axisrot_axis_matrix_unit)(m3, un.u, un.v, un.w, un.theta);
	SFX(copy3)(m, m3);
	SFX(check_matrix)(10, "axis_matrix_unit", iter, &un, m, refuo, 3, B_ACCURATE);
	SFX(axisrot_paper_axis_matrix_unit)(m3, un.u, un.v, un.w, un.theta);
	SFX(copy3)(m, m3);
	SFX(check_matrix)(11, "paper_axis_matrix_unit", iter, &un, m, refuo, 3, B_PAPER);

	ck_assert_int_eq(SFX(axisrot_axis_point)(p, in.x, in.y, in.z, in.u, in.v, in.w, in.theta), 0);
	SFX(check_point)(12, "axis_point", iter, &in, p, 0, B_ACCURATE);
	ck_assert_int_eq(SFX(axisrot_paper_axis_point)(p, in.x, in.y, in.z, in.u, in.v, in.w, in.theta), 0);
	SFX(check_point)(13, "paper_axis_point", iter, &in, p, 0, B_PAPER);
	SFX(axisrot_axis_point_unit)(p, un.x, un.y, un.z, un.u, un.v, un.w, un.theta);
	SFX(check_point)(14, "axis_point_unit", iter, &un, p, 0, B_ACCURATE);
	SFX(axisrot_paper_axis_point_unit)(p, un.x, un.y, un.z, un.u, un.v, un.w, un.theta);
	SFX(check_point)(15, "paper_axis_point_unit", iter, &un, p, 0, B_PAPER);
}

static void SFX(print_worst)(void)
{
	for (int k = 0; k < 16; k++)
		if (SFX(worst_name)[k])
			printf("t-random: %-12s %-24s max normwise error %6.2Lf ulps\n", TNAME,
			       SFX(worst_name)[k], SFX(worst)[k]);
}
