/* SPDX-License-Identifier: MIT */
/* rotation-common.h -- helpers the line and axis suites share, for one
   precision.  Included with T, SFX, EPS, TINY (the smallest subnormal),
   BITS (the precision in bits) and TNAME defined. */

#ifndef TWO_PI_L
#define TWO_PI_L 6.283185307179586476925286766559005768L
#endif

static __attribute__((unused)) void SFX(from4)(ldmat_t out, T m[4][4])
{
	for (int i = 0; i < 4; i++)
		for (int j = 0; j < 4; j++)
			out[i][j] = m[i][j];
}

static __attribute__((unused)) void SFX(from3)(ldmat_t out, T m[3][3])
{
	for (int i = 0; i < 4; i++)
		for (int j = 0; j < 4; j++)
			out[i][j] = i < 3 && j < 3 ? m[i][j] : i == j;
}

/* The scale of entry (i,j) for normwise errors: 1 in the 3x3 block; in the
   translation column, the larger of |P1| and the entry itself. */
static __attribute__((unused)) long double SFX(entry_scale)(ldmat_t want, int i, int j, long double p1)
{
	return j == 3 && i < 3 ? fmaxl(p1, fabsl(want[i][j])) : 1;
}

/* max normwise distance between two n x n matrices, in ulps; against
   want + tail where tail is not NULL */
static __attribute__((unused)) long double SFX(mat_dist_tail)(ldmat_t got, ldmat_t want, ldmat_t tail, int n,
							 long double p1)
{
	long double worst = 0;
	for (int i = 0; i < n; i++)
		for (int j = 0; j < n; j++) {
			long double d = ulps_of_tail(got[i][j], want[i][j], tail ? tail[i][j] : 0,
						     SFX(entry_scale)(want, i, j, p1), EPS);
			if (d > worst)
				worst = d;
		}
	return worst;
}

static __attribute__((unused)) long double SFX(mat_dist)(ldmat_t got, ldmat_t want, int n, long double p1)
{
	return SFX(mat_dist_tail)(got, want, NULL, n, p1);
}

static ldmat_t SFX(identity) = {{1, 0, 0, 0}, {0, 1, 0, 0}, {0, 0, 1, 0}, {0, 0, 0, 1}};

/* agreement with the reference: normwise per matrix (against exact + tail,
   tail NULL: 0), componentwise per entry */
static __attribute__((unused)) void SFX(matrix_agreement)(const char *style, const char *fn, ldmat_t got,
				  ldmat_t exact, ldmat_t tail, ldmat_t rounded, int n, long double p1)
{
	metric_t *comp = metric(TNAME, style, fn, "comp");
	for (int i = 0; i < n; i++)
		for (int j = 0; j < n; j++)
			measure(comp, ulps_comp(got[i][j], rounded[i][j], EPS, TINY));
	measure(metric(TNAME, style, fn, "norm"), SFX(mat_dist_tail)(got, exact, tail, n, p1));
}

/* the 3x3 block is a rotation */
static __attribute__((unused)) void SFX(rotation_defects)(const char *style, const char *fn, ldmat_t got)
{
	measure(metric(TNAME, style, fn, "orth"), mp_orth_defect(got) / EPS);
	measure(metric(TNAME, style, fn, "det"), mp_det_defect(got) / EPS);
}

/* M(theta) M(-theta) = I */
static __attribute__((unused)) void SFX(inverse_defect)(const char *style, const char *fn, ldmat_t m,
				ldmat_t minus, int n, long double p1)
{
	ldmat_t prod;
	mp_matmul(prod, m, minus, n);
	measure(metric(TNAME, style, fn, "inverse"), SFX(mat_dist)(prod, SFX(identity), n, p1));
}

static __attribute__((unused)) long double SFX(max3)(const long double p[3])
{
	return fmaxl(fmaxl(fabsl(p[0]), fabsl(p[1])), fabsl(p[2]));
}

/* |got - want| over three coordinates, in ulps of scale */
static __attribute__((unused)) long double SFX(point_dist)(const long double got[3], const long double want[3], long double scale)
{
	long double worst = 0;
	for (int i = 0; i < 3; i++) {
		long double d = ulps_of(got[i], want[i], scale, EPS);
		if (d > worst)
			worst = d;
	}
	return worst;
}

static __attribute__((unused)) void SFX(point_agreement)(const char *style, const char *fn, const T got[3],
				 const long double exact[3], const long double tail[3],
				 const long double rounded[3], long double scale)
{
	long double worst = 0, s = fmaxl(scale, SFX(max3)(exact));
	metric_t *comp = metric(TNAME, style, fn, "comp");
	for (int i = 0; i < 3; i++) {
		measure(comp, ulps_comp(got[i], rounded[i], EPS, TINY));
		worst = fmaxl(worst, ulps_of_tail(got[i], exact[i], tail[i], s, EPS));
	}
	measure(metric(TNAME, style, fn, "norm"), worst);
}

/* A direction of unit length in T, normalized in T as a caller would. */
static __attribute__((unused)) void SFX(unit_direction)(T d[3])
{
	long double x[3];
	T n;
	rnd_direction(x);
	for (int k = 0; k < 3; k++)
		d[k] = (T)x[k];
	n = (T)sqrtl((long double)(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]));
	for (int k = 0; k < 3; k++)
		d[k] /= n;
}

/* The error a unit-form function cannot avoid: the exact unit formula at
   the given direction against the rotation about it normalized exactly. */
static __attribute__((unused)) void SFX(direction_share)(const char *fn, const T d[3], T theta, ldmat_t exact)
{
	ldmat_t f;
	ref_unit_formula(f, d[0], d[1], d[2], theta);
	measure(metric(TNAME, "exact", fn, "dir-share"), SFX(mat_dist)(f, exact, 3, 0));
}
