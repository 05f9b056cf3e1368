/* SPDX-License-Identifier: MIT */
/* catalog -- the library's functions as data: one row per function, read
   by everything that lists them; and the precisions they come in */
#include "catalog.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "derive.h"
#include "util.h"

const prec_t precs[NPRECS] = {
	[PREC_DOUBLE] = {.option = "double", .type = "double", .suffix = "", .csuffix = "",
			 .limits = "DBL", .accurate_eval = PREC_DOUBLE, .bits = 53,
			 .scale_min = -1020, .double_word = 1},
	/* float's accurate style is evaluated in double, where its squares
	   cannot overflow and plain arithmetic is accurate enough */
	[PREC_FLOAT] = {.option = "float", .type = "float", .suffix = "f", .csuffix = "f",
			.limits = "FLT", .accurate_eval = PREC_DOUBLE, .bits = 24,
			.scale_min = -1020, .double_word = 0},
	[PREC_LONG_DOUBLE] = {.option = "long-double", .type = "long double", .suffix = "l",
			      .csuffix = "L", .limits = "LDBL", .accurate_eval = PREC_LONG_DOUBLE,
			      .bits = 64, .scale_min = -16380, .double_word = 1},
};

const prec_t *prec_by_option(const char *option)
{
	for (int p = 0; p < NPRECS; p++)
		if (strcmp(option, precs[p].option) == 0)
			return &precs[p];
	return NULL;
}

const prec_t *prec_eval(prec_id p, style_t style)
{
	return style == STYLE_PAPER ? &precs[p] : &precs[precs[p].accurate_eval];
}

static const char *const style_names[NSTYLES] = {"accurate", "paper", "fast"};

const char *style_name(style_t s)
{
	return style_names[s];
}

int style_by_name(const char *name)
{
	for (int s = 0; s < NSTYLES; s++)
		if (strcmp(name, style_names[s]) == 0)
			return s;
	return -1;
}

const char *style_infix(style_t s)
{
	return s == STYLE_PAPER ? "paper_" : s == STYLE_FAST ? "fast_" : "";
}

static const param_t params[] = {
	{"x", ROLE_POINT, V_x}, {"y", ROLE_POINT, V_y}, {"z", ROLE_POINT, V_z},
	{"a", ROLE_LINE_POINT, V_a}, {"b", ROLE_LINE_POINT, V_b}, {"c", ROLE_LINE_POINT, V_c},
	{"d", ROLE_SECOND_POINT, V_d}, {"e", ROLE_SECOND_POINT, V_e}, {"f", ROLE_SECOND_POINT, V_f},
	{"u", ROLE_DIRECTION, V_u}, {"v", ROLE_DIRECTION, V_v}, {"w", ROLE_DIRECTION, V_w},
	{"theta", ROLE_ANGLE, V_C}, {"alpha", ROLE_ANGLE, V_Ca}, {"beta", ROLE_ANGLE, V_Cb},
	{"gamma", ROLE_ANGLE, V_Cg},
	/* a batch's point, read from its arrays (build.c): in no signature */
	{"px", ROLE_POINT, V_x}, {"py", ROLE_POINT, V_y}, {"pz", ROLE_POINT, V_z},
};

const param_t *param_by_name(const char *name)
{
	for (size_t i = 0; i < sizeof params / sizeof params[0]; i++)
		if (strcmp(params[i].name, name) == 0)
			return &params[i];
	return NULL;
}

#define LINE "a b c u v w theta"
#define POINT_LINE "x y z a b c u v w theta"
#define AXIS "u v w theta"
#define POINT_AXIS "x y z u v w theta"

#define DEGREES (STYLE_BIT(STYLE_ACCURATE) | STYLE_BIT(STYLE_FAST))

