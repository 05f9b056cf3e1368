/* SPDX-License-Identifier: MIT */
#define _POSIX_C_SOURCE 200809L   /* open_memstream */
/* prove -- the identities `axisrot-gen verify` proves, exactly */
#include "prove.h"

#include <ctype.h>
#include <stdlib.h>
#include <string.h>

#include "catalog.h"
#include "parse.h"
#include "util.h"

/* The data file's line an identity's description comes from: "(file:N)"
   in it, or the line of the matrix or product its first word names. */
static void locate(proof_log_t *log, const char *what)
{
	const article_t *art = log->art;
	const char *paren = strchr(what, '(');
	char word[64];
	size_t n = strcspn(what, ": ");
	log->first_file = art ? art->file : NULL;
	log->first_line = 0;
	/* "(file:N)": the place is in the description */
	for (; paren; paren = strchr(paren + 1, '(')) {
		const char *colon = strchr(paren, ':'), *close = strchr(paren, ')');
		if (colon && close && colon < close && isdigit((unsigned char)colon[1])) {
			static char file[256];
			snprintf(file, sizeof file, "%.*s", (int)(colon - paren - 1), paren + 1);
			log->first_file = file;
			log->first_line = atoi(colon + 1);
			return;
		}
	}
	if (!art || n >= sizeof word)
		return;
	memcpy(word, what, n);
	word[n] = 0;
	if (article_find_matrix(art, word) >= 0) {
		log->first_line = art->matrix[article_find_matrix(art, word)].line;
	} else {
		const fn_spec_t *fn = fn_by_anchor(word);
		if (fn && fn->product && article_find_product(art, fn->product) >= 0)
			log->first_line = art->product[article_find_product(art, fn->product)].line;
		else if (fn && fn->matrix && article_find_matrix(art, fn->matrix) >= 0)
			log->first_line = art->matrix[article_find_matrix(art, fn->matrix)].line;
	}
}

void proof_log_report(const proof_log_t *log, const char *fallback_file)
{
	if (!log->failed)
		return;
	if (log->first_what[0])
		error_at(log->first_file ? log->first_file : fallback_file, log->first_line > 0 ? log->first_line : 1,
			 "%d %s not proved; the first: %s", log->failed, log->failed == 1 ? "identity is" : "identities are",
			 log->first_what);
	else
		error_at(fallback_file, 1, "%d identities are not proved", log->failed);
}

void proof_log_fail(proof_log_t *log, const char *file, int line, const char *what)
{
	if (!log->failed++) {
		log->first_file = file;
		log->first_line = line;
		snprintf(log->first_what, sizeof log->first_what, "%s", what);
	}
}

void prove_zero(proof_log_t *log, const char *what, rat_srcptr diff, const rel_t *rel)
{
	rat_t r;
	rat_init(r);
	rat_set(r, diff);
	rat_normalize(r, rel);
	if (poly_is_zero(r->num)) {
		log->proved++;
		if (log->out)
			fprintf(log->out, "proved: %s\n", what);
	} else {
		if (!log->failed++) {
			char *text = NULL;
			size_t size = 0;
			FILE *mem = open_memstream(&text, &size);
			locate(log, what);
			if (mem) {
				rat_fprint_short(mem, r, 120);
				fclose(mem);
			}
			snprintf(log->first_what, sizeof log->first_what, "%s; remainder: %s", what, text ? text : "");
			free(text);
		}
		if (log->out) {
			fprintf(log->out, "NOT PROVED: %s; remainder: ", what);
			rat_fprint_short(log->out, r, 240);
			fputc('\n', log->out);
		}
	}
	rat_clear(r);
}

