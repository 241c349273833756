#!/usr/bin/env bash
# Rewrites tests/golden/NAME.expected.txt from the current csmp for each NAME given:
#   scripts/update-golden.sh table_rect reruns
# Use it only when the table layout is meant to change, then read `git diff
# tests/golden` line by line before committing: the hand-written baselines are
# the independent expectation (docs/output.md, "Regenerating a golden table").
# `csmp test --bless tests/golden/NAME.csmp` does the same for one deck.
# CSMP (default build/csmp) names the binary to use.
set -euo pipefail
cd "$(dirname "$0")/.."

csmp=${CSMP:-build/csmp}
if [[ $# -eq 0 ]]; then
  echo "usage: scripts/update-golden.sh NAME... (tests/golden/NAME.csmp -> NAME.expected.txt)" >&2
  exit 64
fi
if [[ ! -x "$csmp" ]]; then
  echo "update-golden.sh: error: '$csmp' not found; run scripts/build.sh or set CSMP" >&2
  exit 74
fi
for name in "$@"; do
  name=${name%.expected.txt}
  name=${name%.csmp}
  name=${name##*/}
  deck="tests/golden/$name.csmp"
  if [[ ! -f "$deck" ]]; then
    echo "update-golden.sh: error: no deck '$deck'" >&2
    exit 66
  fi
  # Only a run that succeeds (exit 0) replaces the baseline.
  tmp=$(mktemp)
  if ! "$csmp" run "$deck" >"$tmp"; then
    rm -f "$tmp"
    echo "update-golden.sh: error: csmp run $deck failed; tests/golden/$name.expected.txt kept" >&2
    exit 1
  fi
  mv "$tmp" "tests/golden/$name.expected.txt"
  chmod 644 "tests/golden/$name.expected.txt"
  echo "update-golden.sh: rewrote tests/golden/$name.expected.txt" >&2
done
echo "update-golden.sh: now read 'git diff tests/golden' before committing" >&2
