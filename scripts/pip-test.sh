#!/usr/bin/env bash
# The Python package as a Python user installs it: `pip install .` into a fresh venv of Debian's
# python3 (build/pip-venv), then the checks and the pytest suite against the installed package
# (not build/python). scripts/test.sh runs it after the Release pass, whose objects ccache gives
# back to pip's build (build-wheel/, at build/'s depth, with the same compiler name and generator).
set -euo pipefail
cd "$(dirname "$0")/.."
start=$SECONDS
venv=build/pip-venv
rm -rf "$venv"
/usr/bin/python3 -m venv "$venv"
export CCACHE_BASEDIR="$PWD"
export CXX=c++ CMAKE_GENERATOR="Unix Makefiles" CMAKE_BUILD_PARALLEL_LEVEL="$(nproc)"
export CMAKE_ARGS="-DCMAKE_CXX_COMPILER_LAUNCHER=ccache"
# Every package pip fetches (the build requirements in pip's isolated build environment too) at
# the version requirements.txt pins.
export PIP_CONSTRAINT="$PWD/requirements.txt" PIP_DISABLE_PIP_VERSION_CHECK=1
"$venv/bin/pip" install -q --no-input .
"$venv/bin/pip" install -q --no-input pytest
echo "pip-test: pip install . took $((SECONDS - start)) s"

site=$("$venv/bin/python" -c 'import sysconfig; print(sysconfig.get_paths()["platlib"])')
# The wheel's licences (PEP 639: dist-info/licenses), from the record of what was installed.
record=$(ls "$site"/armkin-*.dist-info/RECORD)
for f in LICENSE NOTICE; do
  grep -q "^armkin-[^/]*\.dist-info/licenses/$f," "$record" || { echo "pip-test: the wheel has no dist-info/licenses/$f"; exit 1; }
done
# One MuJoCo: the extension and the CLI reach the mujoco package's libmujoco through $ORIGIN.
for f in "$site"/armkin/_armkin*.so "$site/armkin/bin/armkin"; do
  rpath=$(readelf -d "$f" | sed -n 's/.*(R\(UN\)\{0,1\}PATH).*\[\(.*\)\]/\2/p')
  echo "pip-test: rpath of ${f#"$site/"}: $rpath"
  [[ "$rpath" == '$ORIGIN/../mujoco' || "$rpath" == '$ORIGIN/../../mujoco' ]] || { echo "pip-test: unexpected rpath"; exit 1; }
  lib=$(ldd "$f" | awk '/libmujoco/ {print $3}')
  [ "$(realpath "$lib")" == "$(realpath "$site/mujoco/libmujoco.so."*)" ] || { echo "pip-test: $f loads $lib"; exit 1; }
done
(cd /tmp && "$OLDPWD/$venv/bin/python" -c "import mujoco, armkin")
"$venv/bin/armkin" --help >/dev/null
# armkin installed and imported without the peers; now the peers, for the tests beside them
# (the same pins as .venv: requirements-peers.txt, lerobot without its dependencies).
"$venv/bin/pip" install -q --no-input -r requirements-peers.txt
"$venv/bin/pip" install -q --no-input --no-deps -r requirements-lerobot.txt
echo "pip-test: the peers installed at $((SECONDS - start)) s"
ARMKIN_INSTALLED=1 ARMKIN_BINARY="$PWD/$venv/bin/armkin" PYTHONDONTWRITEBYTECODE=1 \
  "$venv/bin/python" -m pytest -q -p no:cacheprovider tests/python
echo "pip-test: OK in $((SECONDS - start)) s"
