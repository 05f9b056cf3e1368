/* SPDX-License-Identifier: MIT */
/* dd -- the double-word arithmetic that the compensated evaluation of the
   accurate style prints its nodes with */
#include "dd.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include <gmp.h>
#include <mpfr.h>

#include "affine.h"
#include "dd-bound.h"
#include "util.h"

/* Each line of the helpers, with $P for the prefix, $T for the type, $Q
   for the qualifier, $INLINE for "inline " unless the qualifier has it,
   and $SQRT for sqrt in the type; lines that begin with
   "d|" are only for double, "l|" only for long double. */
static const char *const helpers[] = {
	"",
	"/* Double-word arithmetic: a value is the unevaluated sum hi + lo.  Sums",
	"   and products do not renormalize, so lo may reach a few ulps of hi (more",
	"   after a cancellation); every operation uses both parts, and the result",
	"   is rounded once, as hi + lo.  Sums by Knuth's two-sum and products by fma",
	"   (where it is an instruction, or AXISROT__FMA is defined; else by",
	"   Dekker's split, which gives the same)",
	"   are exact; the rest rounds to about twice the precision of $T.  It",
	"   needs round to nearest and no contraction or reassociation by the",
	"   compiler (no -ffast-math). */",
	"/* Every helper but the rare reductions is inlined where it is called, the",
	"   sin and cos too: a function of its own would be compiled for the",
	"   baseline, not for the caller's clone, and call libm's fma for each",
	"   exact product instead of the clone's fma instruction. */",
	"#if defined(__GNUC__)",
	"#define $P_INLINE static $INLINE__attribute__((always_inline, unused))",
	"#define $P_FN static $INLINE__attribute__((unused))",
	"#else",
	"#define $P_INLINE static $INLINE",
	"#define $P_FN static $INLINE",
	"#endif",
	"typedef struct {",
	"\t$T hi, lo;",
	"} $P;",
	"",
	"$Q$P_INLINE $P $P_make($T hi, $T lo)",
	"{",
	"\t$P r;",
	"\tr.hi = hi;",
	"\tr.lo = lo;",
	"\treturn r;",
	"}",
	"",
	"/* the value rounded to $T */",
	"$Q$P_INLINE $T $P_round($P x)",
	"{",
	"\treturn x.hi + x.lo;",
	"}",
	"",
	"/* a + b renormalized, for |a| >= |b| or a = 0 */",
	"$Q$P_INLINE $P $P_fast($T a, $T b)",
	"{",
	"\t$T s = a + b;",
	"\treturn $P_make(s, b - (s - a));",
	"}",
	"",
	"$Q$P_INLINE $P $P_add_dd($T a, $T b)",
	"{",
	"\t$T s = a + b, bb = s - a;",
	"\treturn $P_make(s, (a - (s - bb)) + (b - bb));",
	"}",
	"",
	"$Q$P_INLINE $P $P_add_qd($P x, $T b)",
	"{",
	"\t$P s = $P_add_dd(x.hi, b);",
	"\treturn $P_make(s.hi, s.lo + x.lo);",
	"}",
	"",
	"$Q$P_INLINE $P $P_add_qq($P x, $P y)",
	"{",
	"\t$P s = $P_add_dd(x.hi, y.hi);",
	"\treturn $P_make(s.hi, s.lo + (x.lo + y.lo));",
	"}",
	"",
	"/* x / p for p a power of two: exact but for underflow */",
	"$Q$P_INLINE $P $P_div2_qd($P x, $T p)",
	"{",
	"\treturn $P_make(x.hi / p, x.lo / p);",
	"}",
	"",
	"/* (x.hi + x.lo) / p rounded once, p a power of two at least 1: the sum",
	"   rounded, then divided, which is exact unless the quotient is below",
	"   the least normal, where it rounds again, to the subnormal grid g.",
	"   That second rounding is wrong only where s / p was a tie, half way",
	"   between two multiples of g (no such midpoint lies strictly between s",
	"   and the exact sum, which is within half an ulp of s, finer than g p/2):",
	"   then the sum's error e says which side the exact value is on. */",
	"$Q$P_INLINE $T $P_round_div2($P x, $T p)",
	"{",
	"\t$T s = x.hi + x.lo, q = s / p;",
	"\tif ($FABS(q) <= $MIN) {",
	"\t\t$T g = $MIN * $EPSILON, bb = s - x.hi, e = (x.hi - (s - bb)) + (x.lo - bb), d = s - q * p;",
	"\t\tif (2 * $FABS(d) == g * p && ((d > 0 && e > 0) || (d < 0 && e < 0)))",
	"\t\t\tq += d > 0 ? g : -g;",
	"\t}",
	"\treturn q;",
	"}",
	"",
	"$Q$P_INLINE $P $P_neg($P x)",
	"{",
	"\treturn $P_make(-x.hi, -x.lo);",
	"}",
	"",
	"$Q$P_INLINE $P $P_sub_dd($T a, $T b)",
	"{",
	"\treturn $P_add_dd(a, -b);",
	"}",
	"",
	"$Q$P_INLINE $P $P_sub_qd($P x, $T b)",
	"{",
	"\treturn $P_add_qd(x, -b);",
	"}",
	"",
	"$Q$P_INLINE $P $P_sub_dq($T a, $P y)",
	"{",
	"\treturn $P_add_qd($P_neg(y), a);",
	"}",
	"",
	"$Q$P_INLINE $P $P_sub_qq($P x, $P y)",
	"{",
	"\treturn $P_add_qq(x, $P_neg(y));",
	"}",
	"",
	"#if defined($FAST_FMA) || defined(__CUDA_ARCH__)$FMA_SWITCH",
	"$Q$P_INLINE $P $P_mul_dd($T a, $T b)",
	"{",
	"\t$T p = a * b;",
	"l|\tif (!($FABS(p) >= $TINY_PRODUCT))    /* see the split's version */",
	"l|\t\treturn $P_make(p, 0);",
	"\treturn $P_make(p, $FMA(a, b, -p));",
	"}",
	"#else",
	"/* Veltkamp's split: hi holds the upper half of the bits of a, lo = a - hi;",
	"   scaled down first where the product by the splitter would overflow */",
	"$Q$P_INLINE $P $P_split($T a)",
	"{",
	"\tconst $T splitter = ($T)(1ULL << (($MANT + 1) / 2)) + 1, two64 = 18446744073709551616.0$L;",
	"\tconst int big = $FABS(a) > $MAX / two64;",
	"\t$T down = big ? 1 / two64 : 1, up = big ? two64 : 1;",
	"\t$T as = a * down, c = splitter * as, hi = (c - (c - as)) * up;",
	"\treturn $P_make(hi, a - hi);",
	"}",
	"",
	"d|/* The error of p = a b, |p| below 2^(2p) times the least normal, as fma",
	"d|   gives it: exact down to 2^-969, below rounded once to the subnormal",
	"d|   grid.  With the smaller factor scaled by 2^1000, the split gives",
	"d|   a b 2^1000 = P + E exactly, and D = P - p 2^1000 is exact (Sterbenz).",
	"d|   D + E is rounded to double, then scaled back, which rounds again, and",
	"d|   the two give fma's one rounding: for a normal p the error has at most",
	"d|   p's 53 bits, so D + E is exact; for a subnormal p it is at most half",
	"d|   the grid, 2^-1075, the one midpoint within reach, which D + E can",
	"d|   round to only from below, and which rounds to zero as those values do. */",
	"d|$Q$P_FN $T $P_tiny_error($T a, $T b, $T p)",
	"d|{",
	"d|\tconst $T up = 3.2733906078961419e150, down = 3.0549363634996047e-151;    /* 2^500, 2^-500 */",
	"d|\t$T s = a, t = b, big;",
	"d|\t$P x, z;",
	"d|\tif (a == 0 || b == 0)",
	"d|\t\treturn 0;",
	"d|\tif ($FABS(a) <= $FABS(b))",
	"d|\t\ts = a * up * up;",
	"d|\telse",
	"d|\t\tt = b * up * up;",
	"d|\tbig = s * t;",
	"d|\tif (!($FABS(big) >= $TINY_PRODUCT))    /* |a b| < 2^-1916: a zero of its sign, as p */",
	"d|\t\treturn p;",
	"d|\tx = $P_split(s), z = $P_split(t);",
	"d|\treturn ((big - p * up * up) + (((x.hi * z.hi - big) + x.hi * z.lo + x.lo * z.hi) + x.lo * z.lo)) * down * down;",
	"d|}",
	"",
	"/* Dekker's exact product, where fma is not an instruction: the same result */",
	"d|/* The exact product; below 2^(2p) times the least normal, where the",
	"d|   split's partial products could be subnormal, its error as fma rounds",
	"d|   it, so that every build gives the same bits. */",
	"l|/* The exact product; below 2^(2p) times the least normal, where its",
	"l|   error or the split's partial products could be subnormal and fma and",
	"l|   the split would not agree, the rounded product alone, so that every",
	"l|   build gives the same bits (such products are far below an ulp of",
	"l|   anything the rotations compute from them). */",
	"$Q$P_INLINE $P $P_mul_dd($T a, $T b)",
	"{",
	"\t$P x, y;",
	"\t$T p = a * b;",
	"\tif (!($FABS(p) >= $TINY_PRODUCT))",
	"d|\t\treturn $P_make(p, $P_tiny_error(a, b, p));",
	"l|\t\treturn $P_make(p, 0);",
	"\tx = $P_split(a), y = $P_split(b);",
	"\treturn $P_make(p, ((x.hi * y.hi - p) + x.hi * y.lo + x.lo * y.hi) + x.lo * y.lo);",
	"}",
	"#endif",
	"",
	"$Q$P_INLINE $P $P_mul_qd($P x, $T b)",
	"{",
	"\t$P p = $P_mul_dd(x.hi, b);",
	"\treturn $P_make(p.hi, p.lo + x.lo * b);",
	"}",
	"",
	"$Q$P_INLINE $P $P_mul_qq($P x, $P y)",
	"{",
	"\t$P p = $P_mul_dd(x.hi, y.hi);",
	"\treturn $P_make(p.hi, p.lo + (x.hi * y.lo + x.lo * y.hi));",
	"}",
	"",
	"/* quotients: q = a / b, then the remainder a - q b, computed exactly",
	"   (Sterbenz), divided by b */",
	"$Q$P_INLINE $P $P_div_dd($T a, $T b)",
	"{",
	"\t$T q = a / b;",
	"\t$P m = $P_mul_dd(q, b);",
	"\treturn $P_fast(q, ((a - m.hi) - m.lo) / b);",
	"}",
	"",
	"$Q$P_INLINE $P $P_div_qd($P x, $T b)",
	"{",
	"\t$T q = x.hi / b;",
	"\t$P m = $P_mul_dd(q, b);",
	"\treturn $P_fast(q, (((x.hi - m.hi) - m.lo) + x.lo) / b);",
	"}",
	"",
	"$Q$P_INLINE $P $P_div_dq($T a, $P y)",
	"{",
	"\t$T q = a / y.hi;",
	"\t$P m = $P_mul_qd(y, q);",
	"\treturn $P_fast(q, ((a - m.hi) - m.lo) / y.hi);",
	"}",
	"",
	"$Q$P_INLINE $P $P_div_qq($P x, $P y)",
	"{",
	"\t$T q = x.hi / y.hi;",
	"\t$P m = $P_mul_qd(y, q);",
	"\treturn $P_fast(q, (((x.hi - m.hi) - m.lo) + x.lo) / y.hi);",
	"}",
	"",
	"/* one Newton step from the rounded square root; x >= 0 */",
	"$Q$P_INLINE $P $P_sqrt_q($P x)",
	"{",
	"\t$T s = $SQRT(x.hi);",
	"\t$P m;",
	"\tif (s == 0)",
	"\t\treturn $P_make(s, 0);",
	"\tm = $P_mul_dd(s, s);",
	"\treturn $P_fast(s, (((x.hi - m.hi) - m.lo) + x.lo) / (2 * s));",
	"}",
	"",
	"$Q$P_INLINE $P $P_sqrt_d($T a)",
	"{",
	"\treturn $P_sqrt_q($P_make(a, 0));",
	"}",
	"",
	"/* Payne and Hanek's reduction, for |x| beyond Cody and Waite's: x (2/pi)",
	"   exactly enough.  |x| = M 2^E with M an integer of 64 bits; 2/pi is",
	"   sum t[i] 2^-32(i+1), its bits computed by MPFR; the limbs before t[i0]",
	"   make multiples of 4, so the window of $NW limbs from there gives the",
	"   quadrant and at least 190 bits of the fraction: more than the 2^-61 (or",
	"   less) that x comes to a multiple of pi/2, and 2^-106 of the rest.  The",
	"   fraction, as a double-word, times pi/2 is r; *quadrant gets x's. */",
	"$Q$P_FN $P $P_reduce_big($T x, int *quadrant)",
	"{",
	"\tconst uint32_t t[] = {$TWO_OVER_PI_LIMBS};",
	"\tuint32_t q[$NW + 2], c[6];",
	"\tint e, i0, s, k, neg = 0;",
	"\tuint64_t mant, w[2];",
	"\t$P r;",
	"\tmant = (uint64_t)$LDEXP($FREXP($FABS(x), &e), 64);",
	"\te -= 64;",
	"\ti0 = e > 34 ? (e - 2) / 32 - 1 : 0;",
	"\ts = 32 * (i0 + $NW) - e;    /* the bits of q below the point */",
	"\tw[0] = mant & 0xffffffffu;",
	"\tw[1] = mant >> 32;",
	"\tfor (k = 0; k < $NW + 2; k++)",
	"\t\tq[k] = 0;",
	"\t/* q = M times the window, least significant limb first */",
	"\tfor (int l = 0; l < 2; l++) {",
	"\t\tuint64_t carry = 0;",
	"\t\tfor (k = 0; k < $NW; k++) {",
	"\t\t\tuint64_t v = (uint64_t)t[i0 + $NW - 1 - k] * w[l] + q[k + l] + carry;",
	"\t\t\tq[k + l] = (uint32_t)v;",
	"\t\t\tcarry = v >> 32;",
	"\t\t}",
	"\t\tq[$NW + l] = (uint32_t)carry;",
	"\t}",
	"\t/* the quadrant: bits s and s+1; the fraction: the 192 bits below */",
	"\tfor (k = -1; k < 6; k++) {",
	"\t\tint b = s - 32 * (k + 1), n = b / 32, o = b % 32;",
	"\t\tuint32_t v = q[n] >> o;",
	"\t\tif (o && n + 1 < $NW + 2)",
	"\t\t\tv |= q[n + 1] << (32 - o);",
	"\t\tif (k < 0)",
	"\t\t\t*quadrant = (int)(v & 3);",
	"\t\telse",
	"\t\t\tc[k] = v;",
	"\t}",
	"\tif (c[0] >> 31) {    /* f >= 1/2: the next quadrant, and f - 1 = -(1 - f) */",
	"\t\tuint32_t carry = 1;",
	"\t\t*quadrant = (*quadrant + 1) & 3;",
	"\t\tneg = 1;",
	"\t\tfor (k = 5; k >= 0; k--) {",
	"\t\t\tc[k] = ~c[k] + carry;",
	"\t\t\tcarry = carry && c[k] == 0 ? 1u : 0u;",
	"\t\t}",
	"\t}",
	"\tr = $P_make(0, 0);",
	"\tfor (k = 0; k < 6; k++)",
	"\t\tr = $P_add_qd(r, $LDEXP(($T)c[k], -32 * (k + 1)));",
	"\tr = $P_mul_qq(r, $P_make($PIO2_HI, $PIO2_LO));",
	"\tif (neg)",
	"\t\tr = $P_neg(r);",
	"\tif (x < 0) {",
	"\t\t*quadrant = (4 - *quadrant) & 3;",
	"\t\tr = $P_neg(r);",
	"\t}",
	"\treturn r;",
	"}",
	"",
	"/* sin and cos as double-words */",
	"typedef struct {",
	"\t$P s, c;",
	"} $P_sc;",
	"",
	"/* sin and cos of x = q pi/2 + y + yl, for y + yl a double-word (or yl =",
	"   0), |y| <= $XMAX.  y + yl = n pi/128 + d: n to the nearest integer, d by",
	"   Cody and Waite's reduction with pi/128 in four parts, the first three",
	"   $TBITS bits long so that their products by n are exact, and y - n p1 too",
	"   (Sterbenz); n + 64 q from here on.  Then, with |d| <= pi/256 and A, B",
	"   the table's sin and cos of n pi/128 (its entries n and n + 64, mod",
	"   256), sin x = A cos d + B sin d and cos x = B cos d - A sin d: the",
	"   products by d and d^2/2 exact, added to A and B exactly (|A|, |B| are 0",
	"   or at least sin(pi/128), about twice |d|), the series' rests from",
	"   d^3/3! and d^4/4! (at most 2^-21) in plain arithmetic, the lo parts to",
	"   first order, and the sum renormalized.  The error is proved (gen/dd.c,",
	"   dd_kernel_bound and dd_table_bound). */",
	"$Q$P_INLINE $P_sc $P_sincos_table($T y, $T yl, int quadrant)",
	"{",
	"\t/* sin(n pi/128) as a double-word, n = 0 .. 255, from MPFR */",
	"\tstatic const $T tab[256][2] = {$SIN_TABLE};",
	"\t$P_sc out;",
	"\t$P r, z, pa, pb, pc, ph, s1, s2, c1, c2;",
	"\t$T k, dh, dl, hz, sl, cr, ah, al, bh, bl;",
	"\tunsigned n, m;",
	"d|\t/* to the nearest integer, as rint: adding and subtracting 1.5 2^52 */",
	"d|\tk = (y * $INV_PI128 + 6755399441055744.0) - 6755399441055744.0;",
	"l|\tk = rintl(y * $INV_PI128);",
	"\tr = $P_sub_dd(y - k * $PI128_1, k * $PI128_2);",
	"\tr = $P_sub_qd($P_sub_qd(r, k * $PI128_3), k * $PI128_4);",
	"\tn = (unsigned)((unsigned long long)(long long)k + 64u * (unsigned)quadrant) & 255u;",
	"\tm = (n + 64) & 255u;",
	"\tah = tab[n][0], al = tab[n][1], bh = tab[m][0], bl = tab[m][1];",
	"\tdh = r.hi, dl = r.lo + yl;",
	"\t/* d^2 = z.hi + z.lo exactly; sin d - dh and cos d - 1 + z.hi/2, the",
	"\t   lo part dl to first order (sin d = sin dh + dl cos dh + ...) */",
	"\tz = $P_mul_dd(dh, dh);",
	"\thz = ($T)0.5 * z.hi;",
	"\tsl = dl - (dh * z.hi * $SIN_REST + dl * hz);",
	"\tcr = z.hi * z.hi * $COS_REST - (($T)0.5 * z.lo + dh * dl);",
	"\tpb = $P_mul_dd(bh, dh);",
	"\tph = $P_mul_dd(ah, hz);",
	"\ts1 = $P_fast(ah, pb.hi);",
	"\ts2 = $P_fast(s1.hi, -ph.hi);",
	"\tout.s = $P_add_dd(s2.hi, s2.lo + (s1.lo + ((pb.lo - ph.lo) + ((al - al * hz) + (bl * dh + (ah * cr + bh * sl))))));",
	"\tpa = $P_mul_dd(ah, dh);",
	"\tpc = $P_mul_dd(bh, hz);",
	"\tc1 = $P_fast(bh, -pa.hi);",
	"\tc2 = $P_fast(c1.hi, -pc.hi);",
	"\tout.c = $P_add_dd(c2.hi, c2.lo + (c1.lo + ((-pa.lo - pc.lo) + ((bl - bl * hz) - (al * dh - (bh * cr - ah * sl))))));",
	"\treturn out;",
	"}",
	"",
	"/* sin and cos of x: for |x| <= $XMAX the table's on x; beyond, on Payne",
	"   and Hanek's y + yl = x - q pi/2, |y| <= pi/4 */",
	"$Q$P_INLINE $P_sc $P_sincos($T x)",
	"{",
	"\t$P_sc out;",
	"\t$P r;",
	"\tint quadrant;",
	"\tif (!isfinite(x) || x == 0) {    /* sin(-0) = -0 */",
	"\t\tout.s = $P_make($SIN(x), 0);",
	"\t\tout.c = $P_make($COS(x), 0);",
	"\t\treturn out;",
	"\t}",
	"\tif ($FABS(x) <= $XMAX)",
	"\t\treturn $P_sincos_table(x, 0, 0);",
	"\tr = $P_reduce_big(x, &quadrant);",
	"\treturn $P_sincos_table(r.hi, r.lo, quadrant);",
	"}",
	"",
	"/* x degrees reduced exactly: x - 360 j by fmod, then to the nearest",
	"   quarter turn, the rest r in [-45, 45] (x - 90 k is exact: |x| < 360",
	"   has no bits below 2^-44 where it is 45 or more); *quarter gets k mod 4 */",
	"$Q$P_FN $T $P_reduce_deg($T x, int *quarter)",
	"{",
	"\t$T d = $FMOD(x, ($T)360), k = $RINT(d / ($T)90);",
	"\t*quarter = ((int)k + 4) & 3;",
	"\treturn d - k * ($T)90;",
	"}",
	"",
	"/* sin x and 1 - cos x, x in degrees, as double-words: x reduced exactly,",
	"   sin and cos of half the rest in radians (pi/360 a double-word), then",
	"   the quarter turns, exactly: at a multiple of 90 both are exact */",
	"typedef struct {",
	"\t$P s, v;",
	"} $P_sv;",
	"",
	"$Q$P_INLINE $P_sv $P_sinvers_deg($T x)",
	"{",
	"\t$P_sv out;",
	"\t$P_sc h;",
	"\t$P r, s, k, c;",
	"\tint quarter;",
	"\tif (!isfinite(x)) {",
	"\t\tout.s = out.v = $P_make(x - x, 0);",
	"\t\treturn out;",
	"\t}",
	"\tr = $P_mul_qd($P_make($PI360_HI, $PI360_LO), $P_reduce_deg(x, &quarter));",
	"\th = $P_sincos_table(r.hi, r.lo, 0);",
	"\ts = $P_mul_qd($P_mul_qq(h.s, h.c), ($T)2);",
	"\tk = $P_mul_qd($P_mul_qq(h.s, h.s), ($T)2);",
	"\tc = $P_sub_dq(($T)1, k);",
	"\tswitch (quarter) {",
	"\tcase 0: out.s = s; out.v = k; break;",
	"\tcase 1: out.s = c; out.v = $P_add_qd(s, ($T)1); break;",
	"\tcase 2: out.s = $P_neg(s); out.v = $P_sub_dq(($T)2, k); break;",
	"\tdefault: out.s = $P_neg(c); out.v = $P_sub_dq(($T)1, s); break;",
	"\t}",
	"\treturn out;",
	"}",
	"",
	"/* sin and cos of x degrees: the rest in radians, the quarter turns in",
	"   the table's index; each zero (cos 90, sin 180) a zero, made +0 by the",
	"   callers */",
	"$Q$P_INLINE $P_sc $P_sincos_deg($T x)",
	"{",
	"\t$P_sc out;",
	"\t$P r;",
	"\tint quarter;",
	"\tif (!isfinite(x)) {    /* NaN, with no conversion of it to an integer */",
	"\t\tout.s = out.c = $P_make(x - x, 0);",
	"\t\treturn out;",
	"\t}",
	"\tr = $P_mul_qd($P_make($PI180_HI, $PI180_LO), $P_reduce_deg(x, &quarter));",
	"\treturn $P_sincos_table(r.hi, r.lo, quarter);",
	"}",
	"",
	"$Q$P_INLINE $T $P_sind($T x)",
	"{",
	"\treturn isfinite(x) ? $P_round($P_sincos_deg(x).s) + ($T)0 : x - x;",
	"}",
	"",
	"$Q$P_INLINE $T $P_cosd($T x)",
	"{",
	"\treturn isfinite(x) ? $P_round($P_sincos_deg(x).c) + ($T)0 : x - x;",
	"}",
};

