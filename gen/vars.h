/* SPDX-License-Identifier: MIT */
/* vars -- the symbols of the derivation: coordinates, the line, the angles */
#ifndef AXISROT_GEN_VARS_H
#define AXISROT_GEN_VARS_H

/* The order is the lexicographic order of monomials, and so the order in
   which terms are printed. */
enum var {
	V_x, V_y, V_z,          /* the point rotated */
	V_a, V_b, V_c,          /* P1, a point on the line */
	V_d, V_e, V_f,          /* P2, a second point on the line */
	V_u, V_v, V_w,          /* the direction <u,v,w> */
	V_X, V_Y, V_Z,          /* the point relative to P1: x - a, y - b, z - c */
	V_r,                    /* sqrt(u^2 + v^2) */
	V_l,                    /* sqrt(L), L = u^2 + v^2 + w^2 */
	V_C, V_S,               /* cos theta, sin theta */
	V_sh, V_ch,             /* sin(theta/2), cos(theta/2) */
	V_Ca, V_Sa,             /* cos alpha, sin alpha */
	V_Cb, V_Sb,             /* cos beta, sin beta */
	V_Cg, V_Sg,             /* cos gamma, sin gamma */
	V_Ct, V_St,             /* cos t, sin t: the parameter of R_x, R_y, R_z */
	V_sigma,                /* a power of two that scales <u,v,w> */
	V_t,                    /* a parameter along the line: P1 + t <u,v,w> */
	V_tau,                  /* a second power of two that scales <u,v,w> */
	V_kappa,                /* a power of two that scales tiny positions up */
	NVARS
};

/* Name in the data file and in text output; -1 if none matches. */
const char *var_name(int var);
/* LaTeX spelling, for the derivation documents. */
const char *var_tex(int var);
int var_lookup(const char *name);

#endif
