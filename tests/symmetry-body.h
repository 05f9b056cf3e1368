/* SPDX-License-Identifier: MIT */
/* symmetry-body.h -- the symmetries of the code for one precision.
   Included by t-symmetry.c with T, SFX, TNAME.

   Every function is called through one convention: its arguments in one
   array, in the signature's order, its outputs in another.  A row says
   what each argument is (ARGS: X the point, L P1, Q P2, D the direction,
   A an angle, each of X L Q D followed by its three components) and what
   its output is (OUT). */

#define SY_NB 3    /* a batch's points */

typedef int (*SFX(sy_call_t))(T *o, const T *x);

typedef struct {
	const char *name;
	SFX(sy_call_t) call;
	const char *args;    /* a letter an argument: X L Q D A; batches: then SY_NB points */
	int out;             /* SY_M4, SY_M3, SY_P3, SY_J10, SY_J7, SY_D4, SY_AOS, SY_SOA, SY_STEP */
	int form_unit;
} SFX(sy_fn_t);

#ifndef SY_TABLES
#define SY_TABLES
enum { SY_M4, SY_M3, SY_P3, SY_J10, SY_J7, SY_D4, SY_AOS, SY_SOA, SY_STEP };
#define SY_CALL_M4_LDA(f) f((T (*)[4])o, x[0], x[1], x[2], x[3], x[4], x[5], x[6])
#define SY_CALL_M4_LQA SY_CALL_M4_LDA
#define SY_CALL_D4_LDA SY_CALL_M4_LDA
#define SY_CALL_P3_XLDA(f) f(o, x[0], x[1], x[2], x[3], x[4], x[5], x[6], x[7], x[8], x[9])
#define SY_CALL_M3_DA(f) f((T (*)[3])o, x[0], x[1], x[2], x[3])
#define SY_CALL_P3_XDA(f) f(o, x[0], x[1], x[2], x[3], x[4], x[5], x[6])
#define SY_CALL_J3_XLDA(f) f(o, (T (*)[10])(o + 3), x[0], x[1], x[2], x[3], x[4], x[5], x[6], x[7], x[8], x[9])
#define SY_CALL_J3_XDA(f) f(o, (T (*)[7])(o + 3), x[0], x[1], x[2], x[3], x[4], x[5], x[6])
#define SY_CALL_M4_D(f) f((T (*)[4])o, x[0], x[1], x[2])
/* the batches: the points after the line's arguments; SoA in place */
#define SY_CALL_AOS_LDA(f) f((T (*)[3])o, (const T (*)[3])(x + 7), SY_NB, x[0], x[1], x[2], x[3], x[4], x[5], x[6])
#define SY_CALL_SOA_LDA(f) \
	(SFX(sy_soa_load)(o, x + 7), f(o, o + SY_NB, o + 2 * SY_NB, SY_NB, x[0], x[1], x[2], x[3], x[4], x[5], x[6]))
