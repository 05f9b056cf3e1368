#!/bin/sh
# SPDX-License-Identifier: MIT
# t-audit -- axisrot-audit is deterministic: a run split into shards and
# merged gives exactly the report of one run, the thread count changes
# nothing, and replaying a reported worst case reproduces its error exactly,
# in a random domain and in the corpus's; its search is deterministic too,
# and the audit measures at least what the search reported at each input.
# Usage: tests/t-audit.sh AUDIT
audit=$1
dir=build/t-audit
mkdir -p "$dir"
pass=0 fail=0
# a corpus of ten rows of docs/worst-inputs.tsv
awk '!/^#/ && ++n > 10 {exit} {print}' docs/worst-inputs.tsv > "$dir/corpus.tsv"
"$audit" --samples 30 --threads 2 --corpus "$dir/corpus.tsv" --markdown "$dir/one.md" || exit 1
"$audit" --samples 30 --threads 1 --corpus "$dir/corpus.tsv" --markdown "$dir/one-thread.md" || exit 1
cmp -s "$dir/one.md" "$dir/one-thread.md" && pass=$((pass + 1)) || { echo "t-audit: FAIL: 1 and 2 threads differ"; fail=$((fail + 1)); }
for i in 0 1 2; do
	"$audit" --samples 30 --corpus "$dir/corpus.tsv" --shard $i/3 --state "$dir/shard$i.state" || exit 1
done
"$audit" merge --markdown "$dir/merged.md" --corpus "$dir/corpus.tsv" "$dir/shard0.state" "$dir/shard1.state" "$dir/shard2.state" || exit 1
if cmp -s "$dir/one.md" "$dir/merged.md"; then pass=$((pass + 1)); else
	echo "t-audit: FAIL: merged shards differ from one run"; diff "$dir/one.md" "$dir/merged.md" | head -5; fail=$((fail + 1)); fi
# the worst normwise case of the accurate double line_matrix in far-line
line=$(awk '/^## `far-line`/{f=1} f && /^\| line_matrix \| accurate \| double/{print; exit}' "$dir/one.md")
want=$(echo "$line" | awk -F'|' '{gsub(/ /, "", $6); print $6}')
replay=$(echo "$line" | sed 's/.*`replay \(.*\)`.*/\1/')
got=$("$audit" replay $replay | awk '$1 == "line_matrix" && $2 == "accurate" && $3 == "double" {print $5}')
[ -n "$want" ] && [ "$got" = "$want" ] && pass=$((pass + 1)) || { echo "t-audit: FAIL: replay $replay gave '$got', the report '$want'"; fail=$((fail + 1)); }
# the same in the corpus's domain: the worst normwise case of the fast double line_matrix
line=$(awk '/^## `searched`/{f=1} f && /^\| line_matrix \| fast \| double/{print; exit}' "$dir/one.md")
want=$(echo "$line" | awk -F'|' '{gsub(/ /, "", $6); print $6}')
replay=$(echo "$line" | sed 's/.*`replay \(.*\)`.*/\1/')
got=$("$audit" replay $replay | awk '$1 == "line_matrix" && $2 == "fast" && $3 == "double" {print $5}')
case $replay in *--corpus*) ;; *) got="(no --corpus in the replay)" ;; esac
[ -n "$want" ] && [ "$got" = "$want" ] && pass=$((pass + 1)) || { echo "t-audit: FAIL: replay $replay gave '$got', the report '$want'"; fail=$((fail + 1)); }
# the search: the same corpus from one thread and two, one row per type and style
"$audit" search --only axis_matrix --starts 3 --steps 40 --threads 1 -o "$dir/search1.tsv" > "$dir/search1.out" || exit 1
"$audit" search --only axis_matrix --starts 3 --steps 40 --threads 2 -o "$dir/search2.tsv" > /dev/null || exit 1
cmp -s "$dir/search1.tsv" "$dir/search2.tsv" && pass=$((pass + 1)) || { echo "t-audit: FAIL: the search's corpus depends on the threads"; fail=$((fail + 1)); }
rows=$(grep -vc '^#' "$dir/search1.tsv")
[ "$rows" = 9 ] && pass=$((pass + 1)) || { echo "t-audit: FAIL: the search wrote $rows rows for axis_matrix, not 9"; fail=$((fail + 1)); }
# the audit at the corpus's inputs measures each at least what the search said it found
"$audit" --samples 1 --domain searched --corpus "$dir/search1.tsv" --markdown "$dir/searched.md" || exit 1
short=$(awk 'NR == FNR {found[$1 " " $2 " " $3] = $4; next}
	/^## `searched`/ {f = 1; next} f && /^\| axis_matrix \|/ {
		split($0, c, "|"); gsub(/ /, "", c[3]); gsub(/^ | $/, "", c[4]); t = c[4]; sub(/ /, "-", t)
		k = "axis_matrix " t " " c[3]; n++; if (!(k in found) || c[6] + 0 < found[k] * 0.995) bad = bad " " k }
	END {print n == 9 ? bad : " rows " n}' "$dir/search1.out" "$dir/searched.md")
