#!/usr/bin/env bash
# setup.sh: installs what icrender needs (Debian packages, only those missing), configures and
# builds it in build/ (Release). dpkg-dev and file are for the Debian package (cpack -G DEB:
# dpkg-shlibdeps computes its Depends).
#
#   ./setup.sh [--extras] [extra cmake arguments]
#
# --extras also installs the packages of the optional features: ffmpeg (icrender --video) and, for
# the perf/ scripts, python3-matplotlib (perf/figure1 and perf/animation's plots), linux-perf
# (perf/profile) and povray (perf/peers/peers), and chromium with tests/browser's node
# modules (npm ci) for the viewer's browser test. Every other argument goes to cmake, e.g.
# ./setup.sh --extras -DICRENDER_TESTS=OFF.
set -euo pipefail
cd "$(dirname "$0")"

packages=(cmake g++ make pkg-config libtbb-dev libembree-dev libopenimageio-dev openimageio-tools
          libtinyobjloader-dev libtinygltf-dev nlohmann-json3-dev libcli11-dev libgtest-dev libbenchmark-dev libjemalloc-dev
          openmpi-bin libopenmpi-dev dpkg-dev file libcpp-httplib-dev libpng-dev libjpeg-dev libopenexr-dev)
extras=(ffmpeg python3-matplotlib linux-perf povray chromium)
cmake_args=()
for arg in "$@"; do
  if [ "$arg" = "--extras" ]; then
    packages+=("${extras[@]}")
  else
    cmake_args+=("$arg")
  fi
done

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing ${missing[*]}"
  sudo_cmd=""
  [ "$(id -u)" -ne 0 ] && sudo_cmd="sudo"
  $sudo_cmd apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo_cmd apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi

if [[ " ${packages[*]} " == *" chromium "* ]] && [ ! -d tests/browser/node_modules ]; then
  if command -v npm >/dev/null; then (cd tests/browser && npm ci --silent --no-audit --no-fund)
  else echo "setup: no npm: the viewer's browser test will be skipped (install Node.js with npm)"; fi
fi

cmake -S . -B build -DCMAKE_BUILD_TYPE=Release ${cmake_args[@]+"${cmake_args[@]}"} >/dev/null
cmake --build build -j"$(nproc)"
echo "setup: built build/icrender"
