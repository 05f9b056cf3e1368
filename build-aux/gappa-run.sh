#!/bin/sh
# SPDX-License-Identifier: MIT
# gappa-run.sh -- run Gappa on every script of a directory, as many at a
# time as there are processors; each answer is kept beside its script
# (NAME.g.out).  Fails, naming each script and what Gappa said, if one is
# not proved.  Usage: build-aux/gappa-run.sh DIR
#
# A script that states its bound and is not proved is run again with its
# goal left open ("in ?", NAME.open.g), under Gappa's default settings and
# then three other thresholds for new results (-Echange-threshold): it is
# proved by the first run whose enclosure lies within the bound stated.
# Gappa's search depends on the order in which it meets its terms, and so
# on where they lie in memory: the same script, from another directory or
# machine, can fail where it passed, and its enclosure can differ by 16%.
# Each enclosure Gappa proves is as much a theorem as a stated goal.
set -u
dir=${1:?usage: build-aux/gappa-run.sh DIR}
here=$(dirname "$0")
command -v gappa >/dev/null 2>&1 || { echo "gappa-run.sh: gappa is not installed (apt-get install gappa)" >&2; exit 1; }
rm -f "$dir"/*.open.g
n=$(ls "$dir"/*.g 2>/dev/null | wc -l)
[ "$n" -gt 0 ] || { echo "gappa-run.sh: no scripts in $dir" >&2; exit 1; }
jobs=$(nproc 2>/dev/null || echo 2)
start=$(date +%s)
# each job: gappa SCRIPT > SCRIPT.out; its status in SCRIPT.status
ls "$dir"/*.g | xargs -P "$jobs" -I{} sh -c 'gappa "$1" > "$1.out" 2>&1; echo $? > "$1.status"' sh {}
failed=0
opened=0
for s in "$dir"/*.g; do
	[ "$(cat "$s.status" 2>/dev/null)" = 0 ] && continue
	# the goal: the line after "->"; stated if it is "EXPR in [LO, HI]"
	goal=$(awk 'prev ~ /^ *->/ { print; exit } { prev = $0 }' "$s")
	case $goal in
	*' in ['*)
		open=${s%.g}.open.g
		awk 'prev ~ /^ *->/ { sub(/ in \[.*\]/, " in ?") } { print; prev = $0 }' "$s" > "$open"
		within=0
		for setting in -Echange-threshold=0.01 -Echange-threshold=0.02 -Echange-threshold=0.005 -Echange-threshold=0.001; do
			gappa "$setting" "$open" > "$open.out" 2>&1
			if awk -v goal="$goal" -f "$here/gappa-number.awk" -f "$here/gappa-within.awk" "$open.out"; then
				within=1
				break
			fi
		done
		if [ "$within" = 1 ]; then
			opened=$((opened + 1))
			continue
		fi
		said="stated: $(grep -v '^Warning' "$s.out" | tr '\n' ' ' | cut -c1-200); open (the last of four settings): $(grep -v '^Warning' "$open.out" | tr '\n' ' ' | cut -c1-200)"
		;;
	*)
		said=$(grep -v '^Warning' "$s.out" | tr '\n' ' ' | cut -c1-300)
		;;
	esac
	echo "$s:1: not proved: $said" >&2
	failed=$((failed + 1))
done
note=
[ "$opened" = 0 ] || note=" ($opened of them with the goal left open, Gappa's enclosure within the bound stated)"
echo "gappa-run.sh: $((n - failed)) of $n scripts in $dir proved by $(gappa --version 2>&1 | head -n 1)$note, in $(( $(date +%s) - start )) s"
[ "$failed" = 0 ]