const fn_spec_t fn_catalog[] = {
	{.name = "line_matrix", .product = "line", .build = BUILD_ROTATION, .form = FORM_GENERAL,
	 .shape = SHAPE_MATRIX4, .params = LINE, .styles = STYLES_ALL, .check = CHECK_DIRECTION,
	 .section = "section 6", .anchor = "line-matrix", .group = "line",
	 .summary = "The 4x4 matrix of the rotation by theta about the line through (a,b,c)\n"
		    "   with direction <u,v,w>"},
	{.name = "line_matrix_unit", .product = "line", .build = BUILD_ROTATION, .form = FORM_UNIT,
	 .shape = SHAPE_MATRIX4, .params = LINE, .styles = STYLES_ALL, .check = CHECK_NONE,
	 .section = "section 6", .anchor = "unit-line-matrix", .group = "line",
	 .summary = "The 4x4 matrix of the rotation by theta about the line through (a,b,c)\n"
		    "   with unit direction <u,v,w>"},
	{.name = "line_point", .product = "line", .build = BUILD_ROTATION, .form = FORM_GENERAL,
	 .shape = SHAPE_POINT, .params = POINT_LINE, .styles = STYLES_ALL, .check = CHECK_DIRECTION,
	 .section = "section 6", .anchor = "line-point", .group = "line",
	 .summary = "f(x,y,z,a,b,c,u,v,w,theta): the point (x,y,z) rotated by theta about the\n"
		    "   line through (a,b,c) with direction <u,v,w>"},
	{.name = "line_point_unit", .product = "line", .build = BUILD_ROTATION, .form = FORM_UNIT,
	 .shape = SHAPE_POINT, .params = POINT_LINE, .styles = STYLES_ALL, .check = CHECK_NONE,
	 .section = "section 6", .anchor = "unit-line-point", .group = "line",
	 .summary = "f(x,y,z,a,b,c,u,v,w,theta): the point (x,y,z) rotated by theta about the\n"
		    "   line through (a,b,c) with unit direction <u,v,w>"},
	{.name = "axis_matrix", .product = "axis", .build = BUILD_ROTATION, .form = FORM_GENERAL,
	 .shape = SHAPE_MATRIX3, .params = AXIS, .styles = STYLES_ALL, .check = CHECK_DIRECTION,
	 .section = "section 5", .anchor = "axis-matrix", .group = "axis",
	 .summary = "The 3x3 matrix of the rotation by theta about the axis <u,v,w> through\n"
		    "   the origin"},
	{.name = "axis_matrix_unit", .product = "axis", .build = BUILD_ROTATION, .form = FORM_UNIT,
	 .shape = SHAPE_MATRIX3, .params = AXIS, .styles = STYLES_ALL, .check = CHECK_NONE,
	 .section = "section 5", .anchor = "unit-axis-matrix", .group = "axis",
	 .summary = "The 3x3 matrix of the rotation by theta about the unit axis <u,v,w>\n"
		    "   through the origin"},
	{.name = "axis_point", .product = "axis", .build = BUILD_ROTATION, .form = FORM_GENERAL,
	 .shape = SHAPE_POINT, .params = POINT_AXIS, .styles = STYLES_ALL, .check = CHECK_DIRECTION,
	 .section = "section 5", .anchor = "axis-point", .group = "axis",
	 .summary = "f(x,y,z,u,v,w,theta): the point (x,y,z) rotated by theta about the axis\n"
		    "   <u,v,w> through the origin"},
	{.name = "axis_point_unit", .product = "axis", .build = BUILD_ROTATION, .form = FORM_UNIT,
	 .shape = SHAPE_POINT, .params = POINT_AXIS, .styles = STYLES_ALL, .check = CHECK_NONE,
	 .section = "section 5", .anchor = "unit-axis-point", .group = "axis",
	 .summary = "f(x,y,z,u,v,w,theta): the point (x,y,z) rotated by theta about the unit\n"
		    "   axis <u,v,w> through the origin"},
	{.name = "two_point_matrix", .product = "line", .build = BUILD_ROTATION, .form = FORM_GENERAL,
	 .shape = SHAPE_MATRIX4, .params = "a b c d e f theta", .styles = STYLES_ALL,
	 .check = CHECK_TWO_POINTS, .section = "section 6", .anchor = "two-point-matrix",
	 .group = "two-point",
	 .summary = "The 4x4 matrix of the rotation by theta about the line through\n"
		    "   P1 = (a,b,c) and P2 = (d,e,f), direction <d-a, e-b, f-c>"},
	{.name = "rx", .matrix = "R_x", .angle = "alpha", .build = BUILD_ENTRIES, .shape = SHAPE_MATRIX4,
	 .params = "alpha", .styles = STYLES_ALL, .section = "section 3", .anchor = "rx",
	 .group = "elementary", .summary = "R_x(alpha), the rotation by alpha about the x axis"},
	{.name = "ry", .matrix = "R_y", .angle = "beta", .build = BUILD_ENTRIES, .shape = SHAPE_MATRIX4,
	 .params = "beta", .styles = STYLES_ALL, .section = "section 3", .anchor = "ry",
	 .group = "elementary", .summary = "R_y(beta), the rotation by beta about the y axis"},
	{.name = "rz", .matrix = "R_z", .angle = "gamma", .build = BUILD_ENTRIES, .shape = SHAPE_MATRIX4,
	 .params = "gamma", .styles = STYLES_ALL, .section = "section 3", .anchor = "rz",
	 .group = "elementary", .summary = "R_z(gamma), the rotation by gamma about the z axis"},
	{.name = "xyz", .product = "xyz", .build = BUILD_ENTRIES, .shape = SHAPE_MATRIX4,
	 .params = "alpha beta gamma", .styles = STYLES_ALL, .section = "section 3",
	 .anchor = "xyz", .group = "elementary",
	 .summary = "R_z(gamma) R_y(beta) R_x(alpha): about x, then y, then z"},
	{.name = "zyx", .product = "zyx", .build = BUILD_ENTRIES, .shape = SHAPE_MATRIX4,
	 .params = "alpha beta gamma", .styles = STYLES_ALL, .section = "section 3",
	 .anchor = "zyx", .group = "elementary",
	 .summary = "R_x(alpha) R_y(beta) R_z(gamma): about z, then y, then x"},
	{.name = "line_matrix_deg", .product = "line", .build = BUILD_ROTATION, .form = FORM_GENERAL,
	 .shape = SHAPE_MATRIX4, .params = LINE, .styles = DEGREES, .check = CHECK_DIRECTION,
	 .section = "section 6", .anchor = "line-matrix", .group = "degrees", .degrees = 1,
	 .summary = "The 4x4 matrix of the rotation by theta degrees about the line through\n"
		    "   (a,b,c) with direction <u,v,w>"},
	{.name = "line_matrix_unit_deg", .product = "line", .build = BUILD_ROTATION, .form = FORM_UNIT,
	 .shape = SHAPE_MATRIX4, .params = LINE, .styles = DEGREES, .check = CHECK_NONE,
	 .section = "section 6", .anchor = "unit-line-matrix", .group = "degrees", .degrees = 1,
	 .summary = "The 4x4 matrix of the rotation by theta degrees about the line through\n"
		    "   (a,b,c) with unit direction <u,v,w>"},
	{.name = "line_point_deg", .product = "line", .build = BUILD_ROTATION, .form = FORM_GENERAL,
	 .shape = SHAPE_POINT, .params = POINT_LINE, .styles = DEGREES, .check = CHECK_DIRECTION,
	 .section = "section 6", .anchor = "line-point", .group = "degrees", .degrees = 1,
	 .summary = "The point (x,y,z) rotated by theta degrees about the line through\n"
		    "   (a,b,c) with direction <u,v,w>"},
	{.name = "line_point_unit_deg", .product = "line", .build = BUILD_ROTATION, .form = FORM_UNIT,
	 .shape = SHAPE_POINT, .params = POINT_LINE, .styles = DEGREES, .check = CHECK_NONE,
	 .section = "section 6", .anchor = "unit-line-point", .group = "degrees", .degrees = 1,
	 .summary = "The point (x,y,z) rotated by theta degrees about the line through\n"
		    "   (a,b,c) with unit direction <u,v,w>"},
	{.name = "axis_matrix_deg", .product = "axis", .build = BUILD_ROTATION, .form = FORM_GENERAL,
	 .shape = SHAPE_MATRIX3, .params = AXIS, .styles = DEGREES, .check = CHECK_DIRECTION,
	 .section = "section 5", .anchor = "axis-matrix", .group = "degrees", .degrees = 1,
	 .summary = "The 3x3 matrix of the rotation by theta degrees about the axis <u,v,w>\n"
		    "   through the origin"},
	{.name = "axis_matrix_unit_deg", .product = "axis", .build = BUILD_ROTATION, .form = FORM_UNIT,
	 .shape = SHAPE_MATRIX3, .params = AXIS, .styles = DEGREES, .check = CHECK_NONE,
	 .section = "section 5", .anchor = "unit-axis-matrix", .group = "degrees", .degrees = 1,
	 .summary = "The 3x3 matrix of the rotation by theta degrees about the unit axis\n"
		    "   <u,v,w> through the origin"},
	{.name = "axis_point_deg", .product = "axis", .build = BUILD_ROTATION, .form = FORM_GENERAL,
	 .shape = SHAPE_POINT, .params = POINT_AXIS, .styles = DEGREES, .check = CHECK_DIRECTION,
	 .section = "section 5", .anchor = "axis-point", .group = "degrees", .degrees = 1,
	 .summary = "The point (x,y,z) rotated by theta degrees about the axis <u,v,w>\n"
		    "   through the origin"},
	{.name = "axis_point_unit_deg", .product = "axis", .build = BUILD_ROTATION, .form = FORM_UNIT,
	 .shape = SHAPE_POINT, .params = POINT_AXIS, .styles = DEGREES, .check = CHECK_NONE,
	 .section = "section 5", .anchor = "unit-axis-point", .group = "degrees", .degrees = 1,
	 .summary = "The point (x,y,z) rotated by theta degrees about the unit axis <u,v,w>\n"
		    "   through the origin"},
	{.name = "rx_deg", .matrix = "R_x", .angle = "alpha", .build = BUILD_ENTRIES, .shape = SHAPE_MATRIX4,
	 .params = "alpha", .styles = DEGREES, .section = "section 3", .anchor = "rx",
	 .group = "degrees", .degrees = 1,
	 .summary = "R_x(alpha), the rotation by alpha degrees about the x axis"},
	{.name = "ry_deg", .matrix = "R_y", .angle = "beta", .build = BUILD_ENTRIES, .shape = SHAPE_MATRIX4,
	 .params = "beta", .styles = DEGREES, .section = "section 3", .anchor = "ry",
	 .group = "degrees", .degrees = 1,
	 .summary = "R_y(beta), the rotation by beta degrees about the y axis"},
	{.name = "rz_deg", .matrix = "R_z", .angle = "gamma", .build = BUILD_ENTRIES, .shape = SHAPE_MATRIX4,
	 .params = "gamma", .styles = DEGREES, .section = "section 3", .anchor = "rz",
	 .group = "degrees", .degrees = 1,
	 .summary = "R_z(gamma), the rotation by gamma degrees about the z axis"},
	{.name = "xyz_deg", .product = "xyz", .build = BUILD_ENTRIES, .shape = SHAPE_MATRIX4,
	 .params = "alpha beta gamma", .styles = DEGREES, .section = "section 3",
	 .anchor = "xyz", .group = "degrees", .degrees = 1,
	 .summary = "R_z(gamma) R_y(beta) R_x(alpha), the angles in degrees"},
	{.name = "zyx_deg", .product = "zyx", .build = BUILD_ENTRIES, .shape = SHAPE_MATRIX4,
	 .params = "alpha beta gamma", .styles = DEGREES, .section = "section 3",
	 .anchor = "zyx", .group = "degrees", .degrees = 1,
	 .summary = "R_x(alpha) R_y(beta) R_z(gamma), the angles in degrees"},
	{.name = "line_point_jacobian", .product = "line", .build = BUILD_ROTATION, .form = FORM_GENERAL,
	 .shape = SHAPE_JACOBIAN, .params = POINT_LINE, .styles = DEGREES, .check = CHECK_DIRECTION,
	 .section = "section 6", .anchor = "line-point-jacobian", .group = "derivatives",
	 .summary = "p as axisrot_line_point (axisrot_fast_line_point in the fast style)\n"
		    "   computes it, and J[i][k] = dp_i/dq_k for\n"
		    "   q = (x, y, z, a, b, c, u, v, w, theta)"},
	{.name = "axis_point_jacobian", .product = "axis", .build = BUILD_ROTATION, .form = FORM_GENERAL,
	 .shape = SHAPE_JACOBIAN, .params = POINT_AXIS, .styles = DEGREES, .check = CHECK_DIRECTION,
	 .section = "section 5", .anchor = "axis-point-jacobian", .group = "derivatives",
	 .summary = "p as axisrot_axis_point (axisrot_fast_axis_point in the fast style)\n"
		    "   computes it, and J[i][k] = dp_i/dq_k for\n"
		    "   q = (x, y, z, u, v, w, theta)"},
	{.name = "line_matrix_dtheta", .product = "line", .build = BUILD_ROTATION, .form = FORM_GENERAL,
	 .shape = SHAPE_MATRIX4, .params = LINE, .styles = DEGREES, .check = CHECK_DIRECTION,
	 .section = "section 6", .anchor = "line-matrix-dtheta", .group = "derivatives",
	 .derivative = "theta",
	 .summary = "dM/dtheta, M the 4x4 matrix of axisrot_line_matrix (its last row zero)"},
	{.name = "t_p1", .matrix = "T_P1", .build = BUILD_ENTRIES, .shape = SHAPE_MATRIX4,
	 .params = "a b c", .styles = STYLE_BIT(STYLE_ACCURATE), .section = "section 2",
	 .anchor = "t-p1", .group = "steps",
	 .summary = "T_P1, the translation of P1 = (a,b,c) to the origin"},
	{.name = "t_xz", .matrix = "T_xz", .build = BUILD_ENTRIES, .shape = SHAPE_MATRIX4,
	 .params = "u v w", .styles = STYLE_BIT(STYLE_ACCURATE), .check = CHECK_XZ,
	 .section = "section 4", .anchor = "t-xz", .group = "steps",
	 .summary = "T_xz, the rotation about z that takes <u,v,w> into the xz plane"},
	{.name = "t_z", .matrix = "T_z", .build = BUILD_ENTRIES, .shape = SHAPE_MATRIX4,
	 .params = "u v w", .styles = STYLE_BIT(STYLE_ACCURATE), .check = CHECK_XZ,
	 .section = "section 4", .anchor = "t-z", .group = "steps",
	 .summary = "T_z, the rotation about y that takes T_xz <u,v,w> onto the z axis"},
	{.name = "line_points", .product = "line", .build = BUILD_ROTATION, .form = FORM_GENERAL,
	 .shape = SHAPE_POINT, .batch = BATCH_AOS, .params = LINE, .styles = STYLES_ALL,
	 .check = CHECK_DIRECTION, .section = "section 6", .anchor = "line-point", .group = "batch",
	 .summary = "Rotate n points stored as (x,y,z) triples (out may equal in) by theta\n"
		    "   about the line through (a,b,c) with direction <u,v,w>"},
	{.name = "line_points_unit", .product = "line", .build = BUILD_ROTATION, .form = FORM_UNIT,
	 .shape = SHAPE_POINT, .batch = BATCH_AOS, .params = LINE, .styles = STYLES_ALL,
	 .check = CHECK_NONE, .section = "section 6", .anchor = "unit-line-point", .group = "batch",
	 .summary = "Rotate n points stored as (x,y,z) triples (out may equal in) by theta\n"
		    "   about the line through (a,b,c) with unit direction <u,v,w>"},
	{.name = "line_points_soa", .product = "line", .build = BUILD_ROTATION, .form = FORM_GENERAL,
	 .shape = SHAPE_POINT, .batch = BATCH_SOA, .params = LINE, .styles = STYLES_ALL,
	 .check = CHECK_DIRECTION, .section = "section 6", .anchor = "line-point", .group = "batch",
	 .summary = "Rotate in place n points stored as three arrays x, y, z that do not\n"
		    "   overlap by theta about the line through (a,b,c) with direction <u,v,w>"},
	{.name = "line_points_soa_unit", .product = "line", .build = BUILD_ROTATION, .form = FORM_UNIT,
	 .shape = SHAPE_POINT, .batch = BATCH_SOA, .params = LINE, .styles = STYLES_ALL,
	 .check = CHECK_NONE, .section = "section 6", .anchor = "unit-line-point", .group = "batch",
	 .summary = "Rotate in place n points stored as three arrays x, y, z that do not\n"
		    "   overlap by theta about the line through (a,b,c) with unit direction <u,v,w>"},
};

