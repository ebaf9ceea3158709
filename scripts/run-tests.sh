#!/usr/bin/env bash
# Installs dependencies, builds sculptkit (Release, warnings as errors) and runs the whole test
# suite with ctest; then builds the tests again under AddressSanitizer + UBSan and runs them.
# Usage: scripts/run-tests.sh            (everything; what CI runs)
#        SK_SKIP_SANITIZERS=1 SK_SKIP_FUZZ=1 scripts/run-tests.sh   (quick local run)
set -euo pipefail
cd "$(dirname "$0")/.."
jobs=$(nproc)
# ccache keys on paths relative to the checkout, so every clone on a machine shares one cache.
export CCACHE_BASEDIR="$PWD"

bash scripts/install-deps.sh
bash scripts/install-test-tools.sh  # the glTF-Validator the glTF write tests run

echo "== Release build"
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release -DSK_WERROR=ON
cmake --build build -j "$jobs"
echo "== Tests (Release)"
ctest --test-dir build --output-on-failure -j "$jobs" --timeout 900

if [ "${SK_SKIP_SANITIZERS:-0}" != "1" ]; then
  echo "== AddressSanitizer + UBSan build"
  # -O1 -g1: sanitizer builds of Eigen-heavy code compile several times faster than at -O2 -g.
  cmake -S . -B build-asan -G Ninja -DCMAKE_BUILD_TYPE=None -DCMAKE_CXX_FLAGS="-O1 -g1" -DSK_WERROR=ON \
        -DSK_SANITIZE=ON -DSK_BUILD_BENCH=OFF -DSK_BUILD_GUI=OFF
  cmake --build build-asan -j "$jobs"
  echo "== Tests (ASan + UBSan)"
  ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
    ctest --test-dir build-asan --output-on-failure -j "$jobs" --timeout 1800 -L unit
fi

if [ "${SK_SKIP_FUZZ:-0}" != "1" ] && [ -x scripts/run-fuzzers.sh ]; then
  echo "== Fuzzing (bounded smoke run)"
  bash scripts/run-fuzzers.sh "${SK_FUZZ_SECONDS:-60}"
fi
