#!/usr/bin/env bash
# same_output.sh: renders every shipped scene (scenes/*.json) with two icrender binaries at
# 1 thread with --deterministic and compares the images and --cache-out files byte for byte
# (an EXR's capDate attribute, the time it was written, set aside).
#
#   tests/tools/same_output.sh BASE_BIN NEW_BIN [WIDTH HEIGHT] [-- MORE ICRENDER ARGS]
#
# Prints one line per scene: "same", "DIFFERENT (image|cache)" or "skipped" (meshes not found
# or a render that failed with both binaries alike). Exits 1 when any scene differs.
set -uo pipefail
base=$1 new=$2; shift 2
width=150 height=100
if [[ $# -ge 2 && $1 != -- ]]; then width=$1 height=$2; shift 2; fi
[[ ${1:-} == -- ]] && shift
root=$(cd "$(dirname "$0")/../.." && pwd)
assets=${ICRENDER_ASSETS:-$root/../shared/scenes}
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
status=0

# Blanks the value of an EXR's capDate attribute in place.
without_date() {
  python3 - "$1" <<'PY'
import struct, sys
data = bytearray(open(sys.argv[1], "rb").read())
tag = b"capDate\0string\0"
at = data.find(tag)
if at >= 0:
    start = at + len(tag)
    size = struct.unpack_from("<i", data, start)[0]
    data[start + 4:start + 4 + size] = b" " * size
    open(sys.argv[1], "wb").write(data)
PY
}
for scene in "$root"/scenes/*.json; do
  name=$(basename "$scene" .json)
  for which in base new; do
    bin=$base; [[ $which == new ]] && bin=$new
    "$bin" render "$scene" --assets "$assets" -o "$out/$name-$which.exr" --width "$width" --height "$height" \
      --threads 1 --deterministic --quiet --cache-out "$out/$name-$which.cache" "$@" >"$out/$name-$which.log" 2>&1
    echo $? >"$out/$name-$which.rc"
  done
  if [[ $(cat "$out/$name-base.rc") != 0 || $(cat "$out/$name-new.rc") != 0 ]]; then
    if cmp -s "$out/$name-base.log" "$out/$name-new.log" && cmp -s "$out/$name-base.rc" "$out/$name-new.rc"; then
      echo "$name: skipped ($(head -c 120 "$out/$name-base.log"))"
    else
      echo "$name: DIFFERENT (exit $(cat "$out/$name-base.rc") vs $(cat "$out/$name-new.rc"))"; status=1
    fi
    continue
  fi
  what=""
  for which in base new; do without_date "$out/$name-$which.exr"; done
  cmp -s "$out/$name-base.exr" "$out/$name-new.exr" || what+=" image"
  if [[ -e "$out/$name-base.cache" || -e "$out/$name-new.cache" ]]; then
    cmp -s "$out/$name-base.cache" "$out/$name-new.cache" || what+=" cache"
  fi
  if [[ -z $what ]]; then echo "$name: same (image$([[ -e $out/$name-base.cache ]] && echo ", cache"))"
  else echo "$name: DIFFERENT ($what )"; status=1; fi
done
exit $status