const int fn_count = sizeof fn_catalog / sizeof fn_catalog[0];

const fn_spec_t *fn_by_name(const char *name)
{
	for (int i = 0; i < fn_count; i++)
		if (strcmp(fn_catalog[i].name, name) == 0)
			return &fn_catalog[i];
	return NULL;
}

const fn_spec_t *fn_by_anchor(const char *anchor)
{
	for (int i = 0; i < fn_count; i++)
		if (fn_catalog[i].anchor && strcmp(fn_catalog[i].anchor, anchor) == 0)
			return &fn_catalog[i];
	return NULL;
}

int fn_params(const fn_spec_t *fn, const char *names[FN_MAX_PARAMS])
{
	int n = 0;
	const char *p = fn->params;
	while (*p) {
		size_t len = strcspn(p, " ");
		const param_t *pm = NULL;
		for (size_t i = 0; i < sizeof params / sizeof params[0]; i++)
			if (strlen(params[i].name) == len && strncmp(params[i].name, p, len) == 0)
				pm = &params[i];
		if (!pm || n == FN_MAX_PARAMS)
			fatal("internal: %s: bad parameter list '%s'", fn->name, fn->params);
		names[n++] = pm->name;
		p += len;
		p += strspn(p, " ");
	}
	return n;
}

int fn_is_derivative(const fn_spec_t *fn)
{
	return fn->shape == SHAPE_JACOBIAN || fn->shape == SHAPE_MATRIX_DERIV || fn->derivative;
}