/* v, a number of at most 64 bits, exactly: its integer mantissa divided by
   powers of two of at most 2^64, each exact in any binary format (C99 and
   C++11 have no common hexadecimal constant) */
static void print_exact(FILE *out, mpfr_srcptr v, const char *suffix)
{
	mpz_t m;
	mpfr_exp_t e;
	char *digits;
	mpz_init(m);
	e = mpfr_get_z_2exp(m, v);
	while (e < 0 && mpz_sgn(m) != 0 && mpz_even_p(m)) {
		mpz_tdiv_q_2exp(m, m, 1);
		e++;
	}
	if (e > 0) {
		mpz_mul_2exp(m, m, (mp_bitcnt_t)e);
		e = 0;
	}
	digits = mpz_get_str(NULL, 10, m);
	fprintf(out, e ? "(%s.0%s" : "%s.0%s", digits, suffix);
	for (long k = -(long)e; k > 0; k -= 64) {
		mpz_set_ui(m, 1);
		mpz_mul_2exp(m, m, (mp_bitcnt_t)(k > 64 ? 64 : k));
		free(digits);
		digits = mpz_get_str(NULL, 10, m);
		fprintf(out, " / %s.0%s", digits, suffix);
	}
	if (e)
		fputc(')', out);
	free(digits);
	mpz_clear(m);
}

