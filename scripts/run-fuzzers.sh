#!/usr/bin/env bash
# Builds the libFuzzer harnesses (clang, ASan + UBSan + coverage) in build-fuzz/ and runs each for
# a bounded time on a copy of its seed corpus (tests/fuzz/corpus/<harness>/). Fails when any
# harness finds a crash, a sanitizer report, a leak, a timeout or an out-of-memory input; the
# reproducer is left in build-fuzz/fuzz-artifacts/. Prints executions per second and total
# executions per harness.
# Usage: scripts/run-fuzzers.sh [SECONDS_PER_HARNESS]   (default 60)
#        SK_FUZZ_HARNESSES="fuzz_obj" scripts/run-fuzzers.sh 3600   (one harness, one hour)
set -euo pipefail
cd "$(dirname "$0")/.."
seconds="${1:-60}"
harnesses="${SK_FUZZ_HARNESSES:-fuzz_selection fuzz_obj fuzz_gltf}"
build=build-fuzz

generator=()
if command -v ninja >/dev/null; then generator=(-G Ninja); fi
cmake -S . -B "$build" "${generator[@]}" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
      -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ \
      -DSK_BUILD_FUZZERS=ON -DSK_BUILD_GUI=OFF -DSK_BUILD_BENCH=OFF -DSK_WERROR=ON >/dev/null
# shellcheck disable=SC2086
cmake --build "$build" -j "$(nproc)" --target $harnesses

max_len_for() {
  case "$1" in
    fuzz_selection) echo 4096 ;;
    *) echo 65536 ;;
  esac
}

artifacts="$build/fuzz-artifacts"
mkdir -p "$artifacts"
summary=()
failed=0
for harness in $harnesses; do
  seeds="tests/fuzz/corpus/$harness"
  work="$build/fuzz-corpus/$harness"   # grows across runs; the seeds in the repo stay as they are
  mkdir -p "$work"
  extra=()
  if [ -f "tests/fuzz/$harness.dict" ]; then extra+=(-dict="tests/fuzz/$harness.dict"); fi
  log="$build/fuzz-$harness.log"
  echo "== $harness: ${seconds}s"
  set +e
  ASAN_OPTIONS="detect_leaks=1:abort_on_error=1:allocator_may_return_null=0" \
  UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1" \
    "$build/bin/$harness" -max_total_time="$seconds" -max_len="$(max_len_for "$harness")" \
      -rss_limit_mb=2048 -malloc_limit_mb=1024 -timeout=10 -print_final_stats=1 \
      -artifact_prefix="$artifacts/$harness-" "${extra[@]}" "$work" "$seeds" >"$log" 2>&1 &
  pid=$!
  wait "$pid"
  status=$?
  rm -rf "/dev/shm/sculptkit-fuzz-$pid"   # the harness's scratch folder (fuzz_support.cpp)
  set -e
  executions=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)
  rate=$(sed -n 's/^stat::average_exec_per_sec: *//p' "$log" | tail -1)
  corpus=$(find "$work" -type f | wc -l)
  line=$(printf '%-16s %10s execs/s %14s executions  %6s corpus files' \
         "$harness" "${rate:-?}" "${executions:-?}" "$corpus")
  if [ "$status" -ne 0 ]; then
    failed=1
    line="$line  FAILED (exit $status, see $log)"
    grep -E 'ERROR|SUMMARY|invariant|Test unit written' "$log" | head -20 || true
  fi
  summary+=("$line")
done

echo "== Fuzzing summary (${seconds}s per harness)"
printf '%s\n' "${summary[@]}"
exit "$failed"
