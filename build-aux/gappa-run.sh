#!/bin/sh
# SPDX-License-Identifier: MIT
# gappa-run.sh -- run Gappa on every script of a directory, as many at a
# time as there are processors; each answer is kept beside its script
# (NAME.g.out).  Fails, naming each script and what Gappa said, if one is
# not proved.  Usage: build-aux/gappa-run.sh DIR
set -u
dir=${1:?usage: build-aux/gappa-run.sh DIR}
command -v gappa >/dev/null 2>&1 || { echo "gappa-run.sh: gappa is not installed (apt-get install gappa)" >&2; exit 1; }
n=$(ls "$dir"/*.g 2>/dev/null | wc -l)
[ "$n" -gt 0 ] || { echo "gappa-run.sh: no scripts in $dir" >&2; exit 1; }
jobs=$(nproc 2>/dev/null || echo 2)
start=$(date +%s)
# each job: gappa SCRIPT > SCRIPT.out; its status in SCRIPT.status
ls "$dir"/*.g | xargs -P "$jobs" -I{} sh -c 'gappa "$1" > "$1.out" 2>&1; echo $? > "$1.status"' sh {}
failed=0
for s in "$dir"/*.g; do
	if [ "$(cat "$s.status" 2>/dev/null)" != 0 ]; then
		echo "$s:1: not proved: $(grep -v '^Warning' "$s.out" | tr '\n' ' ' | cut -c1-300)" >&2
		failed=$((failed + 1))
	fi
done
echo "gappa-run.sh: $((n - failed)) of $n scripts in $dir proved by $(gappa --version 2>&1 | head -n 1), in $(( $(date +%s) - start )) s"
[ "$failed" = 0 ]
