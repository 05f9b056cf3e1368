# SPDX-License-Identifier: MIT
# gappa-number.awk -- Gappa's numbers, for the awk scripts that read its
# answers (gappa-table.awk, gappa-within.awk; given first with -f):
# value("585762864984780847b-115") = 585762864984780847 * 2^-115, the
# awk's double nearest; a decimal as it is.
function value(s,   m, e, k) {
	sub(/^[[(]/, "", s)
	k = index(s, "b")
	if (k == 0)
		return s + 0
	m = substr(s, 1, k - 1) + 0
	e = substr(s, k + 1) + 0
	return m * 2 ^ e
}
function abs(x) { return x < 0 ? -x : x }
