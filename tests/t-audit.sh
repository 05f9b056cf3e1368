#!/bin/sh
# SPDX-License-Identifier: MIT
# t-audit -- axisrot-audit is deterministic: a run split into shards and
# merged gives exactly the report of one run, the thread count changes
# nothing, and replaying a reported worst case reproduces its error exactly.
# Usage: tests/t-audit.sh AUDIT
audit=$1
dir=build/t-audit
mkdir -p "$dir"
pass=0 fail=0
"$audit" --samples 30 --threads 2 --markdown "$dir/one.md" || exit 1
"$audit" --samples 30 --threads 1 --markdown "$dir/one-thread.md" || exit 1
cmp -s "$dir/one.md" "$dir/one-thread.md" && pass=$((pass + 1)) || { echo "t-audit: FAIL: 1 and 2 threads differ"; fail=$((fail + 1)); }
for i in 0 1 2; do
	"$audit" --samples 30 --shard $i/3 --state "$dir/shard$i.state" || exit 1
done
"$audit" merge --markdown "$dir/merged.md" "$dir/shard0.state" "$dir/shard1.state" "$dir/shard2.state" || exit 1
if cmp -s "$dir/one.md" "$dir/merged.md"; then pass=$((pass + 1)); else
	echo "t-audit: FAIL: merged shards differ from one run"; diff "$dir/one.md" "$dir/merged.md" | head -5; fail=$((fail + 1)); fi
# the worst normwise case of the accurate double line_matrix in far-line
line=$(awk '/^## `far-line`/{f=1} f && /^\| line_matrix \| accurate \| double/{print; exit}' "$dir/one.md")
want=$(echo "$line" | awk -F'|' '{gsub(/ /, "", $6); print $6}')
replay=$(echo "$line" | sed 's/.*`replay \(.*\)`.*/\1/')
got=$("$audit" replay $replay | awk '$1 == "line_matrix" && $2 == "accurate" && $3 == "double" {print $5}')
[ -n "$want" ] && [ "$got" = "$want" ] && pass=$((pass + 1)) || { echo "t-audit: FAIL: replay $replay gave '$got', the report '$want'"; fail=$((fail + 1)); }
"$audit" --frobnicate 2> /dev/null; [ $? = 2 ] && pass=$((pass + 1)) || { echo "t-audit: FAIL: bad option"; fail=$((fail + 1)); }
echo "$pass passed, $fail failed"
[ "$fail" = 0 ]