/* pi/n as a double-word of p-bit parts: its high part, or (lo) its low
   part, exactly */
void pi_over_split(long n, int p, mpfr_t hi, mpfr_t lo)
{
	mpfr_t x;
	mpfr_init2(x, 4 * p);
	mpfr_const_pi(x, MPFR_RNDN);
	mpfr_div_ui(x, x, (unsigned long)n, MPFR_RNDN);
	mpfr_set(hi, x, MPFR_RNDN);
	mpfr_sub(x, x, hi, MPFR_RNDN);
	mpfr_set(lo, x, MPFR_RNDN);
	mpfr_clear(x);
}

void print_pi_over(FILE *out, long n, int p, int lo, const char *suffix)
{
	mpfr_t hi, lo_part;
	mpfr_inits2((mpfr_prec_t)p, hi, lo_part, (mpfr_ptr)0);
	pi_over_split(n, p, hi, lo_part);
	print_exact(out, lo ? lo_part : hi, suffix);
	mpfr_clears(hi, lo_part, (mpfr_ptr)0);
	mpfr_free_cache();
}

/* The constants of the sine and cosine kernel for a type of p bits. */
typedef struct {
	mpfr_t pired[4];       /* pi/128 = p1 + p2 + p3 + p4 */
	mpfr_t pio2_hi, pio2_lo;   /* pi/2 as a double-word of the type */
	mpz_t two_over_pi;     /* floor(2/pi 2^(32 nlimbs)) */
	int nlimbs;
} kernel_t;

