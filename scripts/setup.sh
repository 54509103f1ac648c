#!/usr/bin/env bash
# Installs what armkin needs, then configures and builds.
#   1. Debian packages that are missing (apt-get);
#   2. the project's Python environment .venv (Debian's python3, 3.11), from requirements.txt,
#      every version pinned; remade when requirements.txt changes. Its mujoco package carries the
#      MuJoCo C library and headers that the default build links (ARMKIN_MUJOCO=pypi); then the
#      peers armkin is measured and tested beside, from requirements-peers.txt (pinned) and
#      lerobot from requirements-lerobot.txt, without its dependencies (no torch);
#   3. CMake into BUILD_DIR, with ccache.
# Usage: scripts/setup.sh [BUILD_DIR] [extra cmake args...]   (default build dir: build)
# -DARMKIN_MUJOCO=system builds against Debian's libmujoco-dev (2.2.2) instead.
set -euo pipefail
cd "$(dirname "$0")/.."

debs=(build-essential cmake pkg-config ccache libmujoco-dev libeigen3-dev libcli11-dev nlohmann-json3-dev
      libfmt-dev libgtest-dev libgmock-dev libbenchmark-dev liborocos-kdl-dev chromium libxml2-utils
      libtinyxml2-dev liburdfdom-dev libosmesa6-dev libpng-dev python3 python3-dev python3-venv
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

# The Python environment: Debian's interpreter (not whatever python3 comes first on PATH), so that
# every machine of this kind builds the same module.
python=/usr/bin/python3
"$python" -c 'import sys; sys.exit(sys.version_info < (3, 11))' ||
  { echo "setup: $python is older than 3.11 (the mujoco package needs 3.11 or later)" >&2; exit 1; }
want=$(cat requirements.txt requirements-peers.txt requirements-lerobot.txt | sha256sum | cut -d' ' -f1)
if [ ! -x .venv/bin/python ] || [ "$(cat .venv/.requirements.sha256 2>/dev/null)" != "$want" ]; then
  echo "setup: making .venv from requirements.txt, requirements-peers.txt, requirements-lerobot.txt"
  rm -rf .venv
  "$python" -m venv .venv
  .venv/bin/pip install -q --disable-pip-version-check --no-input -r requirements.txt
  .venv/bin/pip install -q --disable-pip-version-check --no-input -c requirements.txt -r requirements-peers.txt
  .venv/bin/pip install -q --disable-pip-version-check --no-input --no-deps -r requirements-lerobot.txt
  echo "$want" > .venv/.requirements.sha256
fi

build=${1:-build}
shift || true
export CCACHE_BASEDIR="$PWD"  # cache hits across build directories and clones
cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_COMPILER_LAUNCHER=ccache \
  -DPython_EXECUTABLE="$PWD/.venv/bin/python" "$@" >/dev/null
cmake --build "$build" -j"$(nproc)"
