/* SPDX-License-Identifier: MIT */
/* gappa-table -- the scripts of every function (gappa-table.h) */
#include "gappa-table.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "output.h"
#include "util.h"

int certified_read(const char *file, certified_t *t)
{
	FILE *f = fopen(file, "r");
	char line[512];
	int lineno = 0, ok = 1;
	t->r = NULL;
	t->n = 0;
	if (!f) {
		error_at(file, 0, "cannot read it");
		return 0;
	}
	while (fgets(line, sizeof line, f)) {
		certified_row_t r = {0};
		lineno++;
		if (line[0] == '#' || line[0] == '\n')
			continue;
		if (sscanf(line, "%63s %31s %15s %lf", r.name, r.type, r.style, &r.bound) != 4 || !(r.bound >= 0)) {
			error_at(file, lineno, "not a row \"function type style bound\" (a bound >= 0, ulps)");
			ok = 0;
			continue;
		}
		r.line = lineno;
		t->r = xrealloc(t->r, (size_t)(t->n + 1) * sizeof *t->r);
		t->r[t->n++] = r;
	}
	fclose(f);
	return ok;
}

certified_row_t *certified_find(certified_t *t, const fn_ctx_t *c)
{
	for (int i = 0; i < t->n; i++)
		if (!strcmp(t->r[i].name, c->fn->name) && !strcmp(t->r[i].type, precs[c->prec].option)
		    && !strcmp(t->r[i].style, style_name(c->style)))
			return &t->r[i];
	return NULL;
}

void certified_free(certified_t *t)
{
	free(t->r);
	t->r = NULL;
	t->n = 0;
}

int gappa_write(const char *dir, const char *certified, derivation_t *d, const table_opts_t *o,
		const gappa_opts_t *g)
{
	certified_t rows = {0};
	int ok = 1;
	if (certified && !certified_read(certified, &rows)) {
		certified_free(&rows);
		return 0;
	}
	for (int f = 0; f < fn_count; f++)
		for (int s = 0; s < NSTYLES; s++)
			for (int p = 0; p < NPRECS; p++) {
				const fn_spec_t *fn = &fn_catalog[f];
				fn_ctx_t c;
				const char *why;
				int faces;
				double bound = 0;
				if (!table_selects(o, fn, s, p))
					continue;
				fn_build(&c, d, fn, (style_t)s, (prec_id)p, NULL);
				faces = gappa_faces(&c, g, &why);
				if (faces && certified) {
					certified_row_t *r = certified_find(&rows, &c);
					if (!r) {
						error_at(certified, 0, "%s %s %s: no certified bound: run make gappa-bounds",
							 fn->name, precs[p].option, style_name((style_t)s));
						ok = 0;
						faces = 0;
					} else {
						r->used = 1;
						bound = r->bound;
					}
				}
				for (int k = 0; k < faces; k++)
					for (int e = 0; e < c.nout; e++) {
						output_t out;
						const char *face = gappa_face_name(&c, k);
						char entry[16];
						size_t size = strlen(dir) + strlen(fn->name) + 48;
						char *path = xmalloc(size);
						FILE *file;
						if (gappa_entry_exact(&c, e)) {
							free(path);
							continue;
						}
						gappa_entry_name(&c, e, entry, sizeof entry);
						snprintf(path, size, "%s/%s-%s-%s-%s%s%s.g", dir, fn->name, precs[p].option,
							 style_name((style_t)s), entry, *face ? "-" : "", face);
						if (!(file = output_open(&out, path))) {
							ok = 0;
						} else {
							gappa_script(file, &c, g, k, e, bound, o->banner);
							ok &= output_close(&out, 1);
						}
						free(path);
					}
				fn_release(&c);
			}
	for (int i = 0; i < rows.n; i++)
		if (!rows.r[i].used) {
			const fn_spec_t *fn = fn_by_name(rows.r[i].name);
			const prec_t *prec = prec_by_option(rows.r[i].type);
			int s = style_by_name(rows.r[i].style);
			/* a row of a function the options leave out is not an error */
			if (fn && prec && s >= 0 && !table_selects(o, fn, s, (int)(prec - precs)))
				continue;
			error_at(certified, rows.r[i].line, "%s %s %s: no such function with a script", rows.r[i].name,
				 rows.r[i].type, rows.r[i].style);
			ok = 0;
		}
	certified_free(&rows);
	return ok;
}