#define SY_ROW_M4_LDA "LLLDDDA", SY_M4
#define SY_ROW_M4_LQA "LLLQQQA", SY_M4
#define SY_ROW_D4_LDA "LLLDDDA", SY_D4
#define SY_ROW_P3_XLDA "XXXLLLDDDA", SY_P3
#define SY_ROW_M3_DA "DDDA", SY_M3
#define SY_ROW_P3_XDA "XXXDDDA", SY_P3
#define SY_ROW_J3_XLDA "XXXLLLDDDA", SY_J10
#define SY_ROW_J3_XDA "XXXDDDA", SY_J7
#define SY_ROW_M4_D "DDD", SY_STEP
#define SY_ROW_AOS_LDA "LLLDDDAXXXXXXXXX", SY_AOS
#define SY_ROW_SOA_LDA "LLLDDDAXXXXXXXXX", SY_SOA
/* angles in degrees: the same calls */
#define SY_CALL_M4_LDG SY_CALL_M4_LDA
#define SY_CALL_P3_XLDG SY_CALL_P3_XLDA
#define SY_CALL_M3_DG SY_CALL_M3_DA
#define SY_CALL_P3_XDG SY_CALL_P3_XDA
#define SY_ROW_M4_LDG SY_ROW_M4_LDA
#define SY_ROW_P3_XLDG SY_ROW_P3_XLDA
#define SY_ROW_M3_DG SY_ROW_M3_DA
#define SY_ROW_P3_XDG SY_ROW_P3_XDA
/* with no direction: no symmetry the bound takes */
#define SY_HAS_M4_LDA(...) __VA_ARGS__
#define SY_HAS_M4_LQA(...) __VA_ARGS__
#define SY_HAS_D4_LDA(...) __VA_ARGS__
#define SY_HAS_P3_XLDA(...) __VA_ARGS__
#define SY_HAS_M3_DA(...) __VA_ARGS__
#define SY_HAS_P3_XDA(...) __VA_ARGS__
#define SY_HAS_J3_XLDA(...) __VA_ARGS__
#define SY_HAS_J3_XDA(...) __VA_ARGS__
#define SY_HAS_M4_D(...) __VA_ARGS__
#define SY_HAS_AOS_LDA(...) __VA_ARGS__
#define SY_HAS_SOA_LDA(...) __VA_ARGS__
#define SY_HAS_M4_LDG(...) __VA_ARGS__
#define SY_HAS_P3_XLDG(...) __VA_ARGS__
#define SY_HAS_M3_DG(...) __VA_ARGS__
#define SY_HAS_P3_XDG(...) __VA_ARGS__
#define SY_HAS_M4_A(...)
#define SY_HAS_M4_AAA(...)
#define SY_HAS_M4_G(...)
#define SY_HAS_M4_GGG(...)
#define SY_HAS_M4_L(...)
#define SY_RET_int(e) return e;
#define SY_RET_void(e) \
	e;             \
	return 0;
#define SY_FORM_general 0
#define SY_FORM_unit 1
#define SY_FORM_none 0
#define SY_CALLER(name, style, sym, sig, ret, form) \
	SY_HAS_##sig(static int SFX(sy_##style##_##name)(T *o, const T *x) { SY_RET_##ret(SY_CALL_##sig(SFX(sym))) })
#define SY_ROW(name, style, sym, sig, ret, form) \
	SY_HAS_##sig({#style " " #name, SFX(sy_##style##_##name), SY_ROW_##sig, SY_FORM_##form},)
#endif

static void SFX(sy_soa_load)(T *o, const T *p)
{
	for (int i = 0; i < SY_NB; i++)
		for (int k = 0; k < 3; k++)
			o[k * SY_NB + i] = p[3 * i + k];
}

AXISROT_CATALOG(SY_CALLER)
static const SFX(sy_fn_t) SFX(sy_fns)[] = {AXISROT_CATALOG(SY_ROW)};
#define SY_NFNS (int)(sizeof SFX(sy_fns) / sizeof SFX(sy_fns)[0])

/* The number of outputs of a row */
static int SFX(sy_nout)(const SFX(sy_fn_t) *f)
{
	static const int n[] = {[SY_M4] = 16, [SY_M3] = 9, [SY_P3] = 3, [SY_J10] = 33, [SY_J7] = 24,
				[SY_D4] = 16, [SY_AOS] = 3 * SY_NB, [SY_SOA] = 3 * SY_NB, [SY_STEP] = 16};
	return n[f->out];
}

/* The sign of argument k under transformation tr: 0, 1, 2 the reflection
   in the plane x_tr = 0 (that component of the direction and of every
   point negated, the angle too), 3 the mirror (the direction and the
   angle negated). */
static int SFX(sy_arg_sign)(const SFX(sy_fn_t) *f, int k, int tr)
{
	char role = f->args[k];
	int component = 0;
	for (int j = k - 1; j >= 0 && f->args[j] == role; j--)
		component++;
	component %= 3;
	if (role == 'A')
		return -1;
	if (tr == 3)
		return role == 'D' ? -1 : 1;
	return component == tr ? -1 : 1;
}

/* The sign of output i under tr, as the exact function has it: a
   coordinate's, s_i (-1 for component tr under a reflection), a matrix
   entry's s_i s_j (the fourth row and column 1), a derivative's the
   output's times its parameter's, dM/dtheta's the entry's times -1.  For
   a step matrix, 0: its magnitude alone is compared. */
