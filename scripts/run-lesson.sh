#!/usr/bin/env bash
# The main job: set up what the armkin tool needs (no test programs, no peers), build the tool, and
# run the lesson's experiments on the embedded SO-101. Options go to `armkin lesson` (--quick,
# --out DIR, ...).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh --tool build
build/bin/armkin lesson "$@"
