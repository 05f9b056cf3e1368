#!/bin/sh
# SPDX-License-Identifier: MIT
# regen.sh -- the generated files and the commands that make them.
#   build-aux/regen.sh GENERATOR write   rewrite those whose contents changed
#   build-aux/regen.sh GENERATOR check   regenerate into build/regen and fail
#                                        if a committed file is stale
gen=$1 mode=$2
data=gen/murray.txt published=gen/published.txt
status=0

# path|arguments (without -o).  tests/golden/ holds the exact output of a
# few callers' option sets: check fails when the generator changes them.
targets="src/axisrot.h|header --bounds docs/bounds.tsv --certified docs/gappa.tsv src/axisrot.h.in
tests/catalog.h|catalog --format c
docs/functions.md|catalog --format markdown
src/gen-double.c|c --library --type double --bounds docs/bounds.tsv --certified docs/gappa.tsv $data
src/gen-float.c|c --library --type float --bounds docs/bounds.tsv --certified docs/gappa.tsv $data
src/gen-long-double.c|c --library --type long-double --bounds docs/bounds.tsv --certified docs/gappa.tsv $data
docs/derivation.md|derive --format markdown $data $published
docs/derivation.tex|derive --format latex $data $published
docs/derivation-body.tex|derive --format latex-body $data $published
tests/golden/opengl.h|c --header-only --type float --layout column-major --prefix gl_rot_ $data
tests/golden/directx.h|c --header-only --type float --vectors row --prefix dx_ --only line_matrix,axis_matrix $data
tests/golden/sim-cuda.h|c --header-only --type float --prefix sim_ --only line_matrix_unit,line_point_unit --qualifier '__host__ __device__' $data
tests/golden/fma-unit.c|c --type long-double --form unit --fma --prefix md_ $data
docs/bounds.md|bounds --table docs/bounds.tsv --certified docs/gappa.tsv --format markdown $data"

case $mode in
write|check) ;;
*) echo "usage: build-aux/regen.sh GENERATOR write|check" >&2; exit 2 ;;
esac

# All or nothing: every file is generated into build/regen first; only if
# all of them succeed are the changed ones compared (check) or copied into
# place (write), so a failed proof leaves src/ and docs/ as they were.
echo "$targets" | while IFS='|' read -r path args; do
	cmd=${args%% *}
	rest=${args#* }
	eval "set -- $rest"   # honour quotes in the arguments
	out=build/regen/$path
	mkdir -p "$(dirname "$out")"
	rm -f "$out.new"
	"$gen" $cmd -o "$out.new" "$@" || { echo "regen: $path: axisrot-gen failed; nothing written" >&2; exit 1; }
	# the banner records the command as it writes the committed file
	sed "1s|-o $out.new|-o $path|" "$out.new" > "$out" && rm -f "$out.new"
done || exit 1

echo "$targets" | while IFS='|' read -r path args; do
	out=build/regen/$path
	cmp -s "$out" "$path" && continue
	case $mode in
	write)
		mkdir -p "$(dirname "$path")"
		cp "$out" "$path" ;;
	check)
		echo "$path is stale: run 'make regen' and commit it"
		diff -u "$path" "$out" | head -20
		exit 1 ;;
	esac
done || status=1
exit $status
