/* SPDX-License-Identifier: MIT */
/* fpcore-body.h -- the library's functions of one type, by name, called
   on an array of inputs: for t-fpcore.c, with T, SFX and TSUFFIX defined */

typedef struct {
	const char *sym;        /* without the type's suffix */
	const char *sig;        /* tests/catalog.h's signature */
	int is_void;
	void (*f)(void);
} SFX(fp_row_t);

#define FP_VOID_int 0
#define FP_VOID_void 1
#define FP_ROW(name, style, sym, sig, ret, form) {#sym, #sig, FP_VOID_##ret, (void (*)(void))SFX(sym)},
static const SFX(fp_row_t) SFX(fp_rows)[] = {AXISROT_CATALOG(FP_ROW)};
#undef FP_ROW

/* Call r with the n scalar inputs in[], the outputs into out[] in the
   order of the cores (rows of a matrix, then a Jacobian's rows); returns
   its status (0 for a void function), or -100 for a signature with no
   cores. */
static int SFX(fp_invoke)(const SFX(fp_row_t) *r, int n, const T *in, T *out)
{
#define FP_CALL(params, args) (r->is_void ? (((void(*) params)r->f) args, 0) : ((int(*) params)r->f) args)
#define M4 (T(*)[4])out
#define M3 (T(*)[3])out
#define I3 in[0], in[1], in[2]
#define I7 I3, in[3], in[4], in[5], in[6]
#define I10 I7, in[7], in[8], in[9]
#define T3 T, T, T
#define T7 T3, T, T, T, T
#define T10 T7, T, T, T
	char shape = r->sig[0], rows = r->sig[1];
	if ((shape == 'M' && rows == '4') || shape == 'D') {
		if (n == 1)
			return FP_CALL((T(*)[4], T), (M4, in[0]));
		if (n == 3)
			return FP_CALL((T(*)[4], T3), (M4, I3));
		if (n == 7)
			return FP_CALL((T(*)[4], T7), (M4, I7));
	} else if (shape == 'M' && rows == '3' && n == 4) {
		return FP_CALL((T(*)[3], T3, T), (M3, I3, in[3]));
	} else if (shape == 'P' && n == 7) {
		return FP_CALL((T *, T7), (out, I7));
	} else if (shape == 'P' && n == 10) {
		return FP_CALL((T *, T10), (out, I10));
	} else if (shape == 'J' && n == 7) {
		return FP_CALL((T *, T(*)[7], T7), (out, (T(*)[7])(out + 3), I7));
	} else if (shape == 'J' && n == 10) {
		return FP_CALL((T *, T(*)[10], T10), (out, (T(*)[10])(out + 3), I10));
	}
	return -100;
#undef FP_CALL
#undef M4
#undef M3
#undef I3
#undef I7
#undef I10
#undef T3
#undef T7
#undef T10
}

/* Find the function named sym (with the type's suffix) and call it on
   in[] (long double, each a T): outputs into out[]; returns its status,
   -100 for a signature with no cores, -200 if no function has the name. */
static int SFX(fp_call)(const char *sym, int n, const long double *in, long double *out, int nout)
{
	size_t len = strlen(sym), sl = strlen(TSUFFIX);
	for (size_t i = 0; i < sizeof SFX(fp_rows) / sizeof SFX(fp_rows)[0]; i++) {
		const SFX(fp_row_t) *r = &SFX(fp_rows)[i];
		size_t rl = strlen(r->sym);
		if (rl + sl == len && strncmp(sym, r->sym, rl) == 0 && strcmp(sym + rl, TSUFFIX) == 0) {
			T tin[16], tout[64];
			int status;
			for (int k = 0; k < n && k < 16; k++)
				tin[k] = (T)in[k];
			for (int k = 0; k < 64; k++)
				tout[k] = (T)NAN;
			status = SFX(fp_invoke)(r, n, tin, tout);
			for (int k = 0; k < nout && k < 64; k++)
				out[k] = tout[k];
			return status;
		}
	}
	return -200;
}
