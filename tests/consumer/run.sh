#!/usr/bin/env bash
# Installs armkin from BUILD_DIR into a temporary prefix, builds the consumer project against it
# with find_package, and checks that the installed tool finds its installed embedded model.
set -euo pipefail
build=$1 src=$(cd "$(dirname "$0")" && pwd)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
cmake --install "$build" --prefix "$tmp/prefix" >/dev/null
cmake -S "$src" -B "$tmp/build" -DCMAKE_PREFIX_PATH="$tmp/prefix" -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_CXX_FLAGS="${CONSUMER_CXX_FLAGS:-}" -DCMAKE_EXE_LINKER_FLAGS="${CONSUMER_CXX_FLAGS:-}" >/dev/null
cmake --build "$tmp/build" >/dev/null
out=$("$tmp/build/consumer" "$tmp/prefix/share/armkin/models/so101/scene.xml")
echo "$out"
[[ "$out" == "dof 5 tip "* ]]
model=$("$tmp/prefix/bin/armkin" fk-diff --poses 10 --json | grep '"model"')
echo "$model"
[[ "$model" == *"$tmp/prefix/share/armkin/models/so101/scene.xml"* ]]
echo "install consumer: OK"
