#!/usr/bin/env bash
# Front-end scaling: `csmp check` (card reader, parser, sema with its sort and runs) on
# chain decks of about 10^3, 10^4 and 10^5 cards written by ../shared/bench/decks/gen_chain.py,
# beside a chain of 2 masses (13 cards) for the fixed cost of a process.
#
#   scripts/bench-frontend.sh [CSMP]     (CSMP: the program, default ./build/csmp)
#
# Per deck: cards (the deck's lines), the median over CSMP_BENCH_REPEAT runs (default 5)
# of the wall time and of the CPU time (user + system, less disturbed by other work on a
# shared machine), the peak resident set, and, over the 13-card deck's figures, the
# marginal rate (cards per CPU second) and the marginal memory per card. Run by
# scripts/bench.sh; never part of the pass/fail tests.
#
# CSMP_BENCH_CALLGRIND=1 adds, per deck, the machine instructions of one `check` per card
# (valgrind's callgrind; about a minute for the largest deck): the same from run to run
# whatever else the machine does, where CPU seconds on a shared machine are not.
set -euo pipefail
cd "$(dirname "$0")/.."
csmp=${1:-$(pwd)/build/csmp}
decks=${CSMP_BENCH_DECKS:-../shared/bench/decks}
repeat=${CSMP_BENCH_REPEAT:-5}
[[ -x "$csmp" ]] || { echo "bench-frontend.sh: no program $csmp (scripts/build.sh)" >&2; exit 1; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

median() { sort -g | awk '{ v[NR] = $1 } END { print (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2 }'; }

# measure DECK: prints "cards wall_s cpu_s peak_kib" (medians)
measure() {
  local deck=$1 i
  : >"$tmp/m"
  for ((i = 0; i < repeat; i++)); do
    /usr/bin/time -f "%e %U %S %M" -o "$tmp/t" "$csmp" check "$deck" >/dev/null
    awk '{ printf "%s %.3f %s\n", $1, $2 + $3, $4 }' "$tmp/t" >>"$tmp/m"
  done
  printf '%s %s %s %s\n' "$(wc -l <"$deck")" "$(cut -d' ' -f1 "$tmp/m" | median)" \
    "$(cut -d' ' -f2 "$tmp/m" | median)" "$(cut -d' ' -f3 "$tmp/m" | median)"
}

printf '%-8s %8s %8s %8s %9s %12s %12s %14s\n' masses cards "wall s" "cpu s" "peak MiB" \
  "cards/cpu-s" "marginal c/s" "marginal B/card"
base=()
for n in 2 250 2500 25000; do
  python3 "$decks/gen_chain.py" "$n" >"$tmp/chain.csm"
  read -r cards wall cpu kib < <(measure "$tmp/chain.csm")
  if ((${#base[@]} == 0)); then
    base=("$cards" "$cpu" "$kib")
    printf '%-8s %8s %8s %8s %9.1f %12s %12s %14s\n' "$n" "$cards" "$wall" "$cpu" \
      "$(awk -v k="$kib" 'BEGIN { print k / 1024 }')" - - -
    continue
  fi
  awk -v n="$n" -v c="$cards" -v w="$wall" -v u="$cpu" -v k="$kib" \
    -v c0="${base[0]}" -v u0="${base[1]}" -v k0="${base[2]}" 'BEGIN {
      rate = 0; if (u > 0) rate = c / u
      marginal = "-"; if (u > u0) marginal = sprintf("%.0f", (c - c0) / (u - u0))
      printf "%-8s %8d %8.3f %8.3f %9.1f %12.0f %12s %14.0f", n, c, w, u, k / 1024, rate,
        marginal, (k - k0) * 1024 / (c - c0)
    }'
  if [[ "${CSMP_BENCH_CALLGRIND:-0}" == 1 ]] && command -v valgrind >/dev/null; then
    refs=$(valgrind --tool=callgrind --callgrind-out-file=/dev/null "$csmp" check "$tmp/chain.csm" \
      2>&1 >/dev/null | awk '/refs:/ { gsub(",", "", $NF); print $NF }')
    awk -v r="$refs" -v c="$cards" 'BEGIN { printf "   %.0f instructions/card", r / c }'
  fi
  echo
done
