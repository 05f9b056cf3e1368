/* SPDX-License-Identifier: MIT */
/* affine -- affine arithmetic with rounding enclosed (affine.h).  Each
   computed coefficient is off its exact value by at most u |result| (+ the
   least subnormal) per rounding; an operation adds 4 u times the sum of the
   magnitudes it computed, and the least subnormal per term, to r, rounded
   up.  Nonlinear operations: min-range linearizations (1/x, sqrt x) and
   Taylor's theorem with its remainder (sin, cos). */
#include "affine.h"

#include <math.h>
#include <mpfr.h>

static const double u = 0x1p-53, tiny = 0x1p-1074;

/* x rounded to nearest is within half an ulp of the exact value; adding
   |x| 2^-51 (exact) moves it by two ulps at least, and the sum rounded to
   nearest by one at least: past the exact value */
static double next_up(double x)
{
	return x + fabs(x) * 0x1p-51 + 0x1p-1074;
}

static double next_down(double x)
{
	return x - fabs(x) * 0x1p-51 - 0x1p-1074;
}

double up_next(double x)
{
	return nextafter(x, INFINITY);
}

double up_rounded(double x)
{
	return next_up(x);
}

double up_add(double x, double y)
{
	return next_up(x + y);
}

double up_mul(double x, double y)
{
	return x == 0 || y == 0 ? 0 : next_up(x * y);
}

/* What the roundings of an operation that computed terms of total
   magnitude s (and k terms) can have cost. */
static double rounding(double s, int k)
{
	return up_add(up_mul(4 * u, s), (k + 2) * tiny);
}

/* The range: the affine form's, cut to the interval's. */
static void clip(af_t *z, double lo, double hi, int n)
{
	double rad = 0;
	for (int j = 0; j < n; j++)
		rad += fabs(z->l[j]);
	rad = next_up(next_up(rad) + z->r);
	z->lo = fmax(lo, next_down(z->c - rad));
	z->hi = fmin(hi, next_up(z->c + rad));
}

double af_rad(const af_t *a, int n)
{
	double s = a->r;
	for (int j = 0; j < n; j++)
		s = up_add(s, fabs(a->l[j]));
	return s;
}

double af_mag(const af_t *a, int n)
{
	(void)n;
	return fmax(fabs(a->lo), fabs(a->hi));
}

double af_mig(const af_t *a, int n)
{
	(void)n;
	return a->lo > 0 ? a->lo : a->hi < 0 ? -a->hi : 0;
}

double af_lo(const af_t *a, int n)
{
	(void)n;
	return a->lo;
}

double af_hi(const af_t *a, int n)
{
	(void)n;
	return a->hi;
}

void af_const(af_t *z, double v, int n)
{
	z->c = v;
	z->r = 0;
	z->lo = z->hi = v;
	for (int j = 0; j < n; j++)
		z->l[j] = 0;
}

void af_var(af_t *z, double lo, double hi, int j, int n)
{
	double mid = lo + (hi - lo) / 2;
	af_const(z, mid, n);
	z->l[j] = fmax(next_up(hi - mid), next_up(mid - lo));
	if (lo == hi)
		z->l[j] = 0;
	z->lo = lo;
	z->hi = hi;
}

static void lin(af_t *z, double x, const af_t *a, double y, const af_t *b, int n)
{
	/* z = x a + y b, x and y exact; the interval x [a.lo, a.hi] + y [b.lo, b.hi] first (z may be a or b) */
	double alo = x >= 0 ? x * a->lo : x * a->hi, ahi = x >= 0 ? x * a->hi : x * a->lo;
	double blo = y >= 0 ? y * b->lo : y * b->hi, bhi = y >= 0 ? y * b->hi : y * b->lo;
	double lo = next_down(next_down(alo) + next_down(blo)), hi = next_up(next_up(ahi) + next_up(bhi));
	double s, r = up_add(up_mul(fabs(x), a->r), up_mul(fabs(y), b->r));
	s = fabs(x * a->c) + fabs(y * b->c);
	for (int j = 0; j < n; j++)
		s += fabs(x * a->l[j]) + fabs(y * b->l[j]);
	z->c = x * a->c + y * b->c;
	for (int j = 0; j < n; j++)
		z->l[j] = x * a->l[j] + y * b->l[j];
	z->r = up_add(r, rounding(s, 2 * n + 2));
	clip(z, lo, hi, n);
}

