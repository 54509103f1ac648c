#!/usr/bin/env bash
# Builds the libFuzzer targets of tests/fuzz with clang-14 (ASan + UBSan) in build-fuzz/ and runs
# each for SECONDS (default 60) from its seed corpus. New inputs go to a scratch directory, so the
# corpus in git stays as it is; a crash leaves its input as build-fuzz/crash-* and fails the run.
#   scripts/fuzz.sh            # 60 s per target
#   scripts/fuzz.sh 3600       # an hour per target
#   scripts/fuzz.sh 600 model  # one target (numbers, direction, model, urdf, csv, files)
# The seed is fixed (ARMKIN_FUZZ_SEED, default 1), so a CI run explores the same inputs first and a
# finding repeats; ARMKIN_FUZZ_SEED=0 lets libFuzzer pick one.
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-60}
only=${2:-}
launcher=()
command -v ccache >/dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
cmake -S . -B build-fuzz -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++-14 -DARMKIN_FUZZ=ON \
  -DARMKIN_BUILD_TESTS=OFF -DARMKIN_BUILD_BENCH=OFF -DARMKIN_WITH_KDL=OFF "${launcher[@]}" >/dev/null
cmake --build build-fuzz -j"$(nproc)" --target numbers_fuzz direction_fuzz model_fuzz urdf_fuzz csv_fuzz files_fuzz
export ASAN_OPTIONS=halt_on_error=1:detect_leaks=1:abort_on_error=1
export UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1
root=$(pwd)
for target in numbers direction model urdf csv files; do
  [[ -n "$only" && "$only" != "$target" ]] && continue
  scratch=$(mktemp -d)
  log="$root/build-fuzz/$target.log"
  dict=()
  [[ -f tests/fuzz/$target.dict ]] && dict=(-dict="$root/tests/fuzz/$target.dict")
  echo "== fuzzing $target for $seconds s"
  # -timeout: an input that takes 10 s is a hang; -rss_limit_mb: runaway memory is a failure.
  set +e
  (cd build-fuzz && "./tests/fuzz/${target}_fuzz" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 \
     -print_final_stats=1 -seed="${ARMKIN_FUZZ_SEED:-1}" "${dict[@]}" "$scratch" "$root/tests/fuzz/corpus/$target") >"$log" 2>&1
  status=$?
  set -e
  rm -rf "$scratch"
  grep -E "^(#[0-9]+ +DONE|stat::number_of_executed_units|SUMMARY|[a-z]+_fuzz:)|ERROR|[Cc]rash|Test unit written" "$log" || true
  if [[ $status -ne 0 ]]; then
    echo "fuzz target $target failed (exit $status): see $log; the input is in build-fuzz/" >&2
    exit 1
  fi
done
