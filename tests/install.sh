#!/usr/bin/env bash
# tests/install.sh: icrender installed into a temporary prefix works without its build folder and
# names no path of the build machine (ctest label "install").
#
#   tests/install.sh CMAKE BUILD_DIR SOURCE_DIR
#
# Installs BUILD_DIR into a temporary prefix (cmake --install --strip), renames BUILD_DIR for the
# duration (the rename is undone on every exit, failures and signals included), renders
# SOURCE_DIR/scenes/cornell.json given by absolute paths with the installed binary, checks the
# image (its resolution, through oiiotool) and that --version names the installed module folder,
# then counts the lines of every installed file that hold SOURCE_DIR's or BUILD_DIR's path: 0.
set -euo pipefail
cmake_cmd=$1
build=$(cd "$2" && pwd -P)
src=$(cd "$3" && pwd -P)
moved="$build.install-test-moved"
fail() { echo "install test: FAIL: $*" >&2; exit 1; }

[ -e "$moved" ] && fail "$moved exists (a former run's rename?): move it back to $build first"
tmp=$(mktemp -d)
restore() {
  if [ -d "$moved" ] && [ ! -e "$build" ]; then mv "$moved" "$build"; fi
  rm -rf "$tmp"
}
trap restore EXIT
trap 'exit 130' INT TERM HUP
trap 'echo "install test: FAIL: line $LINENO exited $?" >&2' ERR

"$cmake_cmd" --install "$build" --prefix "$tmp/prefix" --strip >"$tmp/install.log" || { cat "$tmp/install.log" >&2; fail "cmake --install"; }
bin="$tmp/prefix/bin/icrender"
[ -x "$bin" ] || fail "no $bin"
[ -f "$tmp/prefix/lib/icrender/libicrender_oiio.so" ] || fail "no lib/icrender/libicrender_oiio.so"

mv "$build" "$moved"
cd "$tmp"
unset ICRENDER_ASSETS
# Each run below has its own limit, below ctest's TIMEOUT, so that the rename is always undone.
version=$(timeout 20 "$bin" --version) || fail "--version"
echo "$version"
grep -qF "$tmp/prefix/lib/icrender" <<<"$version" || fail "--version does not name $tmp/prefix/lib/icrender"
timeout 90 "$bin" render "$src/scenes/cornell.json" -o "$tmp/out.exr" --width 60 --height 40 --spp 1 --quiet ||
  fail "the installed icrender did not render $src/scenes/cornell.json"
[ -s "$tmp/out.exr" ] || fail "no image $tmp/out.exr"
info=$(timeout 20 oiiotool --info "$tmp/out.exr") || fail "oiiotool cannot read $tmp/out.exr"
grep -q "60 x  *40" <<<"$info" || fail "$tmp/out.exr is not 60x40: $info"

count=0
for path in "$src" "$build"; do
  n=$({ grep -raFc -- "$path" "$tmp/prefix" || true; } | awk -F: '{ s += $NF } END { print s + 0 }')
  [ "$n" -eq 0 ] && continue
  grep -raFl -- "$path" "$tmp/prefix" >&2
  count=$((count + n))
done
files=$(find "$tmp/prefix" -type f | wc -l)
echo "install test: $files installed files, $count lines naming $src or $build"
[ "$count" -eq 0 ] || fail "$count lines of installed files name the source or build folder"
echo "install test: passed"
