# SPDX-License-Identifier: MIT
# gappa-table.awk -- the bounds Gappa certified, from its answers: each
# argument is the output of `gappa NAME-TYPE-STYLE-ENTRY[-FACE].g` for a
# script whose goal asks for Gappa's own enclosure ("in ?").  Prints, per
# function, type and style, the largest enclosure over its outputs and
# faces, in ulps of the scale, rounded up to 3 digits: the bound that the
# scripts of make prove-bounds then state.  The files after an argument
# stated=1 are the answers to scripts that stated a bound: Gappa proves
# less with the bound stated than it finds without, at times, and where it
# failed, what it did prove ("best: [lo, hi]", to 6 digits, so taken 1e-5
# larger) is taken instead.  Usage:
#   awk -f build-aux/gappa-table.awk -v banner='COMMAND' FILE.out... [stated=1 FILE.out...]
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
function round_up(x,   k, p) {
	x *= 1 + 2 ^ -40        # the awk's own rounding of m * 2^e, and more
	k = int(log(x) / log(10)); if (10 ^ k > x) k--
	p = 10 ^ (k - 2)
	return int(x / p) == x / p ? x : (int(x / p) + 1) * p
}
FNR == 1 {
	file = FILENAME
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
	if (!stated) {
		scripts[key]++
		found[file] = 0
		files[++nfiles] = file
	}
}
stated && /BND\(.*\), best: \[/ {
	line = $0
	sub(/.*best: \[/, "", line); sub(/\].*/, "", line)
	split(line, ends, ",")
	u = abs(ends[1] + 0); if (abs(ends[2] + 0) > u) u = abs(ends[2] + 0)
	u *= 1 + 1e-5
	u /= 2 ^ (1 - bits)
	if (u > worst[key]) { worst[key] = u; at[key] = entry }
}
!stated && / in \[/ && prev ~ /^Results:/ {
	line = $0
	sub(/.* in \[/, "", line)
	split(line, ends, ",")
	a = ends[1]; sub(/ .*/, "", a)
	b = line; sub(/^[^,]*,[^,]*, /, "", b); sub(/ .*/, "", b); sub(/\]$/, "", b)
	u = abs(value(a)); if (abs(value(b)) > u) u = abs(value(b))
	u /= 2 ^ (1 - bits)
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
	printf "# Written by `%s`; the bounds Gappa certifies, normwise in ulps of the scale (docs/bounds.md, \"Gappa certificates\").\n", banner
	print "# function\ttype\tstyle\tcertified\tworst\tscripts"
	for (k = 1; k <= keys; k++)
		printf "%s\t%.4g\t%s\t%d\n", order[k], round_up(worst[order[k]]), at[order[k]], scripts[order[k]]
}