[ -z "$short" ] && pass=$((pass + 1)) || { echo "t-audit: FAIL: the audit measured less than the search found:$short"; fail=$((fail + 1)); }
# going on from a corpus: a short search of another seed from search1's
# rows finds at least what it found (to the wider type's few thousandths)
"$audit" search --only axis_matrix --seed 7 --starts 1 --steps 10 --threads 2 --from "$dir/search1.tsv" \
	-o "$dir/search3.tsv" > "$dir/search3.out" || exit 1
less=$(awk 'NR == FNR {old[$1 " " $2 " " $3] = $4; next} {k = $1 " " $2 " " $3; n++; if (!(k in old) || $4 < old[k] * 0.99) bad = bad " " k}
	END {print n == 9 ? bad : " rows " n}' "$dir/search1.out" "$dir/search3.out")
{ [ -z "$less" ] && head -1 "$dir/search3.tsv" | grep -q -- "--from $dir/search1.tsv"; } && pass=$((pass + 1)) \
	|| { echo "t-audit: FAIL: search --from found less than the corpus it went on from:$less"; fail=$((fail + 1)); }
# a corpus that is not one: file:line and a failure
printf 'line_matrix\tdouble\tfast\t1\t2\n' > "$dir/bad.tsv"
msg=$("$audit" --samples 1 --corpus "$dir/bad.tsv" 2>&1 > /dev/null); st=$?
[ $st = 1 ] && case $msg in "$dir/bad.tsv:1: "*) true ;; *) false ;; esac && pass=$((pass + 1)) || { echo "t-audit: FAIL: a bad corpus gave status $st, '$msg'"; fail=$((fail + 1)); }
msg=$("$audit" search --only axis_matrix --starts 1 --steps 1 --from "$dir/bad.tsv" -o "$dir/none.tsv" 2>&1 > /dev/null); st=$?
[ $st = 1 ] && [ ! -e "$dir/none.tsv" ] && case $msg in "$dir/bad.tsv:1: "*) true ;; *) false ;; esac && pass=$((pass + 1)) \
	|| { echo "t-audit: FAIL: search --from a bad corpus gave status $st, '$msg'"; fail=$((fail + 1)); }
"$audit" --frobnicate 2> /dev/null; [ $? = 2 ] && pass=$((pass + 1)) || { echo "t-audit: FAIL: bad option"; fail=$((fail + 1)); }
"$audit" search --steps 2> /dev/null; [ $? = 2 ] && pass=$((pass + 1)) || { echo "t-audit: FAIL: search without a value"; fail=$((fail + 1)); }
"$audit" search --only no_such -o "$dir/none.tsv" 2> /dev/null; [ $? = 2 ] && [ ! -e "$dir/none.tsv" ] && pass=$((pass + 1)) || { echo "t-audit: FAIL: search --only no_such"; fail=$((fail + 1)); }
echo "$pass passed, $fail failed"
[ "$fail" = 0 ]
