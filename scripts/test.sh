#!/usr/bin/env bash
# The whole test suite, twice: a Release build against the default MuJoCo (PyPI's, in .venv), then
# a Debug build with AddressSanitizer and UBSan that halts on the first error, against Debian's
# MuJoCo 2.2.2: two MuJoCo versions for the price of the two builds.
set -euo pipefail
cd "$(dirname "$0")/.."
jobs=$(nproc)
# setup.sh installs every tool the suite uses (chromium among them) and ../shared is beside the
# checkout, so here a missing one is a failure, not a skip (tests/require.hpp, tests/python/conftest.py).
export ARMKIN_REQUIRE_ALL=1
scripts/setup.sh build
# The Python suite (python_pytest) runs once, on the package as pip installs it: pip-test.sh.
(cd build && ctest --output-on-failure -j"$jobs" -E '^python_pytest$')
# The Python package from PyPI alone: the self-contained wheel (scripts/wheel.sh, Debian's headers
# hidden), `pip install .` in a fresh venv, and the suite against the wheel with Debian's
# libraries hidden where it first runs (scripts/pip-test.sh).
scripts/pip-test.sh
# The benchmarks are timings: the sanitized pass builds the suite without them.
scripts/setup.sh build-asan -DCMAKE_BUILD_TYPE=Debug -DARMKIN_SANITIZE=ON -DARMKIN_MUJOCO=system -DARMKIN_BUILD_BENCH=OFF
(cd build-asan && ASAN_OPTIONS=halt_on_error=1:detect_leaks=1 UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1 \
   ctest --output-on-failure -j"$jobs")
# The six fuzz targets (tests/fuzz), 45 s each, built with clang in build-fuzz/.
scripts/fuzz.sh "${ARMKIN_FUZZ_SECONDS:-45}"