void af_add(af_t *z, const af_t *a, const af_t *b, int n)
{
	lin(z, 1, a, 1, b, n);
}

void af_sub(af_t *z, const af_t *a, const af_t *b, int n)
{
	lin(z, 1, a, -1, b, n);
}

void af_neg(af_t *z, const af_t *a, int n)
{
	double lo = -a->hi, hi = -a->lo;
	z->c = -a->c;
	z->r = a->r;
	z->lo = lo;
	z->hi = hi;
	for (int j = 0; j < n; j++)
		z->l[j] = -a->l[j];
}

/* The product of the linear parts, sum_ij la_i lb_j x_i x_j: the squares
   x_i^2 are in [0, 1], so their terms are centred at half their value.
   Returns the centre's shift; *rad gets the radius. */
static double quadratic(const af_t *a, const af_t *b, int n, double *rad)
{
	double sa = 0, sb = 0, diag = 0, shift = 0;
	for (int j = 0; j < n; j++) {
		double d = a->l[j] * b->l[j];
		sa += fabs(a->l[j]);
		sb += fabs(b->l[j]);
		diag += fabs(d);
		shift += d / 2;
	}
	/* sa sb - diag/2, rounded up; the shift's rounding with it */
	*rad = up_add(up_mul(up_add(sa, sa * 0x1p-50), up_add(sb, sb * 0x1p-50)) - diag / 2 * (1 - 0x1p-50),
		      up_mul(4 * u, diag));
	if (*rad < 0)
		*rad = 0;
	return shift;
}

void af_mul(af_t *z, const af_t *a, const af_t *b, int n)
{
	double ac = a->c, bc = b->c, ra = af_rad(a, n) - a->r, rb = af_rad(b, n) - b->r, s, r, lo, hi, q, shift;
	{
		double p[4] = {a->lo * b->lo, a->lo * b->hi, a->hi * b->lo, a->hi * b->hi};
		lo = hi = p[0];
		for (int i = 1; i < 4; i++)
			lo = fmin(lo, p[i]), hi = fmax(hi, p[i]);
		lo = next_down(lo);
		hi = next_up(hi);
	}
	ra = ra > 0 ? up_add(ra, ra * 0x1p-50) : 0;
	rb = rb > 0 ? up_add(rb, rb * 0x1p-50) : 0;
	shift = quadratic(a, b, n, &q);
	s = fabs(ac * bc) + fabs(shift);
	/* the r parts: |ac| rb' + |bc| ra' + (linear a) rb' + ra' (linear b) + ra' rb' */
	r = up_add(up_add(up_mul(fabs(ac), b->r), up_mul(fabs(bc), a->r)),
		   up_add(up_add(up_mul(ra, b->r), up_mul(a->r, rb)), up_add(up_mul(a->r, b->r), q)));
	z->c = ac * bc + shift;
	for (int j = 0; j < n; j++) {
		double p = ac * b->l[j], qq = bc * a->l[j];
		z->l[j] = p + qq;
		s += fabs(p) + fabs(qq);
	}
	z->r = up_add(r, rounding(s, 2 * n + 3));
	clip(z, lo, hi, n);
}

/* z = alpha a + zeta +- delta, alpha, zeta, delta computed with relative
   errors of a few u: delta is widened to hold them */
