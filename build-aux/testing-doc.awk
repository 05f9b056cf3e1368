# SPDX-License-Identifier: MIT
# testing-doc.awk -- the tables of docs/testing.md from the suites'
# "measure|..." lines: one row per function and metric, one column per
# precision and style, "max / bound" in each cell.
BEGIN {
	FS = "|"
	n = 0
	keys[++n] = "double|accurate"; keys[++n] = "float|accurate"; keys[++n] = "long double|accurate"
	keys[++n] = "double|paper"; keys[++n] = "float|paper"; keys[++n] = "long double|paper"
}
$1 == "measure" {
	suite = FILENAME
	sub(/.*\//, "", suite)
	sub(/\.measure$/, "", suite)
	row = $4 " | " $5
	if (!(suite SUBSEP row in seen)) {
		seen[suite SUBSEP row] = 1
		rows[suite, ++nrows[suite]] = row
		if (!(suite in suiteseen)) { suiteseen[suite] = 1; suites[++nsuites] = suite }
	}
	style = $3 == "exact" ? "accurate" : $3
	if ($5 == "comp")
		cell[suite, row, $2 "|" style] = $6 " (99.9%: " $7 ") / " $8
	else
		cell[suite, row, $2 "|" style] = $6 " / " $8
}
END {
	for (s = 1; s <= nsuites; s++) {
		su = suites[s]
		printf "\n### %s\n\n", su
		print "| function | metric | double | float | long double | double, paper | float, paper | long double, paper |"
		print "|---|---|---|---|---|---|---|---|"
		for (r = 1; r <= nrows[su]; r++) {
			row = rows[su, r]
			line = "| " row
			for (k = 1; k <= 6; k++) {
				v = cell[su, row, keys[k]]
				line = line " | " (v == "" ? "" : v)
			}
			print line " |"
		}
	}
}