static int SFX(sy_out_sign)(const SFX(sy_fn_t) *f, int i, int tr)
{
#define S(c) ((c) < 3 && (c) == tr ? -1 : 1)
	switch (f->out) {
	case SY_M4: return S(i / 4) * S(i % 4);
	case SY_D4: return -S(i / 4) * S(i % 4);
	case SY_M3: return S(i / 3) * S(i % 3);
	case SY_P3: return S(i);
	case SY_AOS: return S(i % 3);
	case SY_SOA: return S(i / SY_NB);
	case SY_J10: case SY_J7: {
		int np = f->out == SY_J10 ? 10 : 7;
		if (i < 3)
			return S(i);
		return S((i - 3) / np) * SFX(sy_arg_sign)(f, (i - 3) % np, tr);
	}
	default: return 0;
	}
#undef S
}

static void SFX(sy_report)(const SFX(sy_fn_t) *f, int tr, int it, const T *x, int nargs, const char *what, int i,
			   T got, T want)
{
	char buf[2048];
	int len = snprintf(buf, sizeof buf, "%s %s, %s %d, seed %llu iteration %d: %s %d: %La, want %La; inputs", TNAME,
			   f->name, tr < 3 ? "reflection in axis" : "mirror", tr < 3 ? tr : 0,
			   (unsigned long long)rng_seed, it, what, i, (long double)got, (long double)want);
	for (int k = 0; k < nargs && len < (int)sizeof buf - 40; k++)
		len += snprintf(buf + len, sizeof buf - (size_t)len, " %La", (long double)x[k]);
	ck_abort_msg("%s", buf);
}

/* Random inputs for a row: points in [-10, 10], a direction of length
   1 (a unit form) or 0.1 to 10, the angle log-uniform up to 1e6 (in
   degrees up to 1e8) */
static void SFX(sy_inputs)(const SFX(sy_fn_t) *f, T *x, int degrees)
{
	long double d[3], len = f->form_unit ? 1 : rnd_logu(0.1L, 10);
	int nd = 0;
	rnd_direction(d);
	for (int k = 0; f->args[k]; k++) {
		switch (f->args[k]) {
		case 'D': x[k] = (T)(d[nd++] * len); break;
		case 'A': x[k] = (T)rnd_logu(1e-3L, degrees ? 1e8L : 1e6L); break;
		default: x[k] = (T)(20 * rnd_unit() - 10);
		}
	}
	if (f->args[3] == 'Q')    /* P2 = P1 + d, on a grid of 2^-16: P1 - d exact too */
		for (int k = 0; k < 3; k++) {
			x[k] = (T)(roundl(ldexpl(x[k], 16)) / 65536);
			x[k + 3] = x[k] + (T)(roundl(ldexpl(d[k] * len, 16)) / 65536);
		}
}

static void SFX(check_symmetries)(int it)
{
	for (int fi = 0; fi < SY_NFNS; fi++) {
		const SFX(sy_fn_t) *f = &SFX(sy_fns)[fi];
		int nargs = (int)strlen(f->args), nout = SFX(sy_nout)(f), degrees = strstr(f->name, "_deg") != NULL;
		T x[16], y[16], o[40], p[40];
		rng_start_at(it * 64 + fi);
		SFX(sy_inputs)(f, x, degrees);
		int st = f->call(o, x);
		for (int tr = 0; tr < 4; tr++) {
			if (f->out == SY_STEP && tr < 3 && strstr(f->name, "t_xz"))
				continue;    /* T_xz: the mirror alone (see gen/bound.c) */
			for (int k = 0; k < nargs; k++)
				y[k] = SFX(sy_arg_sign)(f, k, tr) < 0 ? -x[k] : x[k];
			if (f->args[3] == 'Q' && tr == 3)    /* the mirror keeps P1: P2 -> 2 P1 - P2 */
				for (int k = 3; k < 6; k++)
					y[k] = 2 * x[k - 3] - x[k];
			int st2 = f->call(p, y);
			if (st2 != st)
				SFX(sy_report)(f, tr, it, x, nargs, "status", st2, (T)st2, (T)st);
			if (st != 0)
				continue;
			for (int i = 0; i < nout; i++) {
				int s = SFX(sy_out_sign)(f, i, tr);
				T want = s < 0 ? -o[i] : o[i];
				if (s == 0 ? fabsl((long double)p[i]) != fabsl((long double)o[i]) : p[i] != want)
					SFX(sy_report)(f, tr, it, x, nargs, "output", i, p[i], want);
			}
		}
	}
}
