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
start=$(date +%s)
stage() { echo "test.sh: $(( $(date +%s) - start )) s: $*"; }
stage "release build"
scripts/build.sh
stage "release tests"
(cd build && ctest --output-on-failure -j "$jobs")

stage "documentation"
scripts/doc.sh

stage "proofs"
proofs/check.sh

stage "sanitizer build"
# -g1: line tables only, what the sanitizers' stack traces print; full
# debug information makes the CGAL translation units slower to build.
cmake -S . -B build-asan -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DHEXCMAP_SANITIZE=ON \
      -DHEXCMAP_BUILD_BENCH=OFF -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1" > /dev/null
cmake --build build-asan -j "$jobs"
stage "sanitizer tests"
# The sanitizers look for memory and undefined-behaviour errors, not for
# counterexamples: 25 RapidCheck cases per property there (100 in stage 1).
(cd build-asan && ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1 \
   RC_PARAMS="${RC_PARAMS:-max_success=25}" ctest --output-on-failure -j "$jobs" -E "Li2012|ViewPage")
# (ViewPage: the page's JavaScript in Chromium; the C++ of `hexcmap view` runs
# under the sanitizers in test_view_cli.)

stage "fuzzing"
fuzz/run.sh "${HEXCMAP_FUZZ_SECONDS:-30}"
stage "all stages passed"