/* Limbs of 2/pi beyond the window's start at the type's largest exponent,
   and the window (see the helpers' Payne-Hanek comment) */
#define WINDOW_DOUBLE 10
#define WINDOW_LONG_DOUBLE 12

/* Cody and Waite's reduction: x = n pi/128 + d for |x| <= XMAX, n below
   2^26 (double, 1e6) or 2^36 (long double, 1e9), so that the products of
   n by parts of TBITS bits are exact; 128/pi as the type holds it */
#define RED_N 128
#define TBITS 27
#define INV_PI128 "40.74366543152520595683424342"

static void kernel_init(kernel_t *k, int p)
{
	mpfr_t pi, rest;
	mpfr_inits2(512, pi, rest, (mpfr_ptr)0);
	mpfr_const_pi(pi, MPFR_RNDN);
	mpfr_div_ui(rest, pi, RED_N, MPFR_RNDN);
	for (int i = 0; i < 4; i++) {
		mpfr_init2(k->pired[i], i < 3 ? TBITS : p);
		mpfr_set(k->pired[i], rest, MPFR_RNDN);
		mpfr_sub(rest, rest, k->pired[i], MPFR_RNDN);    /* exact at 512 bits */
	}
	/* pi/2 = hi + lo in the type */
	mpfr_init2(k->pio2_hi, p);
	mpfr_init2(k->pio2_lo, p);
	mpfr_div_2ui(rest, pi, 1, MPFR_RNDN);
	mpfr_set(k->pio2_hi, rest, MPFR_RNDN);
	mpfr_sub(rest, rest, k->pio2_hi, MPFR_RNDN);
	mpfr_set(k->pio2_lo, rest, MPFR_RNDN);
	/* 2/pi in limbs of 32 bits, as many as the largest exponent reaches:
	   e - 64 < 2^(exponent bits), i0 <= (e - 2) / 32 - 1, and the window */
	{
		int emax = p > 53 ? 16384 : 1024, window = p > 53 ? WINDOW_LONG_DOUBLE : WINDOW_DOUBLE;
		mpfr_t t;
		k->nlimbs = (emax - 64 - 2) / 32 - 1 + window + 1;
		mpfr_init2(t, (mpfr_prec_t)(32 * k->nlimbs + 128));
		mpfr_const_pi(t, MPFR_RNDN);
		mpfr_ui_div(t, 2, t, MPFR_RNDN);
		mpfr_mul_2ui(t, t, (unsigned long)(32 * k->nlimbs), MPFR_RNDN);
		mpz_init(k->two_over_pi);
		mpfr_get_z(k->two_over_pi, t, MPFR_RNDD);
		mpfr_clear(t);
	}
	mpfr_clears(pi, rest, (mpfr_ptr)0);
	mpfr_free_cache();    /* of pi */
}

/* The limbs of 2/pi, most significant first, as C constants. */
static void print_limbs(FILE *out, const kernel_t *k)
{
	mpz_t limb, rest;
	mpz_init(limb);
	mpz_init_set(rest, k->two_over_pi);
	for (int i = 0; i < k->nlimbs; i++) {
		mpz_tdiv_q_2exp(limb, rest, (mp_bitcnt_t)(32 * (k->nlimbs - 1 - i)));
		fprintf(out, "%s0x%08lxu", i == 0 ? "" : i % 6 == 0 ? ",\n\t\t" : ", ", mpz_get_ui(limb));
		mpz_mul_2exp(limb, limb, (mp_bitcnt_t)(32 * (k->nlimbs - 1 - i)));
		mpz_sub(rest, rest, limb);
	}
	mpz_clear(limb);
	mpz_clear(rest);
}

static void kernel_clear(kernel_t *k)
{
	for (int i = 0; i < 4; i++)
		mpfr_clear(k->pired[i]);
	mpfr_clears(k->pio2_hi, k->pio2_lo, (mpfr_ptr)0);
	mpz_clear(k->two_over_pi);
}

