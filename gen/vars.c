/* SPDX-License-Identifier: MIT */
/* vars -- the symbols of the derivation: coordinates, the line, the angles */
#include "vars.h"

#include <string.h>

static const struct {
	const char *name, *tex;
} table[NVARS] = {
	[V_x] = {"x", "x"}, [V_y] = {"y", "y"}, [V_z] = {"z", "z"},
	[V_a] = {"a", "a"}, [V_b] = {"b", "b"}, [V_c] = {"c", "c"},
	[V_d] = {"d", "d"}, [V_e] = {"e", "e"}, [V_f] = {"f", "f"},
	[V_u] = {"u", "u"}, [V_v] = {"v", "v"}, [V_w] = {"w", "w"},
	[V_X] = {"X", "X"}, [V_Y] = {"Y", "Y"}, [V_Z] = {"Z", "Z"},
	[V_r] = {"r", "r"},                   /* r = sqrt(u^2 + v^2), defined in the text */
	[V_l] = {"l", "\\ell"},               /* l = sqrt(L) */
	[V_C] = {"C", "\\cos\\theta"}, [V_S] = {"S", "\\sin\\theta"},
	[V_sh] = {"sh", "\\sin\\frac{\\theta}{2}"},
	[V_ch] = {"ch", "\\cos\\frac{\\theta}{2}"},
	[V_Ca] = {"Ca", "\\cos\\alpha"}, [V_Sa] = {"Sa", "\\sin\\alpha"},
	[V_Cb] = {"Cb", "\\cos\\beta"}, [V_Sb] = {"Sb", "\\sin\\beta"},
	[V_Cg] = {"Cg", "\\cos\\gamma"}, [V_Sg] = {"Sg", "\\sin\\gamma"},
	[V_Ct] = {"Ct", "\\cos t"}, [V_St] = {"St", "\\sin t"},
	[V_sigma] = {"sigma", "\\sigma"},
	[V_t] = {"t", "t"},
	[V_tau] = {"tau", "\\tau"},
	[V_kappa] = {"kappa", "\\kappa"},
};

const char *var_name(int var)
{
	return table[var].name;
}

const char *var_tex(int var)
{
	return table[var].tex;
}

int var_lookup(const char *name)
{
	for (int i = 0; i < NVARS; i++)
		if (strcmp(table[i].name, name) == 0)
			return i;
	return -1;
}
