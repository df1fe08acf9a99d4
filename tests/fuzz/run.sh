#!/usr/bin/env bash
# Runs each libFuzzer target for SECONDS (default 60; the glTF reader GLTF_SECONDS, default 30)
# from its seed corpus, then replays every kept regression input. New inputs go to a scratch
# folder, never into the repository.
# Usage: tests/fuzz/run.sh BUILD_DIR [SECONDS [GLTF_SECONDS]]     Longer runs: SECONDS=3600 or more.
set -euo pipefail
build=$1
seconds=${2:-60}
gltf_seconds=${3:-30}
here=$(cd "$(dirname "$0")" && pwd)
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
for target in scene_file obj cache_file gltf; do
  bin=$build/tests/fuzz/fuzz_$target
  mkdir -p "$scratch/$target"
  time_s=$seconds
  [ "$target" = gltf ] && time_s=$gltf_seconds
  echo "fuzz: $target for ${time_s}s"
  "$bin" -max_total_time="$time_s" -timeout=10 -rss_limit_mb=4096 -print_final_stats=1 \
    -artifact_prefix="$scratch/$target-" "$scratch/$target" "$here/corpus/$target" 2>&1 | tail -n 4
  if ls "$here/regressions/$target"-* >/dev/null 2>&1; then
    "$bin" -runs=0 "$here/regressions/$target"-*
  fi
done
echo "fuzz: no crashes"
