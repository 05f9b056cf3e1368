/* SPDX-License-Identifier: MIT */
/* dd-bound -- the double-word helpers' own rounding errors (dd-bound.h).

   The facts used, for rounding to nearest with u = 2^-p and no underflow:
   fl(v) is within u |v| of v, so |fl(v)| <= (1 + u) |v|; the two-sum and
   the two-product (fma or Dekker's split, the same bits) are exact, their
   error part at most u times their rounded part; Fast2Sum(a, b), the
   helpers' renormalization, is exact when |b| <= |a| or a = 0, and
   otherwise within u (|b| + 2u |a + b|) or so (fast_sum).  Each helper is
   followed operation by operation; the comments name the helper's
   variables. */
#include "dd-bound.h"

#include <math.h>

#include "affine.h"

/* 1 + u, rounded up, for every p >= 50 */
#define ONE_U (1 + 0x1p-50)


static double add3(double a, double b, double c)
{
	return up_add(up_add(a, b), c);
}

double ddb_add(ddmag_t x, ddmag_t y, int p, double *lo)
{
	const double u = ldexp(1.0, -p);
	/* s = two_sum(x.hi, y.hi): |s.lo| <= u |s.hi| <= u (1 + u)(|x.hi| +
	   |y.hi|), and at most the smaller of |x.hi| and |y.hi| */
	double sl = fmin(up_mul(u, up_mul(ONE_U, up_add(x.h, y.h))), fmin(x.h, y.h));
	/* t = x.lo + y.lo, rounded; lo = s.lo + t, rounded */
	double t = up_add(x.l, y.l), err = up_mul(u, t);
	t = up_mul(ONE_U, t);
	err = up_add(err, up_mul(u, up_add(sl, t)));
	*lo = up_mul(ONE_U, up_add(sl, t));
	return err;
}

double ddb_mul(ddmag_t x, ddmag_t y, int p, double *lo)
{
	const double u = ldexp(1.0, -p);
	/* p = two_prod(x.hi, y.hi): |p.lo| <= u (1 + u) |x.hi| |y.hi| */
	double pl = up_mul(u, up_mul(ONE_U, up_mul(x.h, y.h)));
	/* x.lo y.lo is left out; t1 = x.hi y.lo, t2 = x.lo y.hi, t = t1 + t2,
	   lo = p.lo + t, each rounded */
	double t1 = up_mul(x.h, y.l), t2 = up_mul(x.l, y.h);
	double err = up_add(up_mul(x.l, y.l), up_mul(u, up_add(t1, t2)));
	double t = up_mul(ONE_U, up_mul(ONE_U, up_add(t1, t2)));
	err = add3(err, up_mul(u, t), up_mul(u, up_add(pl, up_mul(ONE_U, t))));
	*lo = up_mul(ONE_U, up_add(pl, up_mul(ONE_U, t)));
	return err;
}

/* Fast2Sum(a, b), |a| <= amax, |b| <= bmax: s = a + b, z = s - a, t = b -
   z, each rounded; s + t is off a + b by e_z - e_t (the roundings of z
   and t), where |s - a| <= bmax + u |a + b| =: A1 and |b - z| <= u |a + b|
   + u A1 =: A2: at most u (A1 + A2) (0 where |b| <= |a|, which is not
   known here); its lo part, t, is at most (1 + u) A2. */
static double fast_sum(double amax, double bmax, int p, double *lo)
{
	const double u = ldexp(1.0, -p);
	double ab = up_mul(ONE_U, up_add(amax, bmax));
	double a1 = up_add(bmax, up_mul(u, ab));
	double a2 = up_add(up_mul(u, ab), up_mul(u, a1));
	*lo = up_mul(ONE_U, a2);
	return up_mul(u, up_add(a1, a2));
}

/* The quotient q = x.hi / y.hi, m = y q (a product helper), n = ((x.hi -
   m.hi) - m.lo) + x.lo, r = n / y.hi, then Fast2Sum(q, r).  With X, Y the
   operands' values and N = X - Y q exactly, X/Y = q + N/Y, and the result
   is q + (N - e_m + e_1 + e_2 + e_3)/y.hi + e_4 (+ Fast2Sum's): its error
   N (1/y.hi - 1/Y) + (e_1 + e_2 + e_3 - e_m)/y.hi + e_4, where |N| <=
   |x.lo| + u |x.hi| + |y.lo| |q| (q = x.hi/y.hi (1 + d), |d| <= u). */
