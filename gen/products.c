/* SPDX-License-Identifier: MIT */
/* products -- the data file's own products as functions: a product that no
   row of the catalog computes is emitted as PREFIX_NAME(m, ...), its free
   parameters in alphabetical order, angles first */
#include <ctype.h>
#include <stdlib.h>
#include <string.h>

#include "catalog.h"
#include "derive.h"
#include "util.h"

/* The parameters in the order they are passed. */
static const char *const order[] = {"alpha", "beta", "gamma", "theta", "a", "b", "c", "d", "e",
				    "f", "u", "v", "w", "x", "y", "z"};

static int computed_by_catalog(const char *product)
{
	for (int i = 0; i < fn_count; i++)
		if (fn_catalog[i].product && strcmp(fn_catalog[i].product, product) == 0)
			return 1;
	return 0;
}

static int is_identifier(const char *s)
{
	if (!isalpha((unsigned char)*s) && *s != '_')
		return 0;
	for (; *s; s++)
		if (!isalnum((unsigned char)*s) && *s != '_')
			return 0;
	return 1;
}

static void mark_vars(int used[NVARS], rat_srcptr r)
{
	for (size_t k = 0; k < r->num->n; k++)
		for (int v = 0; v < NVARS; v++)
			used[v] |= r->num->t[k].m.e[v] != 0;
	for (int v = 0; v < NVARS; v++)
		used[v] |= r->den.e[v] != 0;
}

/* The free parameters of a product's entries; 0 (reported) if one of its
   symbols cannot be a parameter. */
static int free_params(int want[FN_MAX_PARAMS], rat_t m[4][4], const article_t *art, int p)
{
	int used[NVARS] = {0};
	const char *bad = NULL;
	for (int i = 0; i < 4; i++)
		for (int j = 0; j < 4; j++)
			mark_vars(used, m[i][j]);
	if (used[V_r])
		used[V_u] = used[V_v] = 1;
	if (used[V_l])
		used[V_u] = used[V_v] = used[V_w] = 1;
	for (size_t k = 0; k < sizeof order / sizeof order[0]; k++) {
		const param_t *pm = param_by_name(order[k]);
		want[k] = used[pm->var] || (pm->role == ROLE_ANGLE && used[pm->var + 1]);
	}
	if (used[V_Ct] || used[V_St])
		bad = "t, the parameter of R_x, R_y or R_z: name the angle, as in R_x(alpha)";
	for (int v = 0; v < NVARS && !bad; v++) {
		const param_t *pm = param_by_name(var_name(v));
		int angle = v == V_C || v == V_S || v == V_Ca || v == V_Sa || v == V_Cb || v == V_Sb
			    || v == V_Cg || v == V_Sg;
		if (used[v] && !pm && !angle && v != V_r && v != V_l)
			bad = var_name(v);
	}
	if (bad) {
		error_at(art->file, art->product[p].line, "product %s: its entries use %s, which is "
			 "not a parameter a function can take", art->product[p].name, bad);
		return 0;
	}
	return 1;
}

int fn_user_products(struct derivation *d, fn_spec_t **out, int *count)
{
	const article_t *art = &d->art;
	fn_spec_t *fns = xcalloc((size_t)art->nproducts, sizeof *fns);
	int n = 0, ok = 1;
	for (int p = 0; p < art->nproducts; p++) {
		const art_product_t *pr = &art->product[p];
		rat_t (*m)[4] = derivation_product(d, pr->name);
		int want[FN_MAX_PARAMS], uses_r = 0, uses_l = 0;
		size_t len = 1;
		fn_spec_t *fn;
		char *params, *summary;
		if (computed_by_catalog(pr->name))
			continue;
		if (!is_identifier(pr->name) || fn_by_name(pr->name)) {
			error_at(art->file, pr->line, "product %s: %s", pr->name,
				 fn_by_name(pr->name) ? "the library has a function of that name"
						      : "a product's name must be a C identifier");
			ok = 0;
			continue;
		}
		if (!m || !free_params(want, m, art, p)) {
			ok = 0;
			continue;
		}
		for (int i = 0; i < 4; i++)
			for (int j = 0; j < 4; j++) {
				uses_r |= poly_has_var(m[i][j]->num, V_r) || m[i][j]->den.e[V_r];
				uses_l |= poly_has_var(m[i][j]->num, V_l) || m[i][j]->den.e[V_l];
			}
		for (size_t k = 0; k < sizeof order / sizeof order[0]; k++)
			len += want[k] ? strlen(order[k]) + 1 : 0;
		params = xcalloc(len, 1);
		for (size_t k = 0; k < sizeof order / sizeof order[0]; k++)
			if (want[k]) {
				if (*params)
					strcat(params, " ");
				strcat(params, order[k]);
			}
		summary = xmalloc(strlen(pr->name) + strlen(art->file) + 64);
		sprintf(summary, "The product %s of %s, line %d", pr->name, art->file, pr->line);
		fn = &fns[n++];
		fn->name = pr->name;
		fn->product = pr->name;
		fn->build = BUILD_ENTRIES;
		fn->form = FORM_NONE;
		fn->shape = SHAPE_MATRIX4;
		fn->params = params;
		fn->styles = STYLE_BIT(STYLE_ACCURATE);
		/* a direction in a denominator must not be zero */
		fn->check = uses_r ? CHECK_XZ : uses_l ? CHECK_DIRECTION : CHECK_NONE;
		fn->summary = summary;
		fn->user = 1;
	}
	if (!ok) {
		fn_user_products_free(fns, n);
		return 0;
	}
	*out = fns;
	*count = n;
	return 1;
}

void fn_user_products_free(fn_spec_t *fns, int count)
{
	for (int i = 0; i < count; i++) {
		free((char *)fns[i].params);
		free((char *)fns[i].summary);
	}
	free(fns);
}
