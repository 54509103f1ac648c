#!/usr/bin/env bash
# Installs what armkin needs from Debian when it is missing, then configures and builds.
# Usage: scripts/setup.sh [BUILD_DIR] [extra cmake args...]   (default build dir: build)
set -euo pipefail
cd "$(dirname "$0")/.."

debs=(build-essential cmake pkg-config libmujoco-dev libeigen3-dev libcli11-dev nlohmann-json3-dev
      libfmt-dev libgtest-dev libgmock-dev libbenchmark-dev liborocos-kdl-dev chromium libxml2-utils
      libtinyxml2-dev liburdfdom-dev python3-dev pybind11-dev python3-numpy python3-pytest
      clang-14 libclang-rt-14-dev)  # clang-14 and its libFuzzer runtime: scripts/fuzz.sh
missing=()
for p in "${debs[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing ${missing[*]}"
  SUDO=""; [ "$(id -u)" -eq 0 ] || SUDO=sudo
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi

build=${1:-build}
shift || true
cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=Release "$@" >/dev/null
cmake --build "$build" -j"$(nproc)"
