# SPDX-License-Identifier: MIT
# gappa-table.awk -- the bounds Gappa certified, from its answers: each
# argument is the output of `gappa NAME-TYPE-STYLE-ENTRY[-FACE].g` for a
# script whose goal asks for Gappa's own enclosure ("in ?").  Prints, per
# function, type and style, the largest enclosure over its outputs and
# faces, in ulps of the scale, made larger by the margin (-v margin=M, 20%
# unless told) and rounded up to 3 digits: the bound that the scripts of
# make prove-bounds then state.  The margin is there because Gappa's
# search meets its terms in an order that depends on where they lie in
# memory, so that the same script, run from another directory or machine,
# finds an enclosure up to 16% apart (line_point, long double,
# fast style: 2.94e-17 in one directory, 3.41e-17 in another).  A script
# whose goal is the error before the output's last rounding (its marker
# line "# goal: before the last rounding", beside the answer as NAME.g)
# counts it as gen/bound.c does: b ulps before it, b + max(1/2, min(b, 1))
# after, b with the margin.  Usage:
#   awk -f build-aux/gappa-number.awk -f build-aux/gappa-table.awk -v banner='COMMAND' [-v margin=M] FILE.out...
function round_up(x,   k, p) {
	x *= 1 + 2 ^ -40        # the awk's own rounding of m * 2^e, and more
	k = int(log(x) / log(10)); if (10 ^ k > x) k--
	p = 10 ^ (k - 2)
	return int(x / p) == x / p ? x : (int(x / p) + 1) * p
}
BEGIN {
	if (margin == "")
		margin = 0.2
}
# after b ulps of the scale, the last rounding (bound_last_rounding)
function with_last(b, bits) {
	return b + (b < 2 ^ (bits - 1) ? (b < 0.5 ? 0.5 : b > 1 ? 1 : b) : b)
}
FNR == 1 {
	file = FILENAME
	script = file; sub(/\.out$/, "", script)
	apart = 0
	while ((getline line < script) > 0)
		if (line ~ /^# goal: before the last rounding/)
			apart = 1
	close(script)
	name = file; sub(/.*\//, "", name); sub(/\.g\.out$/, "", name)
	n = split(name, part, "-")
	i = 1
	fn = part[i++]
	type = part[i++]
	if (type == "long") type = type "-" part[i++]
	style = part[i++]
	entry = part[i++]
	bits = type == "float" ? 24 : type == "double" ? 53 : 64
	key = fn "\t" type "\t" style
	if (!(key in worst)) { order[++keys] = key; worst[key] = -1 }
	scripts[key]++
	found[file] = 0
	files[++nfiles] = file
}
/ in \[/ && prev ~ /^Results:/ {
	line = $0
	sub(/.* in \[/, "", line)
	split(line, ends, ",")
	a = ends[1]; sub(/ .*/, "", a)
	b = line; sub(/^[^,]*,[^,]*, /, "", b); sub(/ .*/, "", b); sub(/\]$/, "", b)
	u = abs(value(a)); if (abs(value(b)) > u) u = abs(value(b))
	u = u / 2 ^ (1 - bits) * (1 + margin)
	if (apart)
		u = with_last(u, bits)
	if (u > worst[key]) { worst[key] = u; at[key] = entry }
	found[file] = 1
}
{ prev = $0 }
END {
	bad = 0
	for (k = 1; k <= nfiles; k++)
		if (!found[files[k]]) {
			printf "%s: Gappa found no enclosure (its last line: see the file)\n", files[k] > "/dev/stderr"
			bad = 1
		}
	if (bad) exit 1
	printf "# Written by `%s`; the bounds Gappa certifies, normwise in ulps of the scale: %g%% over what it found (docs/bounds.md, \"Gappa certificates\").\n", banner, 100 * margin
	print "# function\ttype\tstyle\tcertified\tworst\tscripts"
	for (k = 1; k <= keys; k++)
		printf "%s\t%.4g\t%s\t%d\n", order[k], round_up(worst[order[k]]), at[order[k]], scripts[order[k]]
}
