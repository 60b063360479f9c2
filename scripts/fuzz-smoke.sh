#!/usr/bin/env bash
# Bounded fuzzing of the readers, run by `scripts/bootstrap test` after the tests.
# Builds the libFuzzer targets (tests/fuzz/) with clang in build-fuzz, runs each for
# FUZZ_SECONDS (default 20) from a fresh copy of its seed corpus (tests/fuzz/corpus/<name>)
# with its dictionary, and fails on any crash, hang (> 10 s for one input), leak, sanitizer
# report or fuzz finding. The input that failed is kept in build-fuzz/fuzz-artifacts/; make
# it a regression test in tests/unit/hardening_*.cpp.
#   FUZZ_SECONDS=60 scripts/fuzz-smoke.sh            longer
#   scripts/fuzz-smoke.sh config                     one target (config, xyz, sweep)
set -euo pipefail
cd "$(dirname "$0")/.."
secs=${FUZZ_SECONDS:-20}
jobs=${FUZZ_BUILD_JOBS:-2}
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=(config xyz sweep)
command -v clang++ >/dev/null || { echo "fuzz-smoke: clang++ not found (apt-get install clang)" >&2; exit 1; }

CC=clang CXX=clang++ cmake -S . -B build-fuzz -DCMAKE_BUILD_TYPE= -DMAGRAINS_FUZZ=ON \
  -DBUILD_TESTING=OFF >/dev/null
cmake --build build-fuzz -j"$jobs" --target "${targets[@]/#/fuzz_}" >/dev/null

work=build-fuzz/fuzz-work art=build-fuzz/fuzz-artifacts logs=build-fuzz/fuzz-logs
mkdir -p "$art" "$logs"
failed=0
for t in "${targets[@]}"; do
  rm -rf "${work:?}/$t" && mkdir -p "$work/$t"
  cp tests/fuzz/corpus/"$t"/* "$work/$t/"
  log=$logs/$t.log
  rc=0
  build-fuzz/tests/fuzz/fuzz_"$t" -max_total_time="$secs" -timeout=10 -rss_limit_mb=2048 -max_len=8192 \
    -seed=1 -dict=tests/fuzz/"$t".dict -artifact_prefix="$art/$t-" -print_final_stats=1 \
    "$work/$t" >"$log" 2>&1 || rc=$?
  execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)
  if [ "$rc" -ne 0 ]; then
    failed=1
    echo "fuzz-smoke: fuzz_$t FAILED (exit $rc) after ${execs:-?} executions; log $log:" >&2
    grep -E "fuzz finding|runtime error|ERROR:|SUMMARY|Test unit written" "$log" | head -8 >&2 || tail -20 "$log" >&2
  else
    echo "fuzz-smoke: fuzz_$t: ${execs:-?} executions in ${secs} s, no crash"
  fi
done
exit "$failed"
