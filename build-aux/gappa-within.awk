# SPDX-License-Identifier: MIT
# gappa-within.awk -- whether Gappa's enclosure lies within a stated one.
# The argument is Gappa's answer to a script whose goal asks for its own
# enclosure ("in ?"); -v goal='EXPR in [LO, HI]' is the goal the script
# stated before it was opened.  Exits 0 if the enclosure found is within
# [LO, HI] (by a margin that covers the awk's own rounding of m * 2^e),
# 1 if not or if Gappa found none.  Usage:
#   awk -v goal='EXPR in [LO, HI]' -f build-aux/gappa-number.awk -f build-aux/gappa-within.awk FILE.out
# the two ends of "... in [LO {...}, HI {...}]" or "... in [LO, HI]"
function ends(s, out,   a, b) {
	sub(/.* in \[/, "", s)
	a = s; sub(/[ ,].*/, "", a)
	b = s; sub(/^[^,]*(\{[^}]*\})?[^,]*, /, "", b); sub(/[ \]].*/, "", b)
	out[1] = value(a); out[2] = value(b)
}
BEGIN { slack = 2 ^ -40; ends(goal, want) }
/ in \[/ && prev ~ /^Results:/ { ends($0, got); seen = 1 }
{ prev = $0 }
END {
	if (!seen)
		exit 1
	exit !(got[1] - abs(got[1]) * slack >= want[1] && got[2] + abs(got[2]) * slack <= want[2])
}