/* Coefficient j of a series' tail: (-1)^j / (first + 2j)!, to 128 bits. */
static void tail_coefficient(mpfr_t c, int first, int j)
{
	mpfr_fac_ui(c, (unsigned long)(first + 2 * j), MPFR_RNDN);
	mpfr_ui_div(c, 1, c, MPFR_RNDN);
	if (j % 2)
		mpfr_neg(c, c, MPFR_RNDN);
}

/* sin(n pi/128) as a pair of p-bit numbers hi + lo (initialized to p
   bits), from MPFR's value to 8p bits, and *err at least its distance to
   the exact value; the multiples of pi/2 exactly, and the entries beyond
   the first quadrant its entries' images, exactly, so that the helper is
   odd (sin) and even (cos) bit for bit */
static void sin_entry(int n, int p, mpfr_t hi, mpfr_t lo, double *err)
{
	mpfr_t x;
	n &= 2 * RED_N - 1;
	*err = 0;
	mpfr_set_zero(lo, 1);
	if (n >= RED_N) {    /* sin(pi + a) = -sin a */
		sin_entry(n - RED_N, p, hi, lo, err);
		mpfr_neg(hi, hi, MPFR_RNDN);
		mpfr_neg(lo, lo, MPFR_RNDN);
		return;
	}
	if (n > RED_N / 2) {    /* sin(pi - a) = sin a */
		sin_entry(RED_N - n, p, hi, lo, err);
		return;
	}
	if (n == 0 || n == RED_N / 2) {
		mpfr_set_si(hi, n ? 1 : 0, MPFR_RNDN);
		return;
	}
	mpfr_init2(x, (mpfr_prec_t)(8 * p));
	mpfr_const_pi(x, MPFR_RNDN);
	mpfr_mul_ui(x, x, (unsigned long)n, MPFR_RNDN);
	mpfr_div_ui(x, x, RED_N, MPFR_RNDN);
	mpfr_sin(x, x, MPFR_RNDN);
	mpfr_set(hi, x, MPFR_RNDN);
	mpfr_sub(x, x, hi, MPFR_RNDN);
	mpfr_set(lo, x, MPFR_RNDN);
	mpfr_sub(x, x, lo, MPFR_RNDN);
	mpfr_abs(x, x, MPFR_RNDN);
	/* pi, the product, the quotient and the sine, each within 2^-8p of itself */
	*err = up_add(mpfr_get_d(x, MPFR_RNDU), ldexp(1.0, 4 - 8 * p));
	mpfr_clear(x);
}

static void print_sin_table(FILE *out, int p, const char *suffix)
{
	mpfr_t hi, lo;
	double e;
	mpfr_inits2((mpfr_prec_t)p, hi, lo, (mpfr_ptr)0);
	for (int n = 0; n < 2 * RED_N; n++) {
		sin_entry(n, p, hi, lo, &e);
		fputs(n == 0 ? "\n\t\t{" : n % 2 ? ", {" : ",\n\t\t{", out);
		if (mpfr_zero_p(hi))
			fprintf(out, "0.0%s", suffix);
		else
			print_exact(out, hi, suffix);
		fputs(", ", out);
		if (mpfr_zero_p(lo))    /* a zero as +0 */
			fprintf(out, "0.0%s", suffix);
		else
			print_exact(out, lo, suffix);
		fputc('}', out);
	}
	mpfr_clears(hi, lo, (mpfr_ptr)0);
	mpfr_free_cache();
}

/* The table kernel's series rests, by Horner's rule in z = d^2: sin d - d
   = -d z (1/3! - z/5! + z^2/7! ...), cos d - 1 + z/2 = z^2 (1/4! - z/6! +
   z^2/8! ...), to z^2 in double, z^3 in long double (the first term left
   off 2^-75 of d, 2^-89, beside a u^2 of 2^-106 or 2^-128); coefficient j
   of the sine's (cos = 0) or the cosine's */
static int rest_terms(int p)
{
	return p > 53 ? 4 : 3;
}

static int rest_first(int cos)
{
	return cos ? 4 : 3;
}

static void print_rest(FILE *out, int cos, int p, const char *suffix)
{
	const int n = rest_terms(p);
	mpfr_t c;
	mpfr_init2(c, 128);
	fputc('(', out);
	for (int j = 0; j < n; j++) {
		tail_coefficient(c, rest_first(cos), j);
		mpfr_fprintf(out, "%.25Re%s", c, suffix);
		fputs(j + 2 < n ? " + z.hi * (" : j + 1 < n ? " + z.hi * " : "", out);
	}
	for (int j = 1; j < n; j++)
		fputc(')', out);
	mpfr_clear(c);
}

void dd_print_helpers(FILE *out, const char *prefix, const char *type, const char *qualifier)
{
	int ld = strcmp(type, "long double") == 0;
	kernel_t k;
	kernel_init(&k, ld ? 64 : 53);
	for (size_t i = 0; i < sizeof helpers / sizeof helpers[0]; i++) {
		const char *s = helpers[i];
		if (s[0] && s[1] == '|') {
			if ((s[0] == 'l') != ld)
				continue;
			s += 2;
		}
		for (; *s; s++) {
			const char *l = ld ? "l" : "", *L = ld ? "L" : "";
			if (*s != '$') {
				fputc(*s, out);
				continue;
			}
			if (strncmp(s, "$TINY_PRODUCT", 13) == 0)    /* the least normal times 2^(2p) */
				fputs(ld ? "(LDBL_MIN * 340282366920938463463374607431768211456.0L)"
					 : "(DBL_MIN * 81129638414606681695789005144064.0)", out), s += 12;
			else if (strncmp(s, "$TWO_OVER_PI_LIMBS", 18) == 0)
				print_limbs(out, &k), s += 17;
			else if (strncmp(s, "$NW", 3) == 0)
				fprintf(out, "%d", ld ? WINDOW_LONG_DOUBLE : WINDOW_DOUBLE), s += 2;
			else if (strncmp(s, "$PIO2_HI", 8) == 0)
				print_exact(out, k.pio2_hi, L), s += 7;
			else if (strncmp(s, "$PIO2_LO", 8) == 0)
				print_exact(out, k.pio2_lo, L), s += 7;
			else if (strncmp(s, "$PI360_HI", 9) == 0 || strncmp(s, "$PI360_LO", 9) == 0
				 || strncmp(s, "$PI180_HI", 9) == 0 || strncmp(s, "$PI180_LO", 9) == 0)
				print_pi_over(out, s[3] == '3' ? 360 : 180, ld ? 64 : 53, s[7] == 'L', L), s += 8;
			else if (strncmp(s, "$FMOD", 5) == 0)
				fprintf(out, "fmod%s", l), s += 4;
			else if (strncmp(s, "$RINT", 5) == 0)
				fprintf(out, "rint%s", l), s += 4;
			else if (strncmp(s, "$FREXP", 6) == 0)
				fprintf(out, "frexp%s", l), s += 5;
			else if (strncmp(s, "$LDEXP", 6) == 0)
				fprintf(out, "ldexp%s", l), s += 5;
			else if (strncmp(s, "$INLINE", 7) == 0)    /* not twice: the qualifier may say it */
				fputs(strstr(qualifier, "inline") ? "" : "inline ", out), s += 6;
			else if (strncmp(s, "$PI128_", 7) == 0)
				print_exact(out, k.pired[s[7] - '1'], L), s += 7;
			else if (strncmp(s, "$TBITS", 6) == 0)
				fprintf(out, "%d", TBITS), s += 5;
			else if (strncmp(s, "$XMAX", 5) == 0)    /* |n| < 2^26; long double: 2^36 */
				fputs(ld ? "(LDBL_MANT_DIG >= 64 ? 1e9L : 1e6L)" : "1e6", out), s += 4;
			else if (strncmp(s, "$INV_PI128", 10) == 0)
				fprintf(out, "%s%s", INV_PI128, L), s += 9;
			else if (strncmp(s, "$SIN_TABLE", 10) == 0)
				print_sin_table(out, ld ? 64 : 53, L), s += 9;
			else if (strncmp(s, "$SIN_REST", 9) == 0)
				print_rest(out, 0, ld ? 64 : 53, L), s += 8;
			else if (strncmp(s, "$COS_REST", 9) == 0)
				print_rest(out, 1, ld ? 64 : 53, L), s += 8;
			else if (strncmp(s, "$FMA_SWITCH", 11) == 0)    /* the library's x86-64 clones */
				fputs(ld ? "" : " || defined(AXISROT__FMA)", out), s += 10;
			else if (strncmp(s, "$FAST_FMA", 9) == 0)
				fprintf(out, "FP_FAST_FMA%s", ld ? "L" : ""), s += 8;
			else if (strncmp(s, "$FMA", 4) == 0)
				fprintf(out, "fma%s", l), s += 3;
			else if (strncmp(s, "$MANT", 5) == 0)
				fputs(ld ? "LDBL_MANT_DIG" : "DBL_MANT_DIG", out), s += 4;
			else if (strncmp(s, "$MAX", 4) == 0)
				fputs(ld ? "LDBL_MAX" : "DBL_MAX", out), s += 3;
			else if (strncmp(s, "$MIN", 4) == 0)
				fputs(ld ? "LDBL_MIN" : "DBL_MIN", out), s += 3;
			else if (strncmp(s, "$EPSILON", 8) == 0)
				fputs(ld ? "LDBL_EPSILON" : "DBL_EPSILON", out), s += 7;
			else if (strncmp(s, "$L", 2) == 0)
				fputs(L, out), s++;
			else if (strncmp(s, "$P", 2) == 0)
				fputs(prefix, out), s++;
			else if (strncmp(s, "$T", 2) == 0)
				fputs(type, out), s++;
			else if (strncmp(s, "$Q", 2) == 0)
				fputs(qualifier, out), s++;
			else if (strncmp(s, "$SQRT", 5) == 0)
				fprintf(out, "sqrt%s", l), s += 4;
			else if (strncmp(s, "$FABS", 5) == 0)
				fprintf(out, "fabs%s", l), s += 4;
			else if (strncmp(s, "$SIN", 4) == 0)
				fprintf(out, "sin%s", l), s += 3;
			else if (strncmp(s, "$COS", 4) == 0)
				fprintf(out, "cos%s", l), s += 3;
			else
				fatal("internal: unknown placeholder in the double-word helpers");
		}
		fputc('\n', out);
	}
	kernel_clear(&k);
}

