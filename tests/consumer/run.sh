#!/usr/bin/env bash
# Installs armkin from BUILD_DIR into a temporary prefix, builds the consumer project against it
# with find_package, and checks that the installed tool finds its installed embedded model and
# that LICENSE and NOTICE are installed.
set -euo pipefail
build=$1 src=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$src/../.." && pwd)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
cmake --install "$build" --prefix "$tmp/prefix" >/dev/null
# The licence and the credits are installed, as they are in the source tree.
for f in LICENSE NOTICE; do
  if ! cmp -s "$root/$f" "$tmp/prefix/share/doc/armkin/$f"; then
    echo "share/doc/armkin/$f is not installed or differs from the source tree's $f"; exit 1
  fi
done
cmake -S "$src" -B "$tmp/build" -DCMAKE_PREFIX_PATH="$tmp/prefix" -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_CXX_FLAGS="${CONSUMER_CXX_FLAGS:-}" -DCMAKE_EXE_LINKER_FLAGS="${CONSUMER_CXX_FLAGS:-}" >/dev/null
cmake --build "$tmp/build" >/dev/null
out=$("$tmp/build/consumer" "$tmp/prefix/share/armkin/models/so101/scene.xml")
echo "$out"
[[ "$out" == "dof 5 tip "* ]]
core=$("$tmp/build/consumer_core")
echo "$core"
# q = 0.3 rad about z: the tip at 0.5 (cos q, sin q, 0), moving along 0.5 (-sin q, cos q, 0).
[[ "$core" == "core dof 1 tip 0.477668 0.147760 0.000000 jacp -0.147760 0.477668 0.000000" ]]
if ldd "$tmp/build/consumer_core" | grep -qi mujoco; then echo "consumer_core loads MuJoCo"; exit 1; fi
# armkin/version.hpp says the version of project() in CMakeLists.txt, the macros and the string alike.
version=$(sed -n 's/^project(armkin VERSION \([0-9.]*\).*/\1/p' "$root/CMakeLists.txt")
out=$("$tmp/build/consumer_core" version)
echo "$out"
[[ "$out" == "armkin $version $version" ]] || { echo "armkin/version.hpp does not say $version"; exit 1; }
# Only public headers are installed (docs/conventions.md, "Installed headers"): no internal ones,
# not the experiments' (nor their library), nothing installed includes them, and no MuJoCo
# include outside armkin/mujoco/.
inc="$tmp/prefix/include/armkin"
for f in trig.hpp kdl.hpp kdl_chain.hpp; do
  if find "$inc" -name "$f" | grep -q .; then echo "internal header $f is installed"; exit 1; fi
done
[ ! -e "$inc/experiments" ] || { echo "include/armkin/experiments is installed"; exit 1; }
if grep -rlE '#include *[<"]armkin/experiments/' "$inc" | grep -q .; then echo "an installed header includes an experiments header"; exit 1; fi
if find "$tmp/prefix/lib" -name 'libarmkin_experiments*' -o -name 'libarmkin_kdl*' | grep -q .; then
  echo "the experiments library is installed"; exit 1
fi
# No absolute source path in anything installed that was compiled (libraries, the tool, the
# module): the embedded models are found relative to the program, files are named relative to
# the project (-ffile-prefix-map).
while IFS= read -r f; do
  if strings -a "$f" | grep -qF "$root/"; then
    echo "${f#"$tmp/prefix/"} holds the source path $root/: $(strings -a "$f" | grep -F "$root/" | head -n 3 | tr '\n' ' ')"
    exit 1
  fi
done < <(find "$tmp/prefix/lib" "$tmp/prefix/bin" -type f \( -name '*.a' -o -name '*.so*' -o -perm -u+x \) ! -name 'libmujoco*')
if grep -l 'mujoco/mujoco.h' "$inc"/*.hpp "$inc"/experiments/*.hpp 2>/dev/null | grep -q .; then
  echo "a core or experiments header includes MuJoCo"; exit 1
fi
# The two umbrellas: armkin/armkin.hpp the core (no bridge header), armkin/mujoco.hpp every
# bridge header.
if grep -qE '#include *[<"]armkin/mujoco' "$inc/armkin.hpp"; then echo "armkin/armkin.hpp includes a MuJoCo bridge header"; exit 1; fi
for f in "$inc"/mujoco/*.hpp; do
  grep -qF "#include \"armkin/mujoco/$(basename "$f")\"" "$inc/mujoco.hpp" || { echo "armkin/mujoco.hpp misses mujoco/$(basename "$f")"; exit 1; }
done
model=$("$tmp/prefix/bin/armkin" fk-diff --poses 10 --json | grep '"model"')
echo "$model"
[[ "$model" == *"$tmp/prefix/share/armkin/models/so101/scene.xml"* ]]
# Installed binaries find their libraries relative to themselves: every rpath entry starts with
# $ORIGIN (none into the build tree or the venv). A pypi build installs its libmujoco in lib/.
bins=("$tmp/prefix/bin/armkin")
while IFS= read -r f; do bins+=("$f"); done < <(find "$tmp/prefix" -name '_armkin*.so')
for f in "${bins[@]}"; do
  paths=$(readelf -d "$f" | sed -n 's/.*(R\(UN\)\{0,1\}PATH).*\[\(.*\)\]/\2/p' | tr ':' '\n')
  echo "rpath of ${f#"$tmp/prefix/"}: $(echo $paths)"
  while IFS= read -r p; do
    [ -z "$p" ] && continue
    [[ "$p" == '$ORIGIN'* ]] || { echo "$f has an rpath entry that is not \$ORIGIN-relative: $p"; exit 1; }
  done <<< "$paths"
done
if readelf -d "$tmp/prefix/bin/armkin" | grep -q 'libmujoco.so.[4-9]'; then
  ls "$tmp/prefix/lib/"libmujoco.so.* >/dev/null || { echo "libmujoco is not installed in lib/"; exit 1; }
  ls "$tmp/prefix/include/mujoco/mujoco.h" >/dev/null || { echo "MuJoCo's headers are not installed"; exit 1; }
fi
echo "install consumer: OK"
