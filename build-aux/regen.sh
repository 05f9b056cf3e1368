#!/bin/sh
# regen.sh -- the generated files and the commands that make them.
#   build-aux/regen.sh GENERATOR write   rewrite those whose contents changed
#   build-aux/regen.sh GENERATOR check   regenerate into build/regen and fail
#                                        if a committed file is stale
gen=$1 mode=$2
data=gen/murray.txt published=gen/published.txt
status=0

# path|arguments (without -o)
targets="src/gen-double.c|c --type double $data
src/gen-float.c|c --type float $data
src/gen-long-double.c|c --type long-double $data
docs/derivation.md|derive --format markdown $data $published
docs/derivation.tex|derive --format latex $data $published
docs/derivation-body.tex|derive --format latex-body $data $published"

echo "$targets" | while IFS='|' read -r path args; do
	cmd=${args%% *}
	rest=${args#* }
	case $mode in
	write)
		# the banner records this exact command line
		"$gen" $cmd -o "$path" $rest || exit 1 ;;
	check)
		out=build/regen/$path
		mkdir -p "$(dirname "$out")"
		"$gen" $cmd -o "$out.new" $rest || exit 1
		sed "1s|-o $out.new|-o $path|" "$out.new" > "$out" && rm -f "$out.new"
		if ! cmp -s "$out" "$path"; then
			echo "$path is stale: run 'make regen' and commit it"
			diff -u "$path" "$out" | head -20
			exit 1
		fi ;;
	*)
		echo "usage: build-aux/regen.sh GENERATOR write|check" >&2
		exit 2 ;;
	esac
done || status=1
exit $status
