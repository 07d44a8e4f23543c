#!/usr/bin/env bash
# The whole test suite, as CI runs it:
#  1. Release build: unit tests, RapidCheck properties, CLI end-to-end tests,
#     the self-checking examples (ctest);
#  2. the API documentation (scripts/doc.sh: Doxygen, any warning an error);
#  3. the Coq proofs (proofs/check.sh);
#  4. an AddressSanitizer + UBSan build running the same ctest suite (25
#     RapidCheck cases per property instead of 100);
#  5. the libFuzzer targets of the readers for a short time (clang).
# HEXCMAP_DATASETS, when set, adds the tests on the published meshes.
set -euo pipefail
cd "$(dirname "$0")/.."
jobs=$(nproc 2>/dev/null || echo 2)
scripts/build.sh
(cd build && ctest --output-on-failure -j "$jobs")

scripts/doc.sh

proofs/check.sh

cmake -S . -B build-asan -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DHEXCMAP_SANITIZE=ON \
      -DHEXCMAP_BUILD_BENCH=OFF -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g" > /dev/null
cmake --build build-asan -j "$jobs"
# The sanitizers look for memory and undefined-behaviour errors, not for
# counterexamples: 25 RapidCheck cases per property there (100 in stage 1).
(cd build-asan && ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1 \
   RC_PARAMS="${RC_PARAMS:-max_success=25}" ctest --output-on-failure -j "$jobs" -E "Li2012|ViewPage")
# (ViewPage: the page's JavaScript in Chromium; the C++ of `hexcmap view` runs
# under the sanitizers in test_view_cli.)

fuzz/run.sh "${HEXCMAP_FUZZ_SECONDS:-30}"
echo "test.sh: all stages passed"