int fn_is_point(const fn_spec_t *fn)
{
	return fn->shape == SHAPE_POINT || fn->shape == SHAPE_JACOBIAN;
}

int fn_fma(style_t style, prec_id prec)
{
	return style == STYLE_FAST && prec_eval(prec, style) == &precs[PREC_DOUBLE];
}

int fn_fast_double_word_part(const fn_spec_t *fn, style_t style, prec_id prec)
{
	return style == STYLE_FAST && fn_is_derivative(fn) && fn->build == BUILD_ROTATION && precs[prec].double_word;
}

int fn_double_word(const fn_spec_t *fn, style_t style, prec_id prec)
{
	const char *names[FN_MAX_PARAMS];
	int n;
	if (style != STYLE_ACCURATE || !precs[prec].double_word)
		return 0;
	if (fn->build == BUILD_ROTATION)
		return 1;
	/* the elementary rotations, their products and the steps T_xz and T_z
	   (and the data file's products of them): each entry a product or a
	   quotient of sines and cosines, or of the direction's components and
	   lengths.
	   Not R_x, R_y, R_z in degrees: their entries are the double-word
	   sind and cosd rounded once already, in every style (and a zero of
	   theirs is +0) */
	if (fn->build != BUILD_ENTRIES || (fn->degrees && !fn->product))
		return 0;
	n = fn_params(fn, names);
	for (int i = 0; i < n; i++)
		if (param_by_name(names[i])->role != ROLE_ANGLE && param_by_name(names[i])->role != ROLE_DIRECTION)
			return 0;
	return n > 0;
}