/* ---- the kernel's error bound

   The sine and cosine helpers are followed step by step, each step's
   error bounded from its operands' magnitudes (dd-bound.h), on the widest
   reduced argument the reductions can give; the result bounds |sin x -
   s~| and |cos x - c~| for every finite x of the type. */

/* The helpers as this analysis and dd-bound.c read them: an edit to any of
   them makes it refuse until it is read again (and this sum updated). */
#define HELPERS_SUM_DOUBLE_WORD 0x33c907e5ul

static unsigned long helpers_sum(void)
{
	unsigned long h = 5381;
	for (size_t i = 0; i < sizeof helpers / sizeof helpers[0]; i++)
		for (const char *s = helpers[i]; *s; s++)
			h = (h * 33 + (unsigned char)*s) & 0xfffffffful;
	return h;
}

static double mpfr_up(mpfr_srcptr x)
{
	return mpfr_get_d(x, MPFR_RNDU);
}

/* |c - v| for the constant v as the type holds it: the decimal string
   rounded to p bits, or a double-word pair (hi + lo) */
static double rep_error_decimal(mpfr_srcptr exact, int first, int j, int p)
{
	char buf[64];
	mpfr_t c, d;
	double r;
	mpfr_init2(c, 128);
	tail_coefficient(c, first, j);
	mpfr_snprintf(buf, sizeof buf, "%.25Re", c);
	mpfr_init2(d, (mpfr_prec_t)p);
	mpfr_set_str(d, buf, 10, MPFR_RNDN);
	mpfr_set_prec(c, 512);
	mpfr_sub(c, exact, d, MPFR_RNDA);
	mpfr_abs(c, c, MPFR_RNDU);
	r = mpfr_up(c);
	mpfr_clears(c, d, (mpfr_ptr)0);
	return r;
}

/* A series' coefficient j as a plain constant */
static ddq_t tail_constant(int first, int j, int p)
{
	mpfr_t c;
	ddq_t q;
	mpfr_init2(c, 512);
	tail_coefficient(c, first, j);
	q.e = rep_error_decimal(c, first, j, p);
	mpfr_abs(c, c, MPFR_RNDU);
	q.m = mpfr_up(c);
	q.l = 0;
	mpfr_clear(c);
	return q;
}

/* |r|^n / n!, rounded up: the first term a series left off, at r */
static double series_rest(double r, int n)
{
	mpfr_t x, f;
	double d;
	mpfr_inits2(128, x, f, (mpfr_ptr)0);
	mpfr_set_d(x, r, MPFR_RNDU);
	mpfr_pow_ui(x, x, (unsigned long)n, MPFR_RNDU);
	mpfr_fac_ui(f, (unsigned long)n, MPFR_RNDD);
	mpfr_div(x, x, f, MPFR_RNDU);
	d = mpfr_up(x);
	mpfr_clears(x, f, (mpfr_ptr)0);
	return d;
}

/* Cody and Waite's reduction of y + yl, |y| <= ymax, |yl| <= ylo (x and 0
   for |x| <= XMAX, Payne and Hanek's double-word beyond): n = y c rounded
   to an integer (c = 128/pi as the type holds it), so that |y - n pi/128|
   <= (pi/128)(1/2 + eta), eta what y c is off y 128/pi by.  y - n p1 is
   exact (n p1 has at most p bits; for n != 0 the difference is within a
   binade at or below y's), n p2 and n p3 are exact, their sum exact (a
   two-sum); n p4 is
   rounded, and pi/128 - (p1 + p2 + p3 + p4) = rho is left off; yl is added
   to the lo part.  *R bounds the reduced double-word's value, *err its
   distance to y + yl - n pi/128, *lo its lo part; 0 if n's products are not
   exact. */
