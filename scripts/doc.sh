#!/usr/bin/env bash
# Builds the API documentation (Doxyfile: the headers under include/hexcmap
# and the README as main page) into build/doc/html/index.html, or into
# OUT/html when called as `scripts/doc.sh OUT`, after installing the Debian
# packages (doxygen among them).  Fails, printing them, on any Doxygen
# warning: an undocumented public entity or a malformed comment.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
out="${1:-build/doc}"
mkdir -p "$out"
log="$out/warnings.log"
# WARN_AS_ERROR = FAIL_ON_WARNINGS makes doxygen exit non-zero after a full
# run; the log is checked as well, so that no warning passes unprinted.
status=0
{ cat Doxyfile; echo "OUTPUT_DIRECTORY = $out"; echo "WARN_LOGFILE = $log"; } \
  | doxygen - > /dev/null || status=$?
if [ -s "$log" ] || [ "$status" -ne 0 ]; then
  cat "$log" >&2
  echo "doc.sh: $(grep -c ': \(warning\|error\):' "$log" || true) Doxygen warnings (exit status $status)" >&2
  exit 1
fi
echo "doc.sh: API documentation in $out/html/index.html"