void fn_outputs(const fn_spec_t *fn, const char *type, char *buf, size_t size)
{
	const char *t = type ? type : "", *sp = type ? " " : "";
	const char *names[FN_MAX_PARAMS];
	switch (fn->shape) {
	case SHAPE_MATRIX4:
		snprintf(buf, size, "%s%sm[4][4]", t, sp);
		break;
	case SHAPE_MATRIX3:
		snprintf(buf, size, "%s%sm[3][3]", t, sp);
		break;
	case SHAPE_POINT:
		snprintf(buf, size, "%s%sp[3]", t, sp);
		break;
	case SHAPE_JACOBIAN:
		snprintf(buf, size, "%s%sp[3], %s%sJ[3][%d]", t, sp, t, sp, fn_params(fn, names));
		break;
	case SHAPE_MATRIX_DERIV: {
		int r = fn->jacobian_of && fn->jacobian_of->shape == SHAPE_MATRIX3 ? 3 : 4;
		snprintf(buf, size, "%s%sm[%d][%d], %s%sD[%d][%d][%d]", t, sp, r, r, t, sp, fn_params(fn, names), r, r);
		break;
	}
	}
}

int fn_has_role(const fn_spec_t *fn, role_t role)
{
	const char *names[FN_MAX_PARAMS];
	int n = fn_params(fn, names);
	for (int i = 0; i < n; i++)
		if (param_by_name(names[i])->role == role)
			return 1;
	return 0;
}

