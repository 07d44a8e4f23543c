#!/usr/bin/env bash
# proofs/check.sh -- machine-check the Coq model of hexcmap.
#
#  1. every .v file in proofs/ must be listed in _CoqProject (dependency order);
#  2. no .v file may contain a proof hole keyword (whole-word grep, comments
#     included): Admitted, admit, Axiom, Parameter, ..., and the section
#     hypotheses Variable, Hypothesis, Context;
#  3. coqc must accept every file, in the _CoqProject order;
#  4. Print Assumptions on every Theorem/Lemma/Corollary must report
#     "Closed under the global context" (nothing assumed beyond Coq's kernel);
#  5. check_names.py: every name README.md puts in backticks exists in the
#     C++ code or the .v files.
#
# All build products (.vo .vos .vok .glob .aux .lia.cache) go to a temporary
# directory that is removed on exit; proofs/ is left untouched.
# Exit status: 0 on success, 1 on any failure.
set -u

here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
cd "$here" || exit 1
COQC="${COQC:-coqc}"
LIB=Hexcmap
HOLES='Admitted|admit|Admit|Axiom|Axioms|Conjecture|Parameter|Parameters|Abort|Variable|Variables|Hypothesis|Hypotheses|Context'

fail() { echo "proofs: FAIL: $*" >&2; exit 1; }

command -v "$COQC" >/dev/null 2>&1 || fail "coqc not found (install coq)"
[ -f _CoqProject ] || fail "_CoqProject missing"

# Ordered file list from _CoqProject (lines that name a .v file).
mapfile -t files < <(grep -E '^[[:space:]]*[^-#[:space:]][^[:space:]]*\.v[[:space:]]*$' _CoqProject | sed -E 's/^[[:space:]]+//; s/[[:space:]]+$//')
[ "${#files[@]}" -gt 0 ] || fail "_CoqProject lists no .v files"

# Every .v on disk is listed, and every listed file exists.
for f in *.v; do
  [ -e "$f" ] || continue
  printf '%s\n' "${files[@]}" | grep -qxF "$f" || fail "$f is not listed in _CoqProject"
done
for f in "${files[@]}"; do
  [ -f "$f" ] || fail "$f is listed in _CoqProject but does not exist"
done

# Hole keywords.
holes=0
for f in "${files[@]}"; do
  if grep -nwE "$HOLES" "$f"; then
    echo "proofs: hole keyword in $f (see lines above)" >&2
    holes=$((holes + 1))
  fi
done
[ "$holes" -eq 0 ] || fail "$holes file(s) contain proof holes"

# Compile in a scratch directory.
tmp="$(mktemp -d "${TMPDIR:-/tmp}/hexcmap-proofs.XXXXXX")" || fail "mktemp"
trap 'rm -rf "$tmp"' EXIT
cp "${files[@]}" "$tmp/" || fail "copy to $tmp"
cd "$tmp" || fail "cd $tmp"

for f in "${files[@]}"; do
  echo "coqc $f"
  "$COQC" -Q . "$LIB" "$f" || fail "coqc rejected $f"
done

# Print Assumptions for every named result.
pa=HexcmapAssumptions.v
: > "$pa"
for f in "${files[@]}"; do
  echo "From $LIB Require Import ${f%.v}." >> "$pa"
done
n_results=0
for f in "${files[@]}"; do
  while read -r name; do
    echo "Print Assumptions ${f%.v}.$name." >> "$pa"
    n_results=$((n_results + 1))
  done < <(sed -nE 's/^[[:space:]]*(Theorem|Lemma|Corollary|Proposition|Fact|Remark)[[:space:]]+([A-Za-z0-9_'"'"']+).*/\2/p' "$here/$f")
done
out="$("$COQC" -Q . "$LIB" "$pa" 2>&1)" || { echo "$out" >&2; fail "Print Assumptions run failed"; }
closed="$(printf '%s\n' "$out" | grep -c '^Closed under the global context$')"
if [ "$closed" -ne "$n_results" ]; then
  echo "$out" >&2
  fail "only $closed of $n_results results are closed under the global context"
fi
echo "proofs: $n_results results closed under the global context"

# The mapping table of README.md names only what exists.
command -v python3 >/dev/null 2>&1 || fail "python3 not found (needed by check_names.py)"
python3 "$here/check_names.py" || fail "README.md names something that does not exist"

echo "proofs: ${#files[@]} files checked, 0 holes"
exit 0
