#!/usr/bin/env bash
# setup.sh: installs what icrender needs (Debian packages, only those missing), configures and
# builds it in build/ (Release). Usage: ./setup.sh [extra cmake arguments]
set -euo pipefail
cd "$(dirname "$0")"

packages=(cmake g++ make pkg-config libtbb-dev libembree-dev libopenimageio-dev openimageio-tools
          libtinyobjloader-dev nlohmann-json3-dev libcli11-dev libgtest-dev libbenchmark-dev)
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

cmake -S . -B build -DCMAKE_BUILD_TYPE=Release "$@" >/dev/null
cmake --build build -j"$(nproc)"
echo "setup: built build/icrender"