static int cody_waite_bound(const kernel_t *k, int p, double ymax, double ylo, double *R, double *err, double *lo)
{
	const double u = ldexp(1.0, -p), xmax = ymax;
	mpfr_t t, c;
	double dc, cd, eta, kmax, rex, rho, p2, p3, p4, h, l, e2, e3, l2, l3;
	mpfr_inits2(512, t, c, (mpfr_ptr)0);
	mpfr_set_prec(c, (mpfr_prec_t)p);
	mpfr_set_str(c, INV_PI128, 10, MPFR_RNDN);
	cd = mpfr_up(c);
	mpfr_const_pi(t, MPFR_RNDN);
	mpfr_ui_div(t, RED_N, t, MPFR_RNDN);
	mpfr_sub(t, t, c, MPFR_RNDN);
	mpfr_abs(t, t, MPFR_RNDN);
	dc = up_add(mpfr_up(t), 0x1p-500);
	eta = up_mul(xmax, up_add(dc, up_mul(u, up_mul(cd, 1 + 0x1p-50))));
	kmax = up_add(up_mul(up_mul(xmax, cd), 1 + 0x1p-50), 1);
	mpfr_const_pi(t, MPFR_RNDU);
	rex = up_mul(mpfr_up(t) / RED_N, up_add(0.5, eta));    /* a division by a power of two */
	mpfr_const_pi(t, MPFR_RNDN);
	mpfr_div_ui(t, t, RED_N, MPFR_RNDN);
	for (int i = 0; i < 4; i++)
		mpfr_sub(t, t, k->pired[i], MPFR_RNDN);    /* exact at 512 bits */
	mpfr_abs(t, t, MPFR_RNDN);
	rho = up_add(mpfr_up(t), 0x1p-500);
	mpfr_clears(t, c, (mpfr_ptr)0);
	if (!(ldexp(kmax, TBITS) <= ldexp(1.0, p)))
		return 0;
	p2 = fabs(mpfr_get_d(k->pired[1], MPFR_RNDA));
	p3 = fabs(mpfr_get_d(k->pired[2], MPFR_RNDA));
	p4 = fabs(mpfr_get_d(k->pired[3], MPFR_RNDA));
	/* r1 = (x - n p1) - n p2, a two-sum: its value x - n pi/128 + n (p3 +
	   p4 + rho), its lo at most u (1 + u)(|x - n p1| + |n p2|) */
	h = up_add(rex, up_mul(kmax, up_add(up_add(p3, p4), rho)));
	l = up_mul(u, up_mul(1 + 0x1p-50, up_add(h, up_mul(kmax, p2))));
	h = up_add(h, l);
	e2 = ddb_add((ddmag_t){h, l}, (ddmag_t){up_mul(kmax, p3), 0}, p, &l2);
	h = up_add(up_add(up_add(rex, up_mul(kmax, up_add(p4, rho))), e2), l2);
	e3 = ddb_add((ddmag_t){h, l2}, (ddmag_t){up_mul(up_mul(kmax, p4), 1 + 0x1p-50), 0}, p, &l3);
	*err = up_add(up_add(up_mul(kmax, rho), up_mul(u, up_mul(up_mul(kmax, p4), 1 + 0x1p-50))), up_add(e2, e3));
	if (ylo > 0) {    /* r.lo + yl, rounded */
		l3 = up_mul(up_add(l3, ylo), 1 + 0x1p-50);
		*err = up_add(*err, up_mul(u, l3));
	}
	*R = up_add(up_add(rex, *err), ylo);
	*lo = l3;
	return 1;
}

/* fl(a op b) for operands within a and b: its magnitude, *e += its rounding */
/* a value of magnitude at most m, exact where the chain reads it */
static ddq_t at_most(double m)
{
	return ddq_exact(m, 0, 0);
}

/* A rest's polynomial by Horner's rule, in z.hi as a plain value z */
static ddq_t rest_poly(int cos, ddq_t z, int p)
{
	int first = rest_first(cos);
	ddq_t poly = tail_constant(first, rest_terms(p) - 1, p);
	for (int j = rest_terms(p) - 2; j >= 0; j--)
		poly = ddq_fadd(tail_constant(first, j, p), ddq_fmul(z, poly, p), p);
	return poly;
}

/* The rests of the series as sincos prints them (print_rest): sl = dl -
   (dh z.hi Ps(z.hi) + dl z.hi/2) within *e_sl of sin d - dh, cr = z.hi^2
   Pc(z.hi) - (z.lo/2 + dh dl) within *e_cr of cos d - 1 + z.hi/2, for |dh|
   <= R, |dl| <= L, d = dh + dl; *m_sl, *m_cr bound the computed values. */
static void rest_bound(double R, double L, int p, double *e_sl, double *m_sl, double *e_cr, double *m_cr)
{
	const double u = ldexp(1.0, -p), RL = up_add(R, L);
	/* z.hi = dh^2 - z.lo, within u R^2 of dh^2 */
	ddq_t dh = ddq_exact(R, 0, 0), dl = ddq_exact(L, 0, 0), z = ddq_exact(up_mul(R, R), up_mul(u, up_mul(R, R)), 0), hz, t, w;
	/* dl - ((dh z) Ps + dl hz): against dl - dh^3 Ps*(dh^2) - dl dh^2/2, then
	   the series left off at d^9/9!, and sin(dh + dl) - sin dh - dl (1 -
	   dh^2/2), at most |dl| (R^4/4! + |dl| (R + L)/2) */
	hz = ddq_exact(up_mul(0.5, z.m), up_mul(0.5, z.e), 0);
	t = ddq_fadd(dl, ddq_fadd(ddq_fmul(ddq_fmul(dh, z, p), rest_poly(0, z, p), p), ddq_fmul(dl, hz, p), p), p);
	*e_sl = up_add(up_add(t.e, series_rest(R, rest_first(0) + 2 * rest_terms(p))),
		       up_mul(L, up_add(up_mul(up_mul(z.m, z.m), 1.0 / 24 * (1 + 0x1p-50)), up_mul(L, up_mul(0.5, RL)))));
	*m_sl = up_add(t.m, t.e);
	/* z z Pc - (z.lo/2 + dh dl): against dh^4 Pc*(dh^2) - z.lo/2 - dh dl
	   (z.lo/2 exact), the series left off at d^10/10!, and cos(dh + dl) -
	   cos dh + dh dl, at most |dl| (|dl| + (R + L)^3/6) */
	w = ddq_fadd(ddq_exact(up_mul(0.5, up_mul(u, up_mul(R, R))), 0, 0), ddq_fmul(dh, dl, p), p);
	t = ddq_fadd(ddq_fmul(ddq_fmul(z, z, p), rest_poly(1, z, p), p), w, p);
	*e_cr = up_add(up_add(t.e, series_rest(R, rest_first(1) + 2 * rest_terms(p))),
		       up_mul(L, up_add(L, up_mul(up_mul(RL, up_mul(RL, RL)), 1.0 / 6 * (1 + 0x1p-50)))));
	*m_cr = up_add(t.m, t.e);
}

/* X cos d + Y sin d as sincos computes it, X and Y two entries of the
   table (hi xh, lo xl, within ex of the exact value): its error against
   the exact sum at d, and *lo its result's lo part; -1 if a fast two-sum's
   condition fails (|X| is 0 or larger than the products it is added to) */
static double combination_bound(double xh, double xl, double ex, double yh, double yl, double ey, double D,
				double e_sl, double m_sl, double e_cr, double m_cr, int p, double *lo)
{
	const double u = ldexp(1.0, -p);
	const double grow = 1 + 4 * u;    /* a rounding or two, up */
	double hz = up_mul(up_mul(0.5, up_mul(D, D)), grow), py = up_mul(up_mul(yh, D), grow), px = up_mul(up_mul(xh, hz), grow);
	double s1 = up_mul(up_add(xh, py), grow), s2 = up_mul(up_add(s1, px), grow), e, g, sigma;
	ddq_t c;
	if (xh != 0 && !(xh * (1 - 4 * u) >= py && (xh - py) * (1 - 4 * u) >= px))
		return -1;
	/* the chain s2.lo + (s1.lo + ((py.lo - px.lo) + ((xl - xl hz) + (yl d + (xh cr
	   + yh sl))))) */
	c = ddq_fadd(ddq_fmul(at_most(xh), at_most(m_cr), p), ddq_fmul(at_most(yh), at_most(m_sl), p), p);
	c = ddq_fadd(ddq_fmul(at_most(yl), at_most(D), p), c, p);
	c = ddq_fadd(ddq_fadd(at_most(xl), ddq_fmul(at_most(xl), at_most(hz), p), p), c, p);
	c = ddq_fadd(ddq_fadd(at_most(up_mul(u, py)), at_most(up_mul(u, px)), p), c, p);
	c = ddq_fadd(at_most(up_mul(u, s1)), c, p);
	c = ddq_fadd(at_most(up_mul(u, s2)), c, p);
	e = c.e;
	/* the value: (X.hi + X.lo)(1 - z.hi/2) + (Y.hi + Y.lo) dh + X.hi cr + Y.hi
	   sl, against X (1 - z.hi/2 + (cos d - 1 + z.hi/2)) + Y (dh + (sin d -
	   dh)): the entries' errors, the rests', and the entries' lo parts
	   times the rests (|cos d - 1 + z.hi/2| <= m_cr + e_cr, |sin d - dh| <=
	   m_sl + e_sl) */
	g = up_add(m_cr, e_cr);
	sigma = up_add(m_sl, e_sl);
	e = up_add(e, up_add(up_add(ex, up_mul(ey, D)), up_add(up_mul(xh, e_cr), up_mul(yh, e_sl))));
	e = up_add(e, up_add(up_mul(up_add(xl, ex), g), up_mul(up_add(yl, ey), sigma)));
	/* the last two-sum: its lo at most u |hi| */
	*lo = up_mul(u, up_mul(up_add(s2, up_add(c.m, c.e)), grow));
	return e;
}

