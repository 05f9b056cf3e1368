#!/bin/sh
# SPDX-License-Identifier: MIT
# deps.sh -- make sure the Debian packages the build needs are installed.
# Usage: build-aux/deps.sh PACKAGE...   Installs the missing ones with
# apt-get when run as root (or through sudo); otherwise prints the command
# to run and fails.
missing=
for p in "$@"; do
	dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed' \
		|| missing="$missing $p"
done
[ -z "$missing" ] && exit 0
echo "deps.sh: missing Debian packages:$missing"
if [ "$(id -u)" = 0 ]; then
	sudo=
elif command -v sudo >/dev/null 2>&1 && sudo -n true 2>/dev/null; then
	sudo=sudo
else
	echo "deps.sh: run: sudo apt-get update && sudo apt-get install -y$missing" >&2
	exit 1
fi
# another install (make's parallel jobs: make docs bench) holds the lock:
# wait for it, up to ten minutes
wait_lock="-o DPkg::Lock::Timeout=600"
$sudo apt-get $wait_lock update -qq || exit 1
DEBIAN_FRONTEND=noninteractive $sudo apt-get $wait_lock install -y -qq$missing || exit 1
echo "deps.sh: installed$missing"
