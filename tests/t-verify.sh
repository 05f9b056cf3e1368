#!/bin/sh
# SPDX-License-Identifier: MIT
# t-verify -- a wrong sign anywhere in the article's step matrices or in the
# published formulas makes `axisrot-gen verify` fail and show a remainder.
# Each entry of each matrix of gen/murray.txt, and one sign of each
# published formula, is flipped in turn in a copy.
# Usage: tests/t-verify.sh GENERATOR DATA PUBLISHED
gen=$1 data=$2 published=$3
tmp=${TMPDIR:-/tmp}/t-verify.$$
mkdir -p "$tmp" || exit 1
trap 'rm -rf "$tmp"' EXIT
pass=0 fail=0

expect_failure() {   # what, data, published
	if "$gen" verify "$2" "$3" > "$tmp/out" 2>&1; then
		echo "t-verify: FAIL: verify passed with $1"
		fail=$((fail + 1))
	elif ! grep -q -e 'remainder' -e 'is not the identity' "$tmp/out"; then
		echo "t-verify: FAIL: verify failed without a remainder for $1"
		fail=$((fail + 1))
	else
		pass=$((pass + 1))
	fi
}

"$gen" verify "$data" "$published" > "$tmp/out" 2>&1 || { echo "t-verify: verify fails on the originals"; exit 1; }

# every non-zero entry of every step matrix, negated
entries=$(awk '/^matrix /{m=1; next} /^end/{m=0} m && NF == 4 {for (k = 1; k <= 4; k++) if ($k != "0") print NR ":" k}' "$data")
for e in $entries; do
	line=${e%%:*} field=${e#*:}
	awk -v L="$line" -v F="$field" 'NR == L { $F = (substr($F, 1, 1) == "-") ? substr($F, 2) : "-" $F } { print }' \
		"$data" > "$tmp/murray.txt"
	expect_failure "$data:$line entry $field negated" "$tmp/murray.txt" "$published"
done

# one sign of every published formula: the first " + " becomes " - " (or the reverse)
for line in $(grep -n '^[a-z-]* [0-9,]* = ' "$published" | cut -d: -f1); do
	awk -v L="$line" 'NR == L { if (!sub(/ \+ /, " - ")) sub(/ - /, " + ") } { print }' "$published" > "$tmp/published.txt"
	expect_failure "$published:$line with one sign flipped" "$data" "$tmp/published.txt"
done

echo "t-verify: every sign flip fails verify with its remainder shown"
echo "$pass passed, $fail failed"
[ "$fail" = 0 ]
