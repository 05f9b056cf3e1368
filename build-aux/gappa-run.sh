#!/bin/sh
# SPDX-License-Identifier: MIT
# gappa-run.sh -- run Gappa on every script of a directory, as many at a
# time as there are processors; each answer is kept beside its script
# (NAME.g.out), with its time (NAME.g.ms).  Fails, naming each script and
# what Gappa said, if one is not proved.
# Usage: build-aux/gappa-run.sh DIR
#
# Gappa's search depends on the order in which it meets its terms, and so
# on where they lie in memory: the same script, in another process (the
# addresses differ from run to run), directory or machine, can fail where
# it passed, and its enclosure can differ by 16%.  So a script that states
# its bound and is not proved is run once more, then with its goal left
# open ("in ?", NAME.open.g), under Gappa's default settings and three
# other thresholds for new results (-Echange-threshold): it is proved by
# the first run that proves it or whose enclosure lies within the bound
# stated.  Each enclosure Gappa proves is as much a theorem as a stated
# goal.
#
# A script where Gappa says a hint is not an identity ("not trivially
# equal") is not proved, whatever else Gappa says.
#
# Scripts that differ only in their comments and in the bound their goal
# states (the same code of another function, type or face: rx's and ry's,
# a batch's in AoS and in SoA) are one theorem and its weakenings: Gappa
# is run on the one that states the smallest bound, and its proof proves
# the others, whose bounds contain it (NAME.g.same names it).  If it is not
# proved, each of the others is run on its own.
set -u
here=$(cd "$(dirname "$0")" && pwd)
settings="-Echange-threshold=0.01 -Echange-threshold=0.02 -Echange-threshold=0.005 -Echange-threshold=0.001"

# gappa-run.sh --one SCRIPT...: each script, stated (twice: a new process
# lays its terms out anew) then opened; its status (0 proved) in
# SCRIPT.status, what Gappa said if not in SCRIPT.said.  Each costs a
# process or two besides Gappa's own: there are thousands.
if [ "${1:-}" = --one ]; then
	shift
	t=$(date +%s%N)
	for s; do
		gappa "$s" > "$s.out" 2>&1 || gappa "$s" > "$s.out" 2>&1
		st=$?
		if [ "$st" != 0 ] && grep -q 'are not trivially equal' "$s.out"; then
			# a hint that is not an identity proves nothing (the
			# whole run's answers are searched for it at the end too)
			grep -A 1 'are not trivially equal' "$s.out" | tr '\n' ' ' | cut -c1-300 > "$s.said"
		elif [ "$st" != 0 ]; then
			# the goal: the line after "->"; stated if it is "EXPR in [LO, HI]"
			goal=$(awk 'prev ~ /^ *->/ { print; exit } { prev = $0 }' "$s")
			case $goal in
			*' in ['*)
				open=${s%.g}.open.g
				awk 'prev ~ /^ *->/ { sub(/ in \[.*\]/, " in ?") } { print; prev = $0 }' "$s" > "$open"
				for setting in $settings; do
					gappa "$setting" "$open" > "$open.out" 2>&1
					if awk -v goal="$goal" -f "$here/gappa-number.awk" -f "$here/gappa-within.awk" "$open.out"; then
						st=0
						echo "$setting" > "$s.opened"
						break
					fi
				done
				[ "$st" = 0 ] || echo "stated: $(grep -v '^Warning' "$s.out" | tr '\n' ' ' | cut -c1-200); open (the last of four settings): $(grep -v '^Warning' "$open.out" | tr '\n' ' ' | cut -c1-200)" > "$s.said"
				;;
			*)
				grep -v '^Warning' "$s.out" | tr '\n' ' ' | cut -c1-300 > "$s.said"
				;;
			esac
		fi
		echo "$st" > "$s.status"
		now=$(date +%s%N)
		echo $(( (now - t) / 1000000 )) > "$s.ms"
		t=$now
	done
	exit 0
fi