/* a - b = 0 entry by entry (n x n), as one identity */
static void prove_matrix_equal(proof_log_t *log, const char *what, rat_t a[4][4], rat_t b[4][4],
			       int n, const rel_t *rel)
{
	rat_t diff, worst;
	int bad = 0;
	rat_init(diff);
	rat_init(worst);
	rat_set_si(worst, 0);
	for (int i = 0; i < n && !bad; i++)
		for (int j = 0; j < n && !bad; j++) {
			rat_sub(diff, a[i][j], b[i][j]);
			rat_normalize(diff, rel);
			if (!poly_is_zero(diff->num)) {
				char buf[256];
				snprintf(buf, sizeof buf, "%s (entry %d,%d)", what, i + 1, j + 1);
				prove_zero(log, buf, diff, rel);
				bad = 1;
			}
		}
	if (!bad)
		prove_zero(log, what, worst, rel);
	rat_clear(diff);
	rat_clear(worst);
}

static void identity(rat_t m[4][4])
{
	for (int i = 0; i < 4; i++)
		for (int j = 0; j < 4; j++)
			rat_set_si(m[i][j], i == j);
}

void prove_inverses(proof_log_t *log, derivation_t *d)
{
	rat_t p[4][4], a[4][4], b[4][4], id[4][4];
	matrix_init(p);
	matrix_init(a);
	matrix_init(b);
	matrix_init(id);
	identity(id);
	for (int i = 0; i < d->art.ninverses; i++) {
		const art_matrix_t *ma = &d->art.matrix[d->art.inverse[i][0]];
		const art_matrix_t *mb = &d->art.matrix[d->art.inverse[i][1]];
		char what[128];
		matrix_at_angle(a, (rat_t (*)[4])ma->m, -1);
		matrix_at_angle(b, (rat_t (*)[4])mb->m, -1);
		matrix_mul(p, a, b, &d->general);
		snprintf(what, sizeof what, "%s %s = I (%s:%d)", ma->name, mb->name, d->art.file,
			 d->art.inverse_line[i]);
		prove_matrix_equal(log, what, p, id, 4, &d->general);
	}
	matrix_clear(p);
	matrix_clear(a);
	matrix_clear(b);
	matrix_clear(id);
}

/* R R^T = I and det R = 1 for the 3x3 block R of m */
static void prove_rotation(proof_log_t *log, const char *name, rat_t m[4][4], const rel_t *rel)
{
	rat_t r[4][4], t[4][4], p[4][4], id[4][4], det, x, y;
	char what[128];
	matrix_init(r);
	matrix_init(t);
	matrix_init(p);
	matrix_init(id);
	rat_init(det);
	rat_init(x);
	rat_init(y);
	/* R and R^T, padded with the identity */
	for (int i = 0; i < 4; i++)
		for (int j = 0; j < 4; j++) {
			if (i < 3 && j < 3) {
				rat_set(r[i][j], m[i][j]);
				rat_set(t[i][j], m[j][i]);
			} else {
				rat_set_si(r[i][j], i == j);
				rat_set_si(t[i][j], i == j);
			}
		}
	matrix_mul(p, r, t, rel);
	identity(id);
	snprintf(what, sizeof what, "%s: R R^T = I", name);
	prove_matrix_equal(log, what, p, id, 3, rel);
	/* det R - 1 = sum over i of r0i (r1j r2k - r1k r2j) - 1, (i, j, k) cyclic */
	rat_set_si(det, -1);
	for (int i = 0; i < 3; i++) {
		int j = (i + 1) % 3, k = (i + 2) % 3;
		rat_mul(x, r[1][j], r[2][k]);
		rat_mul(y, r[1][k], r[2][j]);
		rat_sub(x, x, y);
		rat_mul(x, x, r[0][i]);
		rat_add(det, det, x);
	}
	snprintf(what, sizeof what, "%s: det R = 1", name);
	prove_zero(log, what, det, rel);
	matrix_clear(r);
	matrix_clear(t);
	matrix_clear(p);
	matrix_clear(id);
	rat_clear(det);
	rat_clear(x);
	rat_clear(y);
}

/* m with theta -> -theta: sin changes sign */
static void at_minus_theta(rat_t out[4][4], rat_t m[4][4])
{
	rat_t ms;
	rat_init(ms);
	rat_set_var(ms, V_S);
	rat_neg(ms, ms);
	for (int i = 0; i < 4; i++)
		for (int j = 0; j < 4; j++)
			rat_subst(out[i][j], m[i][j], V_S, ms);
	rat_clear(ms);
}

