#!/usr/bin/env bash
# Writes cmake/hot-text.txt: the functions csmp executes on a set of ordinary runs, one
# mangled name a line, those that every run executes first. The link of build/csmp lays them out in
# that order at the start of its code (lld's --symbol-ordering-file; CMakeLists.txt,
# option CSMP_HOT_TEXT), so that a run touches few pages of code: on a virtual machine
# every first touch of a page is a page fault of about ten microseconds, and a small
# deck's whole run is a few milliseconds (docs/performance.md, "Page faults").
#
#   scripts/hot-text.sh [CSMP]     (default build/csmp; needs valgrind)
#
# Run it again when the code has changed much: names that no longer exist are ignored by
# the link, and functions missing from the list are laid out after it (slower start-up,
# same results).
set -euo pipefail
cd "$(dirname "$0")/.."
csmp=$(realpath "${1:-build/csmp}")
command -v valgrind >/dev/null || { echo "hot-text.sh: valgrind is needed" >&2; exit 1; }
root=$PWD
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"

# Ordinary runs: the thesis deck of the README, the models, in the default table layout
# and as CSV and JSON; a check; a compare of a table with itself.
runs=(
  "run $root/models/thesis/program1.csmp --prepare $work/p.prep"
  "run $root/models/thesis/zigzag.csmp --prepare $work/z.prep --format csv"
  "run $root/models/ship_turn.csmp"
  "run $root/models/ship_turn.csmp --format csv"
  "run $root/models/vanderpol.csmp --format csv"
  "run $root/models/pendulum.csmp --format json"
  "run $root/models/lag_step.csmp"
  "check $root/models/thesis/stability.csmp"
  "compare $root/tests/golden/decay.expected.csv $root/tests/golden/decay.expected.csv"
)
n=0
for r in "${runs[@]}"; do
  n=$((n + 1))
  # shellcheck disable=SC2086
  valgrind --tool=callgrind --demangle=no --dump-instr=no --callgrind-out-file="$work/cg.$n" \
    "$csmp" $r >/dev/null 2>"$work/err.$n" || true
  [[ -s "$work/cg.$n" ]] || { echo "hot-text.sh: no profile for: csmp $r" >&2; exit 1; }
done

# Per function: in how many of the runs it executed, and its self instructions summed
# over them (callgrind_annotate lists one line per file a function's code comes from).
# The code every run executes comes first, then what fewer runs need, each group the most
# executed first: a run touches the front of the list and little of the rest.
for f in "$work"/cg.*; do
  callgrind_annotate --threshold=100 --inclusive=no --auto=no "$f" 2>/dev/null |
    awk -v run="$f" '
      $1 ~ /^[0-9,]+$/ && $2 ~ /^\(/ {
        line = $0
        sub(/ \[[^]]*\]$/, "", line)           # the object file
        n = split(line, parts, ":")
        name = parts[n]
        sub(/\047[0-9]+$/, "", name)          # a recursion level
        if (name ~ /^_Z|^[A-Za-z_][A-Za-z0-9_.]*$/) {
          gsub(",", "", $1)
          printf "%s %s %s\n", run, name, $1
        }
      }'
done | awk '
  { if (!(($1, $2) in seen)) { seen[$1, $2] = 1; runs[$2]++ } cost[$2] += $3 }
  END { for (f in cost) printf "%d %d %s\n", runs[f], cost[f], f }' |
  sort -k1,1nr -k2,2nr -k3,3 | awk '{ print $3 }' >"$root/cmake/hot-text.txt"
echo "hot-text.sh: $(wc -l <"$root/cmake/hot-text.txt") functions in cmake/hot-text.txt" >&2