double ddb_div(ddmag_t x, ddmag_t y, double ymin, int p, double *lo)
{
	const double u = ldexp(1.0, -p);
	double q, ml, em, nN, a1, a2, a3, n3, r, err, fe, flo;
	if (!(ymin > 0))
		return INFINITY;
	q = up_mul(ONE_U, up_rounded(x.h / ymin));
	em = ddb_mul(y, (ddmag_t){q, 0}, p, &ml);
	nN = add3(x.l, up_mul(u, x.h), up_mul(y.l, q));
	/* x.hi - m.hi = N - x.lo - e_m + m.lo exactly */
	a1 = add3(nN, x.l, up_add(em, ml));
	a2 = up_add(up_mul(ONE_U, a1), ml);
	a3 = up_add(up_mul(ONE_U, a2), x.l);
	n3 = up_mul(ONE_U, a3);
	r = up_mul(ONE_U, up_rounded(n3 / ymin));
	err = up_rounded(up_mul(nN, y.l) / ymin / ymin);
	err = up_add(err, up_rounded(add3(up_mul(u, add3(a1, a2, a3)), em, 0) / ymin));
	err = up_add(err, up_mul(u, r));
	fe = fast_sum(q, r, p, &flo);
	*lo = flo;
	return up_add(err, fe);
}

/* s = sqrt(x.hi) rounded, m = s s exactly, n = ((x.hi - m.hi) - m.lo) +
   x.lo, r = n / (2 s), then Fast2Sum(s, r).  With N = X - s^2 exactly,
   sqrt(X) = s + N/(sqrt(X) + s), and the result s + (N + e_1 + e_2 +
   e_3)/(2s) + e_4 is off by N^2/(2 s (sqrt(X) + s)^2) + (e_1 + e_2 +
   e_3)/(2s) + e_4 (+ Fast2Sum's); s >= sqrt(xmin) (1 - u), and |N| <=
   (2u + u^2) |x.hi| + |x.lo|. */
double ddb_sqrt(ddmag_t x, double xmin, int p, double *lo)
{
	const double u = ldexp(1.0, -p);
	double smin, s, ml, nN, a1, a2, a3, r, err, fe, flo;
	if (!(xmin > 0))
		return INFINITY;
	smin = nextafter(sqrt(xmin), 0) * (1 - 0x1p-50);
	s = up_mul(ONE_U, up_rounded(sqrt(x.h)));
	ml = up_mul(u, up_mul(ONE_U, up_mul(s, s)));
	nN = up_add(up_mul(up_mul(ONE_U, 2 * u), x.h), x.l);
	/* x.hi - m.hi = (x.hi - s^2) + m.lo exactly */
	a1 = up_add(up_mul(up_mul(ONE_U, 2 * u), x.h), ml);
	a2 = up_add(up_mul(ONE_U, a1), ml);
	a3 = up_add(up_mul(ONE_U, a2), x.l);
	r = up_mul(ONE_U, up_rounded(up_mul(ONE_U, a3) / (2 * smin)));
	err = up_rounded(up_mul(nN, nN) / (8 * smin * smin * smin * (1 - 0x1p-50)));
	err = up_add(err, up_rounded(up_mul(u, add3(a1, a2, a3)) / (2 * smin)));
	err = up_add(err, up_mul(u, r));
	fe = fast_sum(s, r, p, &flo);
	*lo = flo;
	return up_add(err, fe);
}

/* x / y and sqrt(x) rounded up, for x, y > 0 */
static double up_div(double x, double y)
{
	return up_rounded(x / y);
}

static double down_sqrt(double x)
{
	return nextafter(sqrt(x), 0) * (1 - 0x1p-50);
}

/* sqrt_q(add_qq(mul_dd(a, a), mul_dd(b, b))), relative to sqrt(X), X =
   a^2 + b^2, the operands exact.  The two-products are exact, their lo
   parts at most u their hi parts.  add_qq: s = two_sum(P.hi, Q.hi), |s.lo|
   <= u s.hi; t = P.lo + Q.lo within u^2 (1 + u) s.hi of the exact sum and
   at most u (1 + u)^2 s.hi; lo = s.lo + t within u^2 (2 + 2u + u^2) s.hi;
   so the argument x = s.hi + lo is within delta X of X, delta = u^2 (3 +
   3u + u^2)/(1 - 2u - u^2) (s.hi >= X (1 - 2u - u^2)), and its lo part
   within kappa x.hi, kappa = u (1 + u)(2 + 2u + u^2): pointwise, down to
   X = 0, where s = sqrt(x.hi) = 0 and the helper returns 0.  sqrt_q, as
   ddb_sqrt follows it, in units of x.hi (every term below is homogeneous
   in it: x.hi = 1 is the general case): s = sqrt(x.hi)(1 + alpha),
   |alpha| <= u; x.hi - m.hi exact (Sterbenz); D = x.hi - s^2 at most 2u
   + u^2, its rounding e_1 at most u D; n = (D + e_1) + x.lo at most nu =
   2u + u^2 + u (2u + u^2) + kappa, its rounding e_2 at most u nu; r = n/(2s) (1 + theta); Fast2Sum(s, r) exact, |r| far below
   s.  With N = x - s^2 (|N| <= mu = 2u + u^2 + kappa) and Y = sqrt(x) =
   s + N/(Y + s) >= sqrt(1 - kappa), the result s + r is off Y by N^2/(2s
   (Y + s)^2) + (e_1 + e_2)/(2s) + theta n/(2s): relative to Y at most
   eps = mu^2/(2 (1 - u) (sqrt(1 - kappa) + 1 - u)^2 sqrt(1 - kappa)) + u
   (2u + u^2 + 2 nu)/(2 (1 - u) sqrt(1 - kappa)).  Y = sqrt(X) sqrt(1 +
   d), |d| <= delta: the result is within (1 + eps)(1 + eta) - 1 of
   sqrt(X), eta = delta/(1 + sqrt(1 - delta)).  Its lo part, Fast2Sum's,
   is at most u (1 + u) times its value. */
