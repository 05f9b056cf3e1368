# SPDX-License-Identifier: MIT
# gappa-goal.awk -- the goal each Gappa script states (the line after
# "->"), one line a script: "FILE LO HI", its interval's ends to 17
# digits, or "FILE open open" if it asks for Gappa's enclosure ("in ?").
# Usage: awk -f build-aux/gappa-number.awk -f build-aux/gappa-goal.awk FILE...
function put(file, line,   lo, hi) {
	if (line !~ / in \[/) {
		print file, "open", "open"
		return
	}
	lo = line; sub(/.* in \[/, "", lo); sub(/,.*/, "", lo)
	hi = line; sub(/.*, /, "", hi); sub(/\].*/, "", hi)
	printf "%s %.17g %.17g\n", file, value(lo), value(hi)
}
FNR == 1 { if (NR > 1 && !got) put(last, ""); got = 0; prev = "" }
prev ~ /^ *->/ && !got { put(FILENAME, $0); got = 1 }
{ prev = $0; last = FILENAME }
END { if (NR > 0 && !got) put(last, "") }
