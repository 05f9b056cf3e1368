/* SPDX-License-Identifier: MIT */
/* fma -- which products a printing fuses (fma.h).

   A product is a candidate where it is unnamed, by no power of two, and
   every one of its uses is an operand of a sum or difference on the same
   side of the loop (uses[] counts one a reference, and a root or a loop's
   invariant operand more than its references).  Each sum fuses its first
   operand if that is a candidate, else its second; a candidate that some
   use did not fuse is one no longer, and the sums choose again, until
   nothing changes (the candidates only ever shrink). */
#include "fma.h"

#include <stdlib.h>
#include <string.h>

#include "util.h"

static int is_sum(const node_t *n)
{
	return n->op == N_ADD || n->op == N_SUB;
}

void fma_plan(const tree_t *t, const int *uses, const char *variant, signed char *side, char *fused)
{
	const int count = t->count;
	int *refs = xcalloc((size_t)count, sizeof *refs), *chosen = xcalloc((size_t)count, sizeof *chosen);
	int changed = 1;
	for (int i = 0; i < count; i++) {
		const node_t *n = &t->n[i];
		int ops[3] = {n->a, n->b, n->c};
		side[i] = 0;
		fused[i] = 0;
		if (!uses[i])
			continue;
		for (int k = 0; k < 3; k++)
			if (ops[k] >= 0)
				refs[ops[k]]++;
	}
	for (int i = 0; i < count; i++) {
		const node_t *n = &t->n[i];
		fused[i] = n->op == N_MUL && uses[i] > 0 && uses[i] == refs[i] && !n->name
			   && !tree_is_power_of_two(&t->n[n->a]) && !tree_is_power_of_two(&t->n[n->b]);
	}
	/* a candidate's every user: a sum on its side of the loop */
	for (int i = 0; i < count; i++) {
		const node_t *n = &t->n[i];
		int ops[3] = {n->a, n->b, n->c};
		if (!uses[i])
			continue;
		for (int k = 0; k < 3; k++)
			if (ops[k] >= 0 && fused[ops[k]]
			    && (!is_sum(n) || k == 2 || (variant && variant[i] != variant[ops[k]])))
				fused[ops[k]] = 0;
	}
	while (changed) {
		changed = 0;
		memset(chosen, 0, (size_t)count * sizeof *chosen);
		for (int i = 0; i < count; i++) {
			const node_t *n = &t->n[i];
			side[i] = 0;
			if (!uses[i] || !is_sum(n))
				continue;
			if (fused[n->a])
				side[i] = 1, chosen[n->a]++;
			else if (fused[n->b])
				side[i] = 2, chosen[n->b]++;
		}
		for (int m = 0; m < count; m++)
			if (fused[m] && chosen[m] != refs[m]) {
				fused[m] = 0;
				changed = 1;
			}
	}
	free(refs);
	free(chosen);
}

void fma_fused(const fn_ctx_t *c, char *fused)
{
	static const char *const none[] = {NULL};
	const int count = c->t.count;
	const int split = fn_fast_double_word_part(c->fn, c->style, c->prec);
	int *roots, nroots = 0;
	signed char *side;
	memset(fused, 0, (size_t)count);
	if (!c->fma || fn_double_word(c->fn, c->style, c->prec))
		return;
	roots = xmalloc((size_t)c->nout * sizeof *roots);
	side = xmalloc((size_t)count);
	for (int e = 0; e < c->nout; e++)
		if (!(split && fn_output_derived(c, e)))
			roots[nroots++] = c->root[e];
	tree_fma_plan(&c->t, roots, nroots, c->fn->batch != BATCH_NONE ? tree_batch_loop : none, side, fused);
	free(side);
	free(roots);
}

void fma_fused_output(const fn_ctx_t *c, int e, char *fused)
{
	if (fn_fast_double_word_part(c->fn, c->style, c->prec) && fn_output_derived(c, e))
		memset(fused, 0, (size_t)c->t.count);
	else
		fma_fused(c, fused);
}
