#!/bin/sh
# SPDX-License-Identifier: MIT
# t-gen-output -- axisrot-gen -o: the file is written whole or not at all,
# only when it changes; only regular files are written (devices, FIFOs and
# directories are refused), through a symbolic link, keeping the target's
# mode; a file the user cannot write is refused; the temporary file is
# unique and never left behind; parallel writers all succeed; every
# message names the file given.
# Usage: tests/t-gen-output.sh GENERATOR
gen=$(cd "$(dirname "$1")" && pwd)/$(basename "$1")
data=$(pwd)/gen/murray.txt
dir=build/t-gen-output
rm -rf "$dir"
mkdir -p "$dir"
cd "$dir" || exit 1
pass=0 fail=0
ok() { pass=$((pass + 1)); }
bad() { echo "t-gen-output: FAIL: $*"; fail=$((fail + 1)); }
emit() { "$gen" c --only rx --prefix o_ "$@" "$data"; }
stray() {   # the files here but those named
	for f in $(ls -A); do
		keep=0
		for k in "$@"; do [ "$f" = "$k" ] && keep=1; done
		[ $keep = 0 ] && echo "$f"
	done
}
same() { tail -n +2 "$1" > .a; tail -n +2 "$2" > .b; cmp -s .a .b; r=$?; rm -f .a .b; return $r; }   # but the banner

emit -o want.c && ok || bad "a plain -o"
# unchanged contents: the file is not touched
touch -d '2000-01-01' want.c
emit -o want.c && [ "$(stat -c %Y want.c)" = "$(stat -c %Y -d 2000-01-01 2>/dev/null || date -d 2000-01-01 +%s)" ] && ok || bad "an unchanged file was rewritten"

# the mode is kept
emit -o ro.c --type float && chmod 444 ro.c && emit -o ro.c && [ "$(stat -c %a ro.c)" = 444 ] && same ro.c want.c \
	&& ok || bad "mode 444: $(stat -c %a ro.c)"
chmod 640 ro.c; emit --type float -o ro.c && [ "$(stat -c %a ro.c)" = 640 ] && ok || bad "mode 640 not kept"
# a file the user cannot write (as nobody), in a directory they can: in a
# scratch directory of its own under /tmp, with the generator and the data
# copied there, so that the checkout's own permissions do not matter
if [ "$(id -u)" = 0 ] && command -v runuser > /dev/null; then
	pub=$(mktemp -d /tmp/t-gen-output.XXXXXX) && chmod 755 "$pub" && cp "$gen" "$data" "$pub/" \
		&& chmod 755 "$pub/axisrot-gen" && chmod 644 "$pub/murray.txt"
	mkdir -p "$pub/shared" && chmod 777 "$pub/shared" && cp want.c "$pub/shared/theirs.c" && chmod 444 "$pub/shared/theirs.c"
	runuser -u nobody -- "$pub/axisrot-gen" c --only rx --prefix o_ --type float -o "$pub/shared/theirs.c" "$pub/murray.txt" 2> err
	[ $? != 0 ] && same "$pub/shared/theirs.c" want.c && grep -q 'shared/theirs.c: Permission denied' err \
		&& [ -z "$(ls -A "$pub/shared" | grep -v theirs.c)" ] \
		&& ok || bad "nobody and a mode-444 file: $(cat err)"
	rm -rf "$pub"
fi
# through a symbolic link, which stays one
emit --type float -o real.c && ln -s real.c link.c && emit -o link.c && [ -L link.c ] && same real.c want.c \
	&& ok || bad "a symbolic link was replaced or not written through"
ln -s nowhere.c dangling.c; emit -o dangling.c 2> err; [ $? != 0 ] && grep -q 'dangling.c' err && [ -L dangling.c ] \
	&& ok || bad "a dangling link: $(cat err)"
# not a regular file
mkfifo fifo; timeout 10 "$gen" c --only rx -o fifo "$data" 2> err; rc=$?
[ "$rc" != 0 ] && [ "$rc" != 124 ] && [ -p fifo ] && grep -q "fifo: not a regular file" err && ok || bad "a FIFO: exit $rc, $(cat err)"
mkdir adir; emit -o adir 2> err; [ $? != 0 ] && grep -q "adir: not a regular file" err && [ -z "$(ls -A adir)" ] && ok || bad "a directory: $(cat err)"
emit -o ./ 2> err; [ $? != 0 ] && grep -q "not a regular file" err && ok || bad "-o ./: $(cat err)"
emit -o '' 2> err; [ $? != 0 ] && grep -q "empty" err && ok || bad "-o '': $(cat err)"
if [ -w /dev/full ]; then
	emit -o /dev/full 2> err; [ $? != 0 ] && [ -c /dev/full ] && grep -q "/dev/full: not a regular file" err && ok || bad "/dev/full: $(cat err)"
fi
# a file beside the target with the old temporary name is not touched
echo mine > new.c.tmp; emit -o new.c && [ "$(cat new.c.tmp)" = mine ] && ok || bad "FILE.tmp was clobbered"
# a failure leaves nothing: an unknown function after the output is opened
rm -f new.c; "$gen" c --only nope -o new.c "$data" 2> /dev/null; [ ! -e new.c ] && ok || bad "a failed c left new.c"
# six writers at once: all succeed, the file is whole
rm -f par.c
for k in 1 2 3 4 5 6; do (emit -o par.c || echo "writer $k failed" >> par.err) & done
wait
[ ! -e par.err ] && same par.c want.c && ok || bad "parallel writers: $(cat par.err 2>/dev/null), par.c whole: $(same par.c want.c && echo yes || echo no)"
left=$(stray want.c ro.c real.c link.c dangling.c fifo adir err new.c.tmp new.c par.c)
[ -z "$left" ] && ok || bad "files left behind: $left"
echo "$pass passed, $fail failed"
[ "$fail" = 0 ]
