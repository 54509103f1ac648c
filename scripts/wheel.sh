#!/usr/bin/env bash
# The self-contained wheel: dist/armkin-<version>-cp311-cp311-manylinux_2_<glibc>_x86_64.whl.
#   1. a fresh venv (build/wheel-venv, Debian's python3; kept while pyproject.toml and the pins
#      are unchanged, ARMKIN_WHEEL_FRESH=1 makes it anew) holding pyproject.toml's build
#      requirements and the repair tools, every version pinned (requirements.txt,
#      requirements-wheel.txt): the C++ dependencies come from PyPI (cmeel-eigen, cmeel-fmt,
#      cmeel-tinyxml2, nlohmann-json; CLI11 is vendored), no -dev package of the system is read;
#   2. `pip wheel . --no-build-isolation` in it (build-wheel/, ccache as for every build);
#   3. `auditwheel repair`, which copies every library the wheel links into armkin.libs/ except
#      libmujoco, which the mujoco package (mujoco-core) provides through the $ORIGIN rpath: one
#      MuJoCo in the process. Then `auditwheel show` must list libmujoco as the only library
#      outside the wheel.
# Usage: scripts/wheel.sh   (then: pip install dist/armkin-*.whl)
set -euo pipefail
cd "$(dirname "$0")/.."
start=$SECONDS
venv=build/wheel-venv
raw=build/wheel-raw
rm -rf "$raw"
# The venv is made again when pyproject.toml or the pins change (ARMKIN_WHEEL_FRESH=1: always).
want=$(cat pyproject.toml requirements.txt requirements-wheel.txt | sha256sum | cut -d" " -f1)
if [ "${ARMKIN_WHEEL_FRESH:-0}" = 1 ] || [ "$(cat "$venv/.requirements.sha256" 2>/dev/null)" != "$want" ]; then
  rm -rf "$venv"
  /usr/bin/python3 -m venv "$venv"
  mapfile -t requires < <("$venv/bin/python" -c \
    'import tomllib; print("\n".join(tomllib.load(open("pyproject.toml", "rb"))["build-system"]["requires"]))')
  "$venv/bin/pip" install -q --disable-pip-version-check --no-input -c requirements.txt -c requirements-wheel.txt \
    "${requires[@]}" auditwheel patchelf
  echo "$want" > "$venv/.requirements.sha256"
  echo "wheel: build requirements installed in $venv at $((SECONDS - start)) s"
fi

export CCACHE_BASEDIR="$PWD" CXX=c++ CMAKE_GENERATOR="Unix Makefiles" CMAKE_BUILD_PARALLEL_LEVEL="$(nproc)"
if command -v ccache >/dev/null; then export CMAKE_ARGS="-DCMAKE_CXX_COMPILER_LAUNCHER=ccache ${CMAKE_ARGS:-}"; fi
# PATH: the venv's patchelf for auditwheel, and its python for anything scikit-build-core runs.
PATH="$PWD/$venv/bin:$PATH" "$venv/bin/pip" wheel -q --disable-pip-version-check --no-input \
  --no-build-isolation --no-deps -w "$raw" .
echo "wheel: built $(basename "$raw"/armkin-*.whl) at $((SECONDS - start)) s"

# auditwheel finds the linked libraries as the loader would: libtinyxml2 in the cmeel prefix.
prefix_lib=$("$venv/bin/python" -c 'import os, sysconfig; print(os.path.join(sysconfig.get_paths()["platlib"], "cmeel.prefix", "lib"))')
mkdir -p dist
rm -f dist/armkin-*.whl
PATH="$PWD/$venv/bin:$PATH" LD_LIBRARY_PATH="$prefix_lib" \
  "$venv/bin/auditwheel" repair -w dist --exclude 'libmujoco.so.4.2.0' "$raw"/armkin-*.whl
wheel=$(ls dist/armkin-*.whl)
show=$("$venv/bin/auditwheel" show "$wheel")
echo "$show"
# The only library outside the wheel is libmujoco, and the tag that the symbols allow is the
# wheel's own: no symbol too recent for it.
"$venv/bin/python" - "$wheel" "$show" <<'PY'
import json, re, sys
wheel, show = sys.argv[1], sys.argv[2]
tag = re.search(r'platform tag:\s*"([^"]+)"', show)
m = re.search(r"external shared libraries are required by the wheel:\s*(\{.*?\})", show, re.S)
external = set(json.loads(m.group(1))) if m else set()
problems = []
if external - {"libmujoco.so.4.2.0"}:
    problems.append(f"libraries outside the wheel besides libmujoco.so.4.2.0: {sorted(external - {'libmujoco.so.4.2.0'})}")
if not tag or not tag.group(1).startswith("manylinux_2_") or not wheel.endswith(f"-cp311-cp311-{tag.group(1)}.whl"):
    problems.append(f"the wheel's tag is not the one auditwheel show computes ({tag.group(1) if tag else 'none'})")
for p in problems:
    print(f"wheel: {p}", file=sys.stderr)
sys.exit(1 if problems else 0)
PY
echo "wheel: $wheel in $((SECONDS - start)) s"