void fn_signature(const fn_spec_t *fn, char *buf)
{
	static const char letter[] = {[ROLE_POINT] = 'X', [ROLE_LINE_POINT] = 'L',
				      [ROLE_SECOND_POINT] = 'Q', [ROLE_DIRECTION] = 'D',
				      [ROLE_ANGLE] = 'A'};
	const char *names[FN_MAX_PARAMS];
	int n = fn_params(fn, names), k;
	k = sprintf(buf, "%s_", fn->batch == BATCH_AOS ? "AOS" : fn->batch == BATCH_SOA ? "SOA"
			    : fn->shape == SHAPE_JACOBIAN ? "J3" : fn->derivative ? "D4"
			    : fn->shape == SHAPE_MATRIX4 ? "M4" : fn->shape == SHAPE_MATRIX3 ? "M3" : "P3");
	for (int i = 0; i < n; i++) {
		const param_t *p = param_by_name(names[i]);
		/* a group of three coordinates is one letter */
		if (p->role != ROLE_ANGLE && i > 0 && param_by_name(names[i - 1])->role == p->role)
			continue;
		buf[k++] = p->role == ROLE_ANGLE && fn->degrees ? 'G' : letter[p->role];
	}
	buf[k] = 0;
}

void fn_print_names(FILE *out, const char *sep)
{
	for (int i = 0; i < fn_count; i++)
		fprintf(out, "%s%s", i ? sep : "", fn_catalog[i].name);
}

void fn_print_names_wrapped(FILE *out, const char *indent, int width)
{
	int col = fprintf(out, "%s", indent);
	for (int i = 0; i < fn_count; i++) {
		int len = (int)strlen(fn_catalog[i].name) + 2;
		if (i && col + len > width) {
			fputs(",\n", out);
			col = fprintf(out, "%s", indent);
		} else if (i) {
			col += fprintf(out, ", ");
		}
		col += fprintf(out, "%s", fn_catalog[i].name);
	}
	fputc('\n', out);
}