/* A matrix on homogeneous points keeps w = 1: its last row is (0,0,0,1). */
static void prove_homogeneous(proof_log_t *log, const char *name, rat_t m[4][4])
{
	rat_t row[4][4], want[4][4];
	char what[128];
	matrix_init(row);
	matrix_init(want);
	for (int i = 0; i < 4; i++)
		for (int j = 0; j < 4; j++) {
			rat_set_si(want[i][j], i == 3 && j == 3);
			if (i == 3)
				rat_set(row[i][j], m[i][j]);
			else
				rat_set_si(row[i][j], 0);
		}
	snprintf(what, sizeof what, "%s: last row (0, 0, 0, 1)", name);
	prove_matrix_equal(log, what, row, want, 4, &(rel_t){0});
	matrix_clear(row);
	matrix_clear(want);
}

/* Rodrigues' form of the rotation about the line: R = cos I + (1 - cos)
   n n^T + sin [n]x with n = <u,v,w>/l, and the translation (I - R) P1. */
static void rodrigues(rat_t m[4][4])
{
	static const int dir[3] = {V_u, V_v, V_w}, p1[3] = {V_a, V_b, V_c};
	/* [n]x: row i, column j has sign cross[i][j] times component k */
	static const int cross[3][3] = {{0, -1, 1}, {1, 0, -1}, {-1, 1, 0}};
	rat_t c, k, s, l, L, x, y;
	rat_init(c); rat_init(k); rat_init(s); rat_init(l); rat_init(L); rat_init(x); rat_init(y);
	rat_set_var(c, V_C);
	rat_set_var(s, V_S);
	rat_set_si(k, 1);
	rat_sub(k, k, c);
	rat_set_var(l, V_l);
	rat_mul(L, l, l);
	for (int i = 0; i < 3; i++)
		for (int j = 0; j < 3; j++) {
			rat_set_var(x, dir[i]);
			rat_set_var(y, dir[j]);
			rat_mul(x, x, y);
			rat_mul(x, x, k);
			rat_div(m[i][j], x, L);
			if (i == j)
				rat_add(m[i][j], m[i][j], c);
			if (cross[i][j]) {
				rat_set_var(x, dir[3 - i - j]);
				rat_mul(x, x, s);
				rat_div(x, x, l);
				if (cross[i][j] > 0)
					rat_add(m[i][j], m[i][j], x);
				else
					rat_sub(m[i][j], m[i][j], x);
			}
		}
	for (int i = 0; i < 3; i++) {
		rat_set_var(m[i][3], p1[i]);
		for (int j = 0; j < 3; j++) {
			rat_set_var(x, p1[j]);
			rat_mul(x, x, m[i][j]);
			rat_sub(m[i][3], m[i][3], x);
		}
		rat_set_si(m[3][i], 0);
	}
	rat_set_si(m[3][3], 1);
	rat_clear(c); rat_clear(k); rat_clear(s); rat_clear(l); rat_clear(L); rat_clear(x); rat_clear(y);
}

/* The derivatives of the point about the line (rat_diff): moving the point
   and the line together moves p with them (dp/dx + dp/dP1 = I); the
   direction's length does not matter (dp/du u + dp/dv v + dp/dw w = 0);
   dp/dtheta = n x (p - P1), n = <u,v,w> / l. */
