#!/usr/bin/env bash
# Regenerates the path-traced references that the image tests compare against.
# Usage: tests/make_references.sh [BUILD_DIR]   (default: build). Takes a few minutes on 2 cores.
# References are converged renders of exactly the transport the cache approximates
# (--gi path, one bounce): their own noise (RMSE ~0.001 at 1024 spp) is far below the tests'
# tolerances.
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
bin=${1:-$here/build}/icrender
out=$here/data/references
mkdir -p "$out"
threads=$(nproc)
"$bin" render "$here/scenes/cornell.json" -o "$out/cornell-path.exr" --gi path --spp 1024 --seed 7 \
  --threads "$threads" --quiet
"$bin" render "$here/tests/data/cornell-original-small.json" -o "$out/cornell-original-small-path.exr" \
  --gi path --spp 4096 --seed 7 --threads "$threads" --quiet
# Mirrors, glass and glossy lobes (the same transport, camera_path.h): test_irradiance_cache.
"$bin" render "$here/tests/data/cornell-glossy-small.json" -o "$out/cornell-glossy-small-path.exr" \
  --gi path --spp 4096 --seed 7 --threads "$threads" --quiet
"$bin" render "$here/tests/data/cornell-sphere-small.json" -o "$out/cornell-sphere-small-path.exr" \
  --gi path --spp 4096 --seed 7 --threads "$threads" --quiet
echo "references written to $out"