dir=${1:?usage: build-aux/gappa-run.sh DIR}
command -v gappa >/dev/null 2>&1 || { echo "gappa-run.sh: gappa is not installed (apt-get install gappa)" >&2; exit 1; }
rm -f "$dir"/*.open.g "$dir"/*.open.g.out "$dir"/*.g.out "$dir"/*.g.status "$dir"/*.g.ms "$dir"/*.g.said \
	"$dir"/*.g.opened "$dir"/*.g.same "$dir/.keys" "$dir/.goals" "$dir/.first"
n=$(ls "$dir"/*.g 2>/dev/null | wc -l)
[ "$n" -gt 0 ] || { echo "gappa-run.sh: no scripts in $dir" >&2; exit 1; }
jobs=$(nproc 2>/dev/null || echo 2)
start=$(date +%s)

# $dir/.first: each script and the one whose proof proves it: the one of
# its class that states the smallest bound, where that bound lies within
# its own by more than the awk's rounding of Gappa's numbers; else itself
# (each script's text but its comments and goal, in .norm, checksummed)
rm -rf "$dir/.norm" && mkdir "$dir/.norm"
awk -v norm="$dir/.norm" 'FNR == 1 { if (out) close(out); out = FILENAME; sub(/.*\//, "", out); out = norm "/" out
		printf "" > out; prev = "" }
	prev ~ /^ *->/ { prev = $0; next } !/^#/ { print > out } { prev = $0 }' "$dir"/*.g
(cd "$dir/.norm" && cksum *.g) | awk -v dir="$dir" '{ print dir "/" $3, $1 "-" $2 }' > "$dir/.keys"
rm -rf "$dir/.norm"
awk -f "$here/gappa-number.awk" -f "$here/gappa-goal.awk" "$dir"/*.g > "$dir/.goals"
awk 'NR == FNR { lo[$1] = $2; hi[$1] = $3; next } { print $2, hi[$1], lo[$1], $1 }' "$dir/.goals" "$dir/.keys" \
	| sort -k1,1 -k2,2g -k4,4 | awk '
	{
		if ($1 != key) { key = $1; rhi = $2; rlo = $3; rep = $4 }
		slack = 2 ^ -40
		if ($4 == rep || ($2 == rhi && $3 == rlo) \
		    || ($2 != "open" && rhi != "open" && $2 - rhi > (rhi < 0 ? -rhi : rhi) * slack \
			&& rlo - $3 > (rlo < 0 ? -rlo : rlo) * slack))
			print $4, rep
		else
			print $4, $4
	}' | sort > "$dir/.first"

# four scripts a process: its start costs as much as a light script
awk '$1 == $2 { print $1 }' "$dir/.first" | xargs -P "$jobs" -n 4 sh "$here/gappa-run.sh" --one
# the others: proved by their class's proof, or, if it failed, on their own
awk '$1 != $2' "$dir/.first" | while read -r s rep; do
	st=1
	[ ! -f "$rep.status" ] || read -r st < "$rep.status"
	if [ "$st" = 0 ]; then
		cp "$rep.out" "$s.out"
		echo 0 > "$s.status"
		echo "$rep" > "$s.same"
		[ ! -f "$rep.opened" ] || cp "$rep.opened" "$s.opened"
	else
		echo "$s"
	fi
done | xargs -r -P "$jobs" -n 1 sh "$here/gappa-run.sh" --one

# a script where Gappa says a hint is not an identity is not proved,
# whatever its status said, nor is any whose proof was its
grep -l 'are not trivially equal' "$dir"/*.g.out 2> /dev/null | while read -r out; do
	s=${out%.out}
	echo 1 > "$s.status"
	grep -A 1 'are not trivially equal' "$out" | tr '\n' ' ' | cut -c1-300 > "$s.said"
done
failed=0
for s in "$dir"/*.g; do
	case $s in *.open.g) continue ;; esac
	st=1
	[ ! -f "$s.status" ] || read -r st < "$s.status"
	[ "$st" = 0 ] && continue
	said=
	[ ! -f "$s.said" ] || read -r said < "$s.said"
	echo "$s:1: not proved: $said" >&2
	failed=$((failed + 1))
done
runs=$(ls "$dir"/*.g.ms | wc -l)
opened=$(ls "$dir"/*.g.opened 2>/dev/null | wc -l)
note=
[ "$opened" = 0 ] || note=", $opened of them with the goal left open, Gappa's enclosure within the bound stated"
slowest=$(awk '{ f = FILENAME; sub(/\.ms$/, "", f); print $1, f }' "$dir"/*.g.ms | sort -n | tail -n 1)
echo "gappa-run.sh: the slowest script: ${slowest#* }, $(( ${slowest%% *} / 1000 )) s"
echo "gappa-run.sh: $((n - failed)) of $n scripts in $dir proved by $(gappa --version 2>&1 | head -n 1) (Gappa run on $runs$note), in $(( $(date +%s) - start )) s"
[ "$failed" = 0 ]