static void prove_jacobian_facts(proof_log_t *log, derivation_t *d)
{
	static const int X[3] = {V_x, V_y, V_z}, P[3] = {V_a, V_b, V_c}, U[3] = {V_u, V_v, V_w};
	const rel_t *g = &d->general;
	rat_t p[3], a[4][4], b[4][4], t, s, q[3];
	matrix_init(a);
	matrix_init(b);
	rat_init(t);
	rat_init(s);
	for (int i = 0; i < 3; i++) {
		rat_init(p[i]);
		rat_init(q[i]);
	}
	apply_to_point(p, d->line, g);
	identity(b);
	for (int i = 0; i < 3; i++)
		for (int j = 0; j < 3; j++) {
			rat_diff(a[i][j], p[i], X[j], g);
			rat_diff(t, p[i], P[j], g);
			rat_add(a[i][j], a[i][j], t);
		}
	prove_matrix_equal(log, "line-point-jacobian: dp/dx + dp/dP1 = I", a, b, 3, g);
	matrix_clear(a);
	matrix_clear(b);
	matrix_init(a);
	matrix_init(b);
	for (int i = 0; i < 3; i++) {
		rat_set_si(a[i][0], 0);
		for (int k = 0; k < 3; k++) {
			rat_diff(t, p[i], U[k], g);
			rat_set_var(s, U[k]);
			rat_mul(t, t, s);
			rat_add(a[i][0], a[i][0], t);
		}
	}
	prove_matrix_equal(log, "line-point-jacobian: dp/du u + dp/dv v + dp/dw w = 0 (scale-free)", a, b, 1, g);
	/* n x (p - P1) */
	for (int i = 0; i < 3; i++) {
		rat_set_var(t, P[i]);
		rat_sub(q[i], p[i], t);
	}
	for (int i = 0; i < 3; i++) {
		int j = (i + 1) % 3, k = (i + 2) % 3;
		rat_set_var(t, U[j]);
		rat_mul(t, t, q[k]);
		rat_set_var(s, U[k]);
		rat_mul(s, s, q[j]);
		rat_sub(b[i][0], t, s);
		rat_set_si(t, 1);
		t->den.e[V_l] = 1;
		rat_mul(b[i][0], b[i][0], t);
		rat_diff(a[i][0], p[i], DIFF_THETA, g);
	}
	prove_matrix_equal(log, "line-point-jacobian: dp/dtheta = n x (p - P1), n = <u,v,w>/l", a, b, 1, g);
	matrix_clear(a);
	matrix_clear(b);
	rat_clear(t);
	rat_clear(s);
	for (int i = 0; i < 3; i++) {
		rat_clear(p[i]);
		rat_clear(q[i]);
	}
}

