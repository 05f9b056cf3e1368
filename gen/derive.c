/* SPDX-License-Identifier: MIT */
/* derive -- multiply out the article's products and split each entry into
   the parts the emitters need */
#include "derive.h"

#include <stdlib.h>
#include <string.h>

#include "catalog.h"
#include "util.h"

/* The products the derivation holds in fields of its own. */
static const char *const named[] = {"line", "axis", "xyz", "zyx"};

static int is_named(const char *name)
{
	for (size_t i = 0; i < sizeof named / sizeof named[0]; i++)
		if (strcmp(name, named[i]) == 0)
			return 1;
	return 0;
}

static int product_into(rat_t out[4][4], derivation_t *d, const char *name)
{
	int p = article_find_product(&d->art, name);
	if (p < 0) {
		error_at(d->art.file, d->art.lines ? d->art.lines : 1, "no product named '%s' (the library needs it)", name);
		return 0;
	}
	error_context(d->art.file, d->art.product[p].line, "product");
	article_multiply(out, &d->art, p, &d->general);
	error_context(NULL, 0, NULL);
	return 1;
}

static int elementary_into(rat_t out[4][4], derivation_t *d, const char *name, int angle)
{
	int m = article_find_matrix(&d->art, name);
	if (m < 0) {
		error_at(d->art.file, d->art.lines ? d->art.lines : 1, "no matrix named '%s' (the library needs it)", name);
		return 0;
	}
	matrix_at_angle(out, d->art.matrix[m].m, angle);
	return 1;
}

int derive(derivation_t *d, const char *file)
{
	int ok;
	memset(d, 0, sizeof *d);
	rel_init_general(&d->general);
	rel_init_unit(&d->unit);
	rel_init_two_point(&d->two_point);
	matrix_init(d->line);
	matrix_init(d->axis);
	matrix_init(d->xyz);
	matrix_init(d->zyx);
	matrix_init(d->rx);
	matrix_init(d->ry);
	matrix_init(d->rz);
	if (!article_read(&d->art, file))
		return 0;
	ok = product_into(d->line, d, "line") & product_into(d->axis, d, "axis")
	     & product_into(d->xyz, d, "xyz") & product_into(d->zyx, d, "zyx")
	     & elementary_into(d->rx, d, "R_x", ANGLE_ALPHA)
	     & elementary_into(d->ry, d, "R_y", ANGLE_BETA)
	     & elementary_into(d->rz, d, "R_z", ANGLE_GAMMA);
	/* every function of the catalog computes a product or a matrix the
	   data file must have */
	for (int i = 0; i < fn_count; i++) {
		const fn_spec_t *fn = &fn_catalog[i];
		if (fn->matrix && article_find_matrix(&d->art, fn->matrix) < 0) {
			error_at(d->art.file, d->art.lines ? d->art.lines : 1, "no matrix named '%s' (the library's %s is it)",
				 fn->matrix, fn->name);
			ok = 0;
			break;
		}
	}
	if (!ok)
		return 0;
	/* a product's factors R_x, R_y, R_z name their angle */
	for (int p = 0; p < d->art.nproducts && ok; p++) {
		const art_product_t *pr = &d->art.product[p];
		for (int k = 0; k < pr->nfactors; k++) {
			rat_t (*m)[4] = d->art.matrix[pr->f[k].matrix].m;
			int bare = 0;
			for (int i = 0; i < 4; i++)
				for (int j = 0; j < 4; j++)
					bare |= poly_has_var(m[i][j]->num, V_Ct) || poly_has_var(m[i][j]->num, V_St);
			if (bare && pr->f[k].angle < 0) {
				error_at(d->art.file, pr->line, "product %s: %s has the parameter t; name its angle, "
					 "as in %s(theta)", pr->name, d->art.matrix[pr->f[k].matrix].name,
					 d->art.matrix[pr->f[k].matrix].name);
				ok = 0;
				break;
			}
		}
	}
	if (!ok)
		return 0;
	d->others = xcalloc((size_t)d->art.nproducts, sizeof *d->others);
	for (int p = 0; p < d->art.nproducts; p++) {
		matrix_init(d->others[p]);
		if (!is_named(d->art.product[p].name)) {
			error_context(d->art.file, d->art.product[p].line, "product");
			article_multiply(d->others[p], &d->art, p, &d->general);
			error_context(NULL, 0, NULL);
		}
	}
	return 1;
}


rat_t (*derivation_product(derivation_t *d, const char *name))[4]
{
	rat_t (*fields[])[4] = {d->line, d->axis, d->xyz, d->zyx};
	int p = article_find_product(&d->art, name);
	for (size_t i = 0; i < sizeof named / sizeof named[0]; i++)
		if (strcmp(name, named[i]) == 0)
			return fields[i];
	return p >= 0 && d->others ? d->others[p] : NULL;
}

void derivation_clear(derivation_t *d)
{
	if (d->others) {
		for (int p = 0; p < d->art.nproducts; p++)
			matrix_clear(d->others[p]);
		free(d->others);
		d->others = NULL;
	}
	matrix_clear(d->line);
	matrix_clear(d->axis);
	matrix_clear(d->xyz);
	matrix_clear(d->zyx);
	matrix_clear(d->rx);
	matrix_clear(d->ry);
	matrix_clear(d->rz);
	article_clear(&d->art);
	rel_clear(&d->general);
	rel_clear(&d->unit);
	rel_clear(&d->two_point);
}

