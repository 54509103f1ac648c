#!/usr/bin/env bash
# The main job: set up, build, and run the lesson's experiments on the embedded SO-101.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh build
bin=build/bin/armkin
if "$bin" lesson --help >/dev/null 2>&1; then
  "$bin" lesson "$@"
else
  "$bin" fk-diff --per-body
  echo
  "$bin" break --all-pairs
fi