static void affine_of(af_t *z, const af_t *a, double alpha, double zeta, double delta, int n)
{
	double m = af_mag(a, n), slack;
	af_t t;
	af_const(&t, zeta, n);
	lin(z, alpha, a, 1, &t, n);
	slack = up_mul(0x1p-44, up_add(up_add(up_mul(fabs(alpha), m), fabs(zeta)), delta));
	z->r = up_add(z->r, up_add(delta, slack));
}

/* The Chebyshev (minimax) linear approximation of f on [lo, hi]: the
   secant's slope alpha, f - alpha x ranging over [dmin, dmax]. */
int af_recip(af_t *z, const af_t *a, int n)
{
	double lo = af_lo(a, n), hi = af_hi(a, n), alpha, dmax, dmin, rlo, rhi;
	int negative = hi < 0;
	if (lo <= 0 && hi >= 0)
		return 0;
	if (negative) {
		double t = lo;
		lo = -hi, hi = -t;
	}
	/* 1/x - alpha x, alpha = -1/(lo hi): 1/lo + 1/hi at both ends, least
	   2/sqrt(lo hi) at sqrt(lo hi) */
	alpha = -1 / (lo * hi);
	dmax = 1 / lo + 1 / hi;
	dmin = 2 / sqrt(lo * hi);
	rlo = next_down(1 / hi);
	rhi = next_up(1 / lo);
	if (negative) {
		af_t m;
		af_neg(&m, a, n);
		affine_of(z, &m, alpha, (dmax + dmin) / 2, (dmax - dmin) / 2 + u * dmax, n);
		af_neg(z, z, n);
		clip(z, -rhi, -rlo, n);
	} else {
		affine_of(z, a, alpha, (dmax + dmin) / 2, (dmax - dmin) / 2 + u * dmax, n);
		clip(z, rlo, rhi, n);
	}
	return 1;
}

int af_sqrt(af_t *z, const af_t *a, int n)
{
	double lo = af_lo(a, n), hi = af_hi(a, n), alpha, dmin, dmax, sl, sh;
	if (!(lo > 0))
		return 0;
	/* sqrt x - alpha x, alpha = 1/(sqrt lo + sqrt hi): sqrt(lo hi)/(sqrt lo
	   + sqrt hi) at both ends, largest (sqrt lo + sqrt hi)/4 between */
	sl = sqrt(lo);
	sh = sqrt(hi);
	alpha = 1 / (sl + sh);
	dmin = sl * sh / (sl + sh);
	dmax = (sl + sh) / 4;
	affine_of(z, a, alpha, (dmax + dmin) / 2, (dmax - dmin) / 2 + u * dmax, n);
	clip(z, next_down(sl), next_up(sh), n);
	return 1;
}

/* sqrt(a^2 + b^2), which a sum of squares whose range reaches 0 still has:
   there the interval [0, sqrt(hi)], with no dependence on the variables */
void af_hypot(af_t *z, const af_t *a, const af_t *b, int n)
{
	af_t aa, bb, s;
	double ma = af_mig(a, n), mb = af_mig(b, n);
	af_mul(&aa, a, a, n);
	af_mul(&bb, b, b, n);
	/* a square is at least the least magnitude's: the product's
	   interval, of a range that holds 0, reaches below 0 */
	aa.lo = fmax(aa.lo, next_down(ma * ma));
	bb.lo = fmax(bb.lo, next_down(mb * mb));
	af_add(&s, &aa, &bb, n);
	s.lo = fmax(s.lo, 0);
	if (!af_sqrt(z, &s, n)) {
		double top = next_up(sqrt(s.hi));
		af_const(z, top / 2, n);
		z->r = next_up(top / 2);
		z->lo = 0;
		z->hi = top;
	}
}