/* The table kernel on x = n pi/128 + d, |d| <= R, its lo part at most L
   (so |dh| <= R + L):
   the worst error over the 256 entries, sin's and cos's. */
static int table_bound(int p, double R, double L, double *err, double *lo)
{
	mpfr_t hi[2], lop[2];
	double e_sl = 0, m_sl = 0, e_cr = 0, m_cr = 0, worst = 0, wlo = 0;
	int ok = 1;
	const double D = up_add(R, L);    /* |dh| */
	rest_bound(D, L, p, &e_sl, &m_sl, &e_cr, &m_cr);
	for (int i = 0; i < 2; i++)
		mpfr_inits2((mpfr_prec_t)p, hi[i], lop[i], (mpfr_ptr)0);
	for (int n = 0; n < 2 * RED_N && ok; n++) {
		double ea, eb, ah, al, bh, bl, l, e;
		sin_entry(n, p, hi[0], lop[0], &ea);
		sin_entry(n + RED_N / 2, p, hi[1], lop[1], &eb);
		ah = fabs(mpfr_get_d(hi[0], MPFR_RNDA)), al = fabs(mpfr_get_d(lop[0], MPFR_RNDA));
		bh = fabs(mpfr_get_d(hi[1], MPFR_RNDA)), bl = fabs(mpfr_get_d(lop[1], MPFR_RNDA));
		/* sin x = A cos d + B sin d, cos x = B cos d - A sin d */
		for (int k = 0; k < 2 && ok; k++) {
			e = k == 0 ? combination_bound(ah, al, ea, bh, bl, eb, D, e_sl, m_sl, e_cr, m_cr, p, &l)
				   : combination_bound(bh, bl, eb, ah, al, ea, D, e_sl, m_sl, e_cr, m_cr, p, &l);
			ok = e >= 0;
			worst = fmax(worst, e);
			wlo = fmax(wlo, l);
		}
	}
	for (int i = 0; i < 2; i++)
		mpfr_clears(hi[i], lop[i], (mpfr_ptr)0);
	mpfr_free_cache();
	*err = worst;
	*lo = wlo;
	return ok;
}

/* Payne and Hanek's reduction, |x| > XMAX: x = M 2^e, M < 2^64; the
   window of W limbs from i0 leaves off less than M 2^e 2^-32(i0 + W) =
   2^(64 - s) of x 2/pi, s = 32 (i0 + W) - e, and the 192 bits of the
   fraction taken leave off less than 2^-192; both round down, so the
   fraction f (|f| <= 1/2 once centred, exactly in integers) is within
   eps of x's.  Its six pieces summed as a double-word, then times pi/2 as
   a double-word. */
static void payne_hanek_bound(const kernel_t *k, int p, double *R, double *err, double *lo)
{
	const int window = p > 53 ? WINDOW_LONG_DOUBLE : WINDOW_DOUBLE, emax = p > 53 ? 16384 : 1024;
	const double xmax = p > 53 ? 1e9 : 1e6;
	double eps = 0x1p-192, f = 0.5, fe = 0, fl = 0, e_pio2, own, l;
	int e_lo;
	mpfr_t t;
	(void)frexp(xmax, &e_lo);
	for (int e = e_lo - 64; e <= emax - 64; e++) {
		int i0 = e > 34 ? (e - 2) / 32 - 1 : 0, s = 32 * (i0 + window) - e;
		eps = fmax(eps, ldexp(1.0, 64 - s));
	}
	eps = up_add(eps, 0x1p-192);
	f = up_add(f, eps);
	/* r = (0, 0), then r + c[j] 2^-32(j+1), six times */
	for (int j = 0; j < 6; j++) {
		double lj;
		own = ddb_add((ddmag_t){up_add(up_add(f, fe), fl), fl}, (ddmag_t){ldexp(1.0, -32 * j), 0}, p, &lj);
		fe = up_add(fe, own);
		fl = lj;
	}
	/* times pi/2 = pio2_hi + pio2_lo + its error */
	mpfr_init2(t, 512);
	mpfr_const_pi(t, MPFR_RNDN);
	mpfr_div_2ui(t, t, 1, MPFR_RNDN);
	mpfr_sub(t, t, k->pio2_hi, MPFR_RNDN);
	mpfr_sub(t, t, k->pio2_lo, MPFR_RNDN);
	mpfr_abs(t, t, MPFR_RNDN);
	e_pio2 = up_add(mpfr_up(t), 0x1p-500);
	mpfr_clear(t);
	own = ddb_mul((ddmag_t){up_add(up_add(f, fe), fl), fl},
		      (ddmag_t){mpfr_get_d(k->pio2_hi, MPFR_RNDU), fabs(mpfr_get_d(k->pio2_lo, MPFR_RNDA))}, p, &l);
	*err = up_add(up_add(own, up_mul(f, e_pio2)), up_mul(1.5707963267948968, up_add(eps, fe)));
	*R = up_add(up_mul(1.5707963267948968, 0.5), up_add(up_mul(1.5707963267948968, eps), *err));
	*lo = l;
}

int dd_kernel_bound(int p, double *err, double *lo, const char **why)
{
	/* once per precision: the table's 512 sines to 8p bits take a while */
	static struct {
		int p;
		double err, lo;
	} known[4];
	static int nknown;
	kernel_t k;
	double R1, e1, l1, R2, e2, l2, R3, e3, l3, et, lt;
	int ok;
	if (helpers_sum() != HELPERS_SUM_DOUBLE_WORD) {
		*why = "the double-word helpers changed since their error analysis was written (dd.c, dd-bound.c)";
		return 0;
	}
	for (int i = 0; i < nknown; i++)
		if (known[i].p == p) {
			*err = known[i].err;
			*lo = known[i].lo;
			return 1;
		}
	kernel_init(&k, p);
	/* |x| <= XMAX; beyond, Payne and Hanek's r, then the same reduction */
	ok = cody_waite_bound(&k, p, p > 53 ? 1e9 : 1e6, 0, &R1, &e1, &l1);
	payne_hanek_bound(&k, p, &R2, &e2, &l2);
	ok = ok && cody_waite_bound(&k, p, up_add(R2, l2), l2, &R3, &e3, &l3);
	kernel_clear(&k);
	mpfr_free_cache();
	if (!ok || !table_bound(p, fmax(R1, R3), fmax(l1, l3), &et, &lt)) {
		*why = "the table kernel's products by the reduction's n are not exact, or its two-sums' operands are not ordered";
		return 0;
	}
	*err = up_add(et, fmax(e1, up_add(e2, e3)));
	*lo = lt;
	if (nknown < (int)(sizeof known / sizeof known[0]))
		known[nknown].p = p, known[nknown].err = *err, known[nknown++].lo = *lo;
	return 1;
}

int dd_table_bound(double R, double l, int p, ddq_t *sin_r, ddq_t *cos_r)
{
	kernel_t k;
	double R3, e3, l3, et, lt;
	int ok;
	kernel_init(&k, p);
	ok = cody_waite_bound(&k, p, up_add(R, l), l, &R3, &e3, &l3);
	kernel_clear(&k);
	mpfr_free_cache();
	if (!ok || !table_bound(p, R3, l3, &et, &lt))
		return 0;
	*sin_r = ddq_exact(fmin(up_add(R, l), 1), up_add(et, e3), lt);
	*cos_r = ddq_exact(1, up_add(et, e3), lt);
	return 1;
}
