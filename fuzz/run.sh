#!/usr/bin/env bash
# Builds the reader fuzzers with clang into build-fuzz/ and runs each one.
# Usage: fuzz/run.sh [SECONDS]      (default 60 seconds per fuzzer)
# Findings go to build-fuzz/artifacts-<format>/; the seed corpus in
# fuzz/corpus/<format> is read, never written (new inputs go to
# build-fuzz/corpus-<format>/).  Exits non-zero if a fuzzer found a bug.
set -euo pipefail
seconds="${1:-60}"
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="$root/build-fuzz"

cmake -S "$root/fuzz" -B "$build" -DCMAKE_CXX_COMPILER="${CXX:-clang++}" \
      -DCMAKE_BUILD_TYPE=RelWithDebInfo > /dev/null
cmake --build "$build" -j2 --target fuzz_medit fuzz_vtk

status=0
for format in medit vtk; do
  mkdir -p "$build/corpus-$format" "$build/artifacts-$format"
  echo "== fuzz_$format for ${seconds}s"
  if ! "$build/fuzz_$format" -max_total_time="$seconds" -max_len=65536 -rss_limit_mb=2048 \
        -dict="$root/fuzz/$format.dict" -print_final_stats=1 \
        -artifact_prefix="$build/artifacts-$format/" \
        "$build/corpus-$format" "$root/fuzz/corpus/$format"; then
    echo "fuzz_$format FAILED: see $build/artifacts-$format/" >&2
    status=1
  fi
done
exit "$status"
