#!/usr/bin/env bash
# The Python package as its users get it, from PyPI alone:
#   1. scripts/wheel.sh, in a mount namespace where Debian's -dev headers of armkin's C++
#      dependencies are hidden (scripts/hide.sh headers): the self-contained wheel in dist/;
#   2. `pip install .` into a fresh venv of Debian's python3 (build/pip-venv), pip's isolated build
#      from pyproject.toml's build requirements: the same prefixes, so ccache gives back the
#      objects of step 1 (the headers are staged in build-wheel/; CMakeLists.txt, cmake/PyPIDeps.cmake).
#      Its licences, rpaths and libmujoco are checked, and `import armkin` and `armkin --help` run;
#   3. the wheel of step 1 into a second fresh venv (build/wheel-test-venv); where Debian's
#      libtinyxml*, libfmt*, liburdfdom*, libconsole_bridge*, liborocos-kdl*, libpng16*, libOSMesa*
#      and libmujoco* are hidden (scripts/hide.sh libs), `import armkin`,
#      `armkin.experiments.lesson(quick=True)` and the `armkin` command run; then the peers join it
#      and the pytest suite runs against the installed wheel.
# scripts/test.sh runs it after the Release pass.
set -euo pipefail
cd "$(dirname "$0")/.."
start=$SECONDS
cpu() { awk '{printf "%.0f", ($14 + $15 + $16 + $17) / 100}' /proc/$$/stat; }  # user+sys of this script's children, s
scripts/hide.sh headers scripts/wheel.sh
echo "pip-test: scripts/wheel.sh took $((SECONDS - start)) s (CPU of the children so far: $(cpu) s)"
wheel=$(ls dist/armkin-*.whl)

# --- 2. pip install . ---
venv=build/pip-venv
rm -rf "$venv"
/usr/bin/python3 -m venv "$venv"
export CCACHE_BASEDIR="$PWD"
export CXX=c++ CMAKE_GENERATOR="Unix Makefiles" CMAKE_BUILD_PARALLEL_LEVEL="$(nproc)"
export CMAKE_ARGS="-DCMAKE_CXX_COMPILER_LAUNCHER=ccache"
# Every package pip fetches (the build requirements in pip's isolated build environment too) at
# the version the requirement files pin.
export PIP_CONSTRAINT="$PWD/requirements.txt $PWD/requirements-wheel.txt" PIP_DISABLE_PIP_VERSION_CHECK=1
t=$SECONDS
# A new configuration for pip's own environment (ccache still has step 1's objects).
rm -rf build-wheel
"$venv/bin/pip" install -q --no-input .
echo "pip-test: pip install . took $((SECONDS - t)) s"
unset CMAKE_ARGS

site=$("$venv/bin/python" -c 'import sysconfig; print(sysconfig.get_paths()["platlib"])')
# The wheel's licences (PEP 639: dist-info/licenses), from the record of what was installed.
record=$(ls "$site"/armkin-*.dist-info/RECORD)
for f in LICENSE NOTICE; do
  grep -q "^armkin-[^/]*\.dist-info/licenses/$f," "$record" || { echo "pip-test: the wheel has no dist-info/licenses/$f"; exit 1; }
done
# One MuJoCo: the extension and the CLI reach the mujoco package's libmujoco through $ORIGIN, and
# libtinyxml2 in the cmeel-tinyxml2 package the same way.
rpath_of() { readelf -d "$1" | sed -n 's/.*(R\(UN\)\{0,1\}PATH).*\[\(.*\)\]/\2/p'; }
for f in "$site"/armkin/_armkin*.so "$site/armkin/bin/armkin"; do
  rpath=$(rpath_of "$f")
  echo "pip-test: rpath of ${f#"$site/"}: $rpath"
  [[ "$rpath" == '$ORIGIN/../mujoco:$ORIGIN/../cmeel.prefix/lib' || "$rpath" == '$ORIGIN/../../mujoco:$ORIGIN/../../cmeel.prefix/lib' ]] ||
    { echo "pip-test: unexpected rpath"; exit 1; }
  lib=$(ldd "$f" | awk '/libmujoco/ {print $3}')
  [ "$(realpath "$lib")" == "$(realpath "$site/mujoco/libmujoco.so."*)" ] || { echo "pip-test: $f loads $lib"; exit 1; }
  lib=$(ldd "$f" | awk '/libtinyxml2/ {print $3}')
  [[ "$(realpath "$lib")" == "$(realpath "$site")"/cmeel.prefix/lib/* ]] || { echo "pip-test: $f loads $lib"; exit 1; }
done
(cd /tmp && "$OLDPWD/$venv/bin/python" -c "import mujoco, armkin")
"$venv/bin/armkin" --help >/dev/null
echo "pip-test: pip install . checked at $((SECONDS - start)) s"

# --- 3. the wheel ---
venv=build/wheel-test-venv
rm -rf "$venv"
/usr/bin/python3 -m venv "$venv"
"$venv/bin/pip" install -q --no-input "$wheel"
site=$("$venv/bin/python" -c 'import sysconfig; print(sysconfig.get_paths()["platlib"])')
for f in "$site"/armkin/_armkin*.so "$site/armkin/bin/armkin"; do
  echo "pip-test: the wheel's ${f#"$site/"} needs: $(readelf -d "$f" | sed -n 's/.*(NEEDED).*\[\(.*\)\]/\1/p' | tr '\n' ' ')"
done
out=$(mktemp -d)
scripts/hide.sh libs bash -c '
  set -euo pipefail
  cd /tmp
  "$1/bin/python" -c "import armkin; print(\"pip-test: import armkin:\", armkin.load().fk([0] * 5)[0])"
  "$1/bin/python" -c "import armkin.experiments as ex; r = ex.lesson(quick=True, out=\"$2/py-lesson\"); print(\"pip-test: lesson(quick=True):\", len(r), \"keys\")"
  "$1/bin/armkin" fk-diff --poses 200 | head -3
  "$1/bin/armkin" lesson --quick --out "$2/lesson" | tail -3' hide "$PWD/$venv" "$out"
rm -rf "$out"
echo "pip-test: the wheel ran with Debian's libraries hidden at $((SECONDS - start)) s"
# The peers, for the tests beside them (the same pins as .venv: requirements-peers.txt, lerobot
# without its dependencies).
export PIP_CONSTRAINT="$PWD/requirements.txt"
"$venv/bin/pip" install -q --no-input -r requirements-peers.txt
"$venv/bin/pip" install -q --no-input --no-deps -r requirements-lerobot.txt
"$venv/bin/pip" install -q --no-input pytest
echo "pip-test: the peers installed at $((SECONDS - start)) s"
ARMKIN_INSTALLED=1 ARMKIN_BINARY="$PWD/$venv/bin/armkin" PYTHONDONTWRITEBYTECODE=1 \
  "$venv/bin/python" -m pytest -q -p no:cacheprovider tests/python
echo "pip-test: OK in $((SECONDS - start)) s (CPU of the children: $(cpu) s)"