void prove_properties(proof_log_t *log, derivation_t *d)
{
	rat_t a[4][4], b[4][4], id[4][4], pt[3], diff, t;
	const rel_t *g = &d->general, *u = &d->unit;
	matrix_init(a);
	matrix_init(b);
	matrix_init(id);
	for (int i = 0; i < 3; i++)
		rat_init(pt[i]);
	rat_init(diff);
	rat_init(t);
	identity(id);

	for (int k = 0; k < d->art.nmatrices; k++)
		prove_homogeneous(log, d->art.matrix[k].name, d->art.matrix[k].m);
	prove_homogeneous(log, "line-matrix", d->line);
	prove_homogeneous(log, "xyz", d->xyz);
	prove_homogeneous(log, "zyx", d->zyx);
	prove_rotation(log, "line-matrix", d->line, g);
	prove_rotation(log, "unit-line-matrix", d->line, u);
	prove_rotation(log, "axis-matrix", d->axis, g);
	prove_rotation(log, "rx", d->rx, g);
	prove_rotation(log, "ry", d->ry, g);
	prove_rotation(log, "rz", d->rz, g);
	prove_rotation(log, "xyz", d->xyz, g);
	prove_rotation(log, "zyx", d->zyx, g);

	/* the product is Rodrigues' rotation, with the translation (I - R) P1 */
	rodrigues(a);
	prove_matrix_equal(log, "line-matrix = cos I + (1 - cos) n n^T + sin [n]x, n = <u,v,w>/l, "
			   "translation (I - R) P1 (Rodrigues)", a, d->line, 4, g);
	prove_matrix_equal(log, "unit-line-matrix = cos I + (1 - cos) n n^T + sin [n]x, n = <u,v,w>, "
			   "translation (I - R) P1 (Rodrigues)", a, d->line, 4, u);

	prove_jacobian_facts(log, d);

	/* M(theta) M(-theta) = I */
	at_minus_theta(a, d->line);
	matrix_mul(b, d->line, a, g);
	prove_matrix_equal(log, "line-matrix: M(theta) M(-theta) = I", b, id, 4, g);
	matrix_mul(b, d->line, a, u);
	prove_matrix_equal(log, "unit-line-matrix: M(theta) M(-theta) = I", b, id, 4, u);

	/* M (P1 + t <u,v,w>) = P1 + t <u,v,w> */
	{
		static const int p1[3] = {V_a, V_b, V_c}, dir[3] = {V_u, V_v, V_w};
		static const int xyz[3] = {V_x, V_y, V_z};
		const rel_t *rels[2] = {g, u};
		const char *names[2] = {"line-matrix", "unit-line-matrix"};
		for (int r = 0; r < 2; r++) {
			char what[128];
			int bad = 0;
			apply_to_point(pt, d->line, rels[r]);
			for (int i = 0; i < 3 && !bad; i++) {
				rat_t q, s;
				rat_init(q);
				rat_init(s);
				/* pt_i at x = a + t u, ...; minus (a_i + t u_i) */
				rat_set(diff, pt[i]);
				for (int k = 0; k < 3; k++) {
					rat_set_var(q, p1[k]);
					rat_set_var(s, V_t);
					rat_set_var(t, dir[k]);
					rat_mul(s, s, t);
					rat_add(q, q, s);
					rat_subst(diff, diff, xyz[k], q);
				}
				rat_set_var(q, p1[i]);
				rat_set_var(s, V_t);
				rat_set_var(t, dir[i]);
				rat_mul(s, s, t);
				rat_add(q, q, s);
				rat_sub(diff, diff, q);
				rat_normalize(diff, rels[r]);
				if (!poly_is_zero(diff->num)) {
					snprintf(what, sizeof what, "%s fixes P1 + t <u,v,w> (coordinate %d)", names[r], i + 1);
					prove_zero(log, what, diff, rels[r]);
					bad = 1;
				}
				rat_clear(q);
				rat_clear(s);
			}
			if (!bad) {
				snprintf(what, sizeof what, "%s fixes P1 + t <u,v,w>", names[r]);
				rat_set_si(diff, 0);
				prove_zero(log, what, diff, rels[r]);
			}
		}
	}

	/* the product multiplied out under L = 1 from the start is the general
	   product at L = 1 */
	{
		int p = article_find_product(&d->art, "line");
		article_multiply(a, &d->art, p, u);
		prove_matrix_equal(log, "unit-line-matrix multiplied out with L = 1 = line-matrix at L = 1",
				   a, d->line, 4, u);
		p = article_find_product(&d->art, "axis");
		article_multiply(a, &d->art, p, u);
		prove_matrix_equal(log, "unit-axis-matrix multiplied out with L = 1 = axis-matrix at L = 1",
				   a, d->axis, 3, u);
	}

	/* T_z T_xz <u,v,w> = (0, 0, sqrt L) */
	{
		int mxz = article_find_matrix(&d->art, "T_xz"), mz = article_find_matrix(&d->art, "T_z");
		rat_t col[4][4], want[4][4];
		static const int dir[3] = {V_u, V_v, V_w};
		matrix_init(col);
		matrix_init(want);
		if (mxz >= 0 && mz >= 0) {
			matrix_mul(a, d->art.matrix[mz].m, d->art.matrix[mxz].m, g);
			for (int i = 0; i < 4; i++)
				for (int j = 0; j < 4; j++) {
					rat_set_si(col[i][j], 0);
					rat_set_si(want[i][j], 0);
				}
			for (int k = 0; k < 3; k++)
				rat_set_var(col[k][0], dir[k]);
			rat_set_var(want[2][0], V_l);
			matrix_mul(b, a, col, g);
			prove_matrix_equal(log, "T_z T_xz <u,v,w> = (0, 0, sqrt(L))", b, want, 4, g);
		}
		matrix_clear(col);
		matrix_clear(want);
	}

	/* the composed rotations are the products of the elementary ones */
	matrix_mul(a, d->ry, d->rx, g);
	matrix_mul(b, d->rz, a, g);
	prove_matrix_equal(log, "xyz = R_z(gamma) R_y(beta) R_x(alpha)", d->xyz, b, 4, g);
	matrix_mul(a, d->ry, d->rz, g);
	matrix_mul(b, d->rx, a, g);
	prove_matrix_equal(log, "zyx = R_x(alpha) R_y(beta) R_z(gamma)", d->zyx, b, 4, g);

	matrix_clear(a);
	matrix_clear(b);
	matrix_clear(id);
	for (int i = 0; i < 3; i++)
		rat_clear(pt[i]);
	rat_clear(diff);
	rat_clear(t);
}