/* sin or cos of c + h: f(c) + f'(c) h + remainder at most |h|^2 / 2 */
static void trig(af_t *z, const af_t *a, int n, int cosine)
{
	mpfr_t x, s, c;
	double fs, fc, f0, f1, h = af_rad(a, n), lin_part;
	mpfr_inits2(53, x, s, c, (mpfr_ptr)0);
	mpfr_set_d(x, a->c, MPFR_RNDN);
	mpfr_sin_cos(s, c, x, MPFR_RNDN);
	fs = mpfr_get_d(s, MPFR_RNDN);
	fc = mpfr_get_d(c, MPFR_RNDN);
	mpfr_clears(x, s, c, (mpfr_ptr)0);
	f0 = cosine ? fc : fs;       /* f(c), each within u of exact */
	f1 = cosine ? -fs : fc;      /* f'(c) */
	z->c = f0;
	lin_part = 0;
	for (int j = 0; j < n; j++) {
		z->l[j] = f1 * a->l[j];
		lin_part += fabs(z->l[j]);
	}
	z->r = up_add(up_add(up_mul(fabs(f1), a->r), up_mul(h, h) / 2 * (1 + 4 * u)),
		      up_add(up_mul(u, up_add(1, h)), rounding(lin_part + 1, n + 1)));
	clip(z, -1, 1, n);
}

void af_sin(af_t *z, const af_t *a, int n)
{
	trig(z, a, n, 0);
}

void af_cos(af_t *z, const af_t *a, int n)
{
	trig(z, a, n, 1);
}

/* x a + y b (y, b may be NULL), the range the affine form's own: for the
   error terms' coefficients, whose magnitude only is used */
static int is_const(const af_t *a, int n)
{
	if (a->r != 0)
		return 0;
	for (int j = 0; j < n; j++)
		if (a->l[j] != 0)
			return 0;
	return 1;
}

void af_mul_add(af_t *z, const af_t *x, const af_t *a, const af_t *y, const af_t *b, int n)
{
	double s, r, c, l[AF_MAX], rad = 0;
	if (is_const(x, n) && (!y || is_const(y, n))) {
		/* x a + y b with x, y numbers: the coefficients' usual case, as
		   the error of a sum is the sum of its operands' */
		af_t zero;
		if (!y) {
			af_const(&zero, 0, n);
			y = &zero, b = &zero;
		}
		lin(z, x->c, a, y->c, b, n);
		return;
	}
	const af_t *f[2][2] = {{x, a}, {y, b}};
	c = 0;
	s = 0;
	r = 0;
	for (int j = 0; j < n; j++)
		l[j] = 0;
	for (int t = 0; t < (y ? 2 : 1); t++) {
		const af_t *p = f[t][0], *q = f[t][1];
		double rp = af_rad(p, n) - p->r, rq = af_rad(q, n) - q->r, quad, shift, d;
		rp = rp > 0 ? up_add(rp, rp * 0x1p-50) : 0;
		rq = rq > 0 ? up_add(rq, rq * 0x1p-50) : 0;
		shift = quadratic(p, q, n, &quad);
		d = p->c * q->c + shift;
		c += d;
		s += fabs(p->c * q->c) + fabs(shift) + fabs(c);
		r = up_add(r, up_add(up_add(up_mul(fabs(p->c), q->r), up_mul(fabs(q->c), p->r)),
				     up_add(up_add(up_mul(rp, q->r), up_mul(p->r, rq)), up_add(up_mul(p->r, q->r), quad))));
		for (int j = 0; j < n; j++) {
			double u1 = p->c * q->l[j], u2 = q->c * p->l[j];
			l[j] += u1 + u2;
			s += fabs(u1) + fabs(u2) + fabs(l[j]);
		}
	}
	z->c = c;
	for (int j = 0; j < n; j++) {
		z->l[j] = l[j];
		rad += fabs(l[j]);
	}
	z->r = up_add(r, rounding(s, 4 * n + 6));
	rad = up_add(up_add(rad, rad * 0x1p-50), z->r);
	z->lo = next_down(c - rad);
	z->hi = next_up(c + rad);
}