double ddb_sqrt_squares(int p, double *lo_rel)
{
	const double u = ldexp(1.0, -p);
	double kappa = up_mul(up_mul(u, ONE_U), up_add(up_add(2, 2 * u), up_mul(u, u)));
	double w = up_add(2 * u, up_mul(u, u));    /* 2u + u^2 */
	double delta = up_div(up_mul(u * u, up_add(up_add(3, 3 * u), up_mul(u, u))), (1 - 0x1p-48));    /* at most 1 - 2u - u^2 for p >= 50 */
	double nu = add3(w, up_mul(u, w), kappa), mu = up_add(w, kappa);
	double sk = down_sqrt(1 - kappa), one_u = 1 - 0x1p-50;    /* at most 1 - u */
	double t1 = up_div(up_mul(mu, mu), 2 * one_u * (sk + one_u) * (sk + one_u) * sk * (1 - 0x1p-50));
	double t2 = up_div(up_mul(u, up_add(w, 2 * nu)), 2 * one_u * sk * (1 - 0x1p-50));
	double eps = up_add(t1, t2), eta = up_div(delta, 1 + down_sqrt(1 - delta));
	double rel = add3(eps, eta, up_mul(eps, eta));
	*lo_rel = up_mul(up_mul(u, ONE_U), 1 + rel + 0x1p-50);
	return rel;
}

/* ---- the kernel's quantities */

ddq_t ddq_exact(double m, double e, double l)
{
	return (ddq_t){m, e, l};
}

static ddmag_t computed(ddq_t a)
{
	/* |hi| = |computed - lo| <= m + e + l */
	return (ddmag_t){add3(a.m, a.e, a.l), a.l};
}

ddq_t ddq_add(ddq_t a, ddq_t b, int p)
{
	ddq_t r;
	double own = ddb_add(computed(a), computed(b), p, &r.l);
	r.m = up_add(a.m, b.m);
	r.e = add3(a.e, b.e, own);
	return r;
}

ddq_t ddq_mul(ddq_t a, ddq_t b, int p)
{
	ddq_t r;
	double own = ddb_mul(computed(a), computed(b), p, &r.l);
	r.m = up_mul(a.m, b.m);
	/* a~ b~ - a b = a (b~ - b) + b (a~ - a) + (a~ - a)(b~ - b) */
	r.e = add3(up_mul(a.m, b.e), up_mul(b.m, a.e), up_add(up_mul(a.e, b.e), own));
	return r;
}

ddq_t ddq_hi(ddq_t a)
{
	return (ddq_t){a.m, up_add(a.e, a.l), 0};
}

ddq_t ddq_round(ddq_t a, int p)
{
	const double u = ldexp(1.0, -p);
	/* hi + lo, rounded: the computed value, rounded once */
	return (ddq_t){a.m, up_add(a.e, up_mul(u, up_add(a.m, a.e))), 0};
}

ddq_t ddq_fadd(ddq_t a, ddq_t b, int p)
{
	const double u = ldexp(1.0, -p);
	ddq_t r;
	r.m = up_add(a.m, b.m);
	r.e = up_add(a.e, b.e);
	r.e = up_add(r.e, up_mul(u, up_add(r.m, r.e)));
	r.l = 0;
	return r;
}

ddq_t ddq_fmul(ddq_t a, ddq_t b, int p)
{
	const double u = ldexp(1.0, -p);
	ddq_t r;
	r.m = up_mul(a.m, b.m);
	r.e = add3(up_mul(a.m, b.e), up_mul(b.m, a.e), up_mul(a.e, b.e));
	r.e = up_add(r.e, up_mul(u, up_add(r.m, r.e)));
	r.l = 0;
	return r;
}