int derived_entry(rat_ptr out, const rel_t **rel, derivation_t *d, const char *name, int i, int j)
{
	int unit = strncmp(name, "unit-", 5) == 0;
	const char *base = unit ? name + 5 : name;
	*rel = unit ? &d->unit : &d->general;
	if (strcmp(base, "line-matrix") == 0 || strcmp(base, "axis-matrix") == 0) {
		int n = base[0] == 'l' ? 4 : 3;
		if (i < 1 || i > n || j < 1 || j > n)
			return 0;
		rat_set(out, (base[0] == 'l' ? d->line : d->axis)[i - 1][j - 1]);
		return 1;
	}
	if (strcmp(base, "line-point") == 0 || strcmp(base, "axis-point") == 0) {
		rat_t p[3];
		if (i < 1 || i > 3 || j != 0)
			return 0;
		for (int k = 0; k < 3; k++)
			rat_init(p[k]);
		apply_to_point(p, base[0] == 'l' ? d->line : d->axis, *rel);
		rat_set(out, p[i - 1]);
		for (int k = 0; k < 3; k++)
			rat_clear(p[k]);
		return 1;
	}
	return 0;
}

int prove_published(proof_log_t *log, derivation_t *d, const char *file)
{
	FILE *in = fopen(file, "r");
	char buf[2048];
	int line = 0;
	rat_t pub, der, diff;
	if (!in) {
		error_at(NULL, 0, "cannot open %s", file);
		return 0;
	}
	rat_init(pub);
	rat_init(der);
	rat_init(diff);
	while (fgets(buf, sizeof buf, in)) {
		char name[64], *eq, *hash = strchr(buf, '#');
		int i = 0, j = 0, n;
		const rel_t *rel;
		line++;
		if (hash)
			*hash = 0;
		buf[strcspn(buf, "\r\n")] = 0;
		if (strspn(buf, " \t") == strlen(buf))
			continue;
		eq = strchr(buf, '=');
		if (!eq) {
			error_at(file, line, "expected 'NAME i,j = EXPR', 'NAME k = EXPR' or 'define NAME = EXPR'");
			continue;
		}
		*eq = 0;
		if (sscanf(buf, "define %63s", name) == 1) {
			rat_t v;
			rat_init(v);
			if (parse_expr(v, eq + 1, file, line))
				parse_define(name, v);
			rat_clear(v);
			continue;
		}
		n = sscanf(buf, "%63s %d,%d", name, &i, &j);
		if (n < 2 || !derived_entry(der, &rel, d, name, i, n == 3 ? j : 0)) {
			error_at(file, line, "unknown matrix or entry '%s'", buf);
			continue;
		}
		if (!parse_expr(pub, eq + 1, file, line))
			continue;
		rat_sub(diff, der, pub);
		{
			char what[160];
			if (n == 3)
				snprintf(what, sizeof what, "%s %d,%d = published (%s:%d)", name, i, j, file, line);
			else
				snprintf(what, sizeof what, "%s %d = published (%s:%d)", name, i, file, line);
			prove_zero(log, what, diff, rel);
		}
	}
	parse_clear_defines();
	fclose(in);
	rat_clear(pub);
	rat_clear(der);
	rat_clear(diff);
	return 1;
}
