#!/usr/bin/env bash
# Installs what armkin needs, then configures and builds.
#   1. Debian packages that are missing (apt-get);
#   2. the project's Python environment .venv (Debian's python3, 3.11), from requirements.txt,
#      every version pinned; remade when requirements.txt changes. Its mujoco package carries the
#      MuJoCo C library and headers that the default build links (ARMKIN_MUJOCO=pypi); then the
#      peers armkin is measured and tested beside, from requirements-peers.txt (pinned) and
#      lerobot from requirements-lerobot.txt, without its dependencies (no torch);
#   3. CMake into BUILD_DIR, with ccache.
# Usage: scripts/setup.sh [--tool] [BUILD_DIR] [extra cmake args...]   (default build dir: build)
# --tool: only what the armkin tool needs to build and run (scripts/run-lesson.sh): no packages of
# the tests, no peers, and only the armkin target is built. The configuration is the full one, so
# a later full set-up of the same BUILD_DIR builds the rest.
# -DARMKIN_MUJOCO=system builds against Debian's libmujoco-dev (2.2.2) instead.
set -euo pipefail
cd "$(dirname "$0")/.."
tool=0
if [ "${1:-}" = "--tool" ]; then tool=1; shift; fi

# What the build and the tool need; the configure also finds the test libraries (small), so that
# --tool and the full set-up share one configuration.
# (CLI11 is vendored: third_party/CLI11.)
debs=(build-essential cmake pkg-config ccache libeigen3-dev nlohmann-json3-dev libfmt-dev
      libgtest-dev libgmock-dev libbenchmark-dev liborocos-kdl-dev libtinyxml2-dev liburdfdom-dev
      libosmesa6 zlib1g-dev libpng-dev python3 python3-dev python3-venv)
# What only the tests use: Debian's MuJoCo 2.2.2 (the sanitized pass), chromium (the report test),
# xmllint (the SVG checks), clang-14 and its libFuzzer runtime (scripts/fuzz.sh).
[ $tool -eq 1 ] || debs+=(libmujoco-dev chromium libxml2-utils clang-14 libclang-rt-14-dev)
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
# every machine of this kind builds the same module. The peers go in on top (not with --tool),
# each layer remade when its requirements change.
python=/usr/bin/python3
"$python" -c 'import sys; sys.exit(sys.version_info < (3, 11))' ||
  { echo "setup: $python is older than 3.11 (the mujoco package needs 3.11 or later)" >&2; exit 1; }
pip=(.venv/bin/pip install -q --disable-pip-version-check --no-input)
want=$(sha256sum < requirements.txt | cut -d' ' -f1)
if [ ! -x .venv/bin/python ] || [ "$(cat .venv/.requirements.sha256 2>/dev/null)" != "$want" ]; then
  echo "setup: making .venv from requirements.txt"
  rm -rf .venv
  "$python" -m venv .venv
  "${pip[@]}" -r requirements.txt
  echo "$want" > .venv/.requirements.sha256
fi
want_peers=$(cat requirements.txt requirements-peers.txt requirements-lerobot.txt | sha256sum | cut -d' ' -f1)
if [ $tool -eq 0 ] && [ "$(cat .venv/.peers.sha256 2>/dev/null)" != "$want_peers" ]; then
  echo "setup: installing the peers into .venv from requirements-peers.txt, requirements-lerobot.txt"
  "${pip[@]}" -c requirements.txt -r requirements-peers.txt
  "${pip[@]}" --no-deps -r requirements-lerobot.txt
  echo "$want_peers" > .venv/.peers.sha256
fi

build=${1:-build}
shift || true
export CCACHE_BASEDIR="$PWD"  # cache hits across build directories and clones
cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_COMPILER_LAUNCHER=ccache \
  -DPython_EXECUTABLE="$PWD/.venv/bin/python" "$@" >/dev/null
targets=()
[ $tool -eq 0 ] || targets=(--target armkin)
cmake --build "$build" -j"$(nproc)" "${targets[@]}"