int split_cs(poly_ptr n0, poly_ptr n1, poly_ptr n2, rat_srcptr e)
{
	poly_t rest;
	if (poly_deg(e->num, V_C) > 1 || poly_deg(e->num, V_S) > 1)
		return 0;
	poly_init(rest);
	poly_coeff(n1, e->num, V_C, 1);
	poly_coeff(rest, e->num, V_C, 0);
	poly_coeff(n2, rest, V_S, 1);
	poly_coeff(n0, rest, V_S, 0);
	poly_clear(rest);
	/* no C*S cross terms */
	return !poly_has_var(n1, V_S);
}

int in_unit_direction(poly_ptr p, rat_srcptr c)
{
	static const int dir[3] = {V_u, V_v, V_w};
	rat_t t, s;
	rel_t none = {0};
	int ok;
	rat_init(t);
	rat_init(s);
	rat_set(t, c);
	/* u = l*U: a ratio of degree 0 keeps no l */
	for (int k = 0; k < 3; k++) {
		poly_t lv;
		poly_init(lv);
		poly_set_var(lv, V_l);
		poly_set_var(s->num, dir[k]);
		poly_mul(s->num, s->num, lv);
		memset(&s->den, 0, sizeof s->den);
		rat_subst(t, t, dir[k], s);
		poly_clear(lv);
	}
	rat_normalize(t, &none);
	ok = mono_is_one(&t->den) && !poly_has_var(t->num, V_l);
	if (ok)
		poly_set(p, t->num);
	rat_clear(t);
	rat_clear(s);
	return ok;
}

void apply_to_point(rat_t out[3], rat_t m[4][4], const rel_t *rel)
{
	static const int coord[3] = {V_x, V_y, V_z};
	rat_t t, xv;
	rat_init(t);
	rat_init(xv);
	for (int i = 0; i < 3; i++) {
		rat_set(out[i], m[i][3]);
		for (int j = 0; j < 3; j++) {
			rat_set_var(xv, coord[j]);
			rat_mul(t, m[i][j], xv);
			rat_add(out[i], out[i], t);
		}
		rat_normalize(out[i], rel);
	}
	rat_clear(t);
	rat_clear(xv);
}

void to_half_angle(rat_ptr out, rat_srcptr e, const rel_t *rel)
{
	rat_t c, s, t;
	rat_init(c);
	rat_init(s);
	rat_init(t);
	/* C = 1 - 2 sh^2 */
	rat_set_var(t, V_sh);
	rat_mul(c, t, t);
	poly_mul_si(c->num, c->num, -2);
	rat_set_si(t, 1);
	rat_add(c, c, t);
	/* S = 2 sh ch */
	rat_set_var(s, V_sh);
	rat_set_var(t, V_ch);
	rat_mul(s, s, t);
	poly_mul_si(s->num, s->num, 2);
	rat_subst(out, e, V_C, c);
	rat_subst(out, out, V_S, s);
	rat_normalize(out, rel);
	rat_clear(c);
	rat_clear(s);
	rat_clear(t);
}

/* dY/dX for a symbol Y that depends on the input X (as a rational), or 0
   if it does not: l = sqrt(u^2 + v^2 + w^2), r = sqrt(u^2 + v^2), and
   cos, sin of theta (X = DIFF_THETA). */
static int symbol_derivative(rat_ptr out, int y, int x)
{
	rat_t t;
	if ((y == V_l && (x == V_u || x == V_v || x == V_w)) || (y == V_r && (x == V_u || x == V_v))) {
		/* dl/du = u / l */
		rat_set_var(out, x);
		out->den.e[y]++;
		return 1;
	}
	if (x < 0 && (y == -2 - x || y == -1 - x)) {
		int cv = -2 - x;    /* d cos = -sin, d sin = cos */
		rat_init(t);
		rat_set_var(t, y == cv ? cv + 1 : cv);
		if (y == cv)
			poly_neg(t->num, t->num);
		rat_set(out, t);
		rat_clear(t);
		return 1;
	}
	return 0;
}

void rat_diff(rat_ptr out, rat_srcptr e, int x, const rel_t *rel)
{
	static const int dependent[] = {V_l, V_r, V_C, V_S, V_Ca, V_Sa, V_Cb, V_Sb, V_Cg, V_Sg, V_Ct, V_St};
	rat_t acc, term, dy;
	poly_t p;
	rat_init(acc);
	rat_init(term);
	rat_init(dy);
	poly_init(p);
	/* the numerator: its partial derivative, and through each symbol */
	if (x >= 0) {
		poly_diff(p, e->num, x);
		rat_set_poly(acc, p);
	}
	for (size_t k = 0; k < sizeof dependent / sizeof dependent[0]; k++) {
		int y = dependent[k];
		if (!poly_has_var(e->num, y) || !symbol_derivative(dy, y, x))
			continue;
		poly_diff(p, e->num, y);
		rat_set_poly(term, p);
		rat_mul(term, term, dy);
		rat_add(acc, acc, term);
	}
	rat_set_si(term, 1);    /* (dN) / m */
	term->den = e->den;
	rat_mul(acc, acc, term);
	/* the denominator m: d(1/m) = -(1/m) sum e_y dy / y */
	for (size_t k = 0; k < sizeof dependent / sizeof dependent[0]; k++) {
		int y = dependent[k];
		if (!e->den.e[y] || !symbol_derivative(dy, y, x))
			continue;
		rat_set_poly(term, e->num);
		poly_mul_si(term->num, term->num, -(long)e->den.e[y]);
		term->den = e->den;
		term->den.e[y]++;
		rat_mul(term, term, dy);
		rat_add(acc, acc, term);
	}
	rat_normalize(acc, rel);
	rat_set(out, acc);
	rat_clear(acc);
	rat_clear(term);
	rat_clear(dy);
	poly_clear(p);
}
