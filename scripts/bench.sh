#!/usr/bin/env bash
# The benchmark suite (never part of the pass/fail tests; speed is measured, not asserted).
#
#   scripts/bench.sh [ratios|accuracy|frontend|decks]... [REGEX]
#
#   ratios    csmp against the hand-written C++ peer of ../shared/bench/cpp, built here
#             against the same -O3 SUNDIALS (build-deps/sundials), every row of the
#             ratio table in docs/performance.md measured side by side: the two whole
#             processes alternate, run after run, and the table gives the medians and
#             the median of the per-pair ratios (bench/alternate.cpp)
#   accuracy  the same comparison at equal achieved accuracy: the peer's tolerances scaled
#             by powers of ten until its end values are as close to the references as
#             csmp's, then the two timed side by side as above
#   frontend  `csmp check` on generated chain decks of 10^3 .. 10^5 cards: cards per
#             second and peak resident memory per card (scripts/bench-frontend.sh)
#   decks     each benchmark deck once more on its own: median wall time and the largest
#             deviation of its end values from the tight-tolerance references of
#             ../shared/bench/decks/README.md
#
# With no section named, all four, in that order. REGEX (anything that is not a section
# name) selects ratio rows and decks by name. Builds ./build with scripts/build.sh first
# (which reconfigures build/), and the peer and the timer into build/bench/.
# CSMP_BENCH_DECKS names the deck folder (default ../shared/bench/decks), CSMP_BENCH_PEER
# the peer's source folder (default ../shared/bench/cpp), CSMP_BENCH_RUNS the timed pairs
# per ratio row (default 7; plus one warm-up pair). CSMP_BENCH_CSMP names a csmp program to
# time instead (another build, to compare two); ./build is then not built.
set -euo pipefail
cd "$(dirname "$0")/.."
decks=${CSMP_BENCH_DECKS:-../shared/bench/decks}
peer_src=${CSMP_BENCH_PEER:-../shared/bench/cpp}
runs=${CSMP_BENCH_RUNS:-7}
sections=() sel=.
for a in "$@"; do
  case "$a" in
    ratios | accuracy | frontend | decks) sections+=("$a") ;;
    *) sel=$a ;;
  esac
done
((${#sections[@]})) || sections=(ratios accuracy frontend decks)
[[ -d "$decks" ]] || { echo "bench.sh: no deck folder $decks (set CSMP_BENCH_DECKS)" >&2; exit 1; }
if [[ -n "${CSMP_BENCH_CSMP:-}" ]]; then
  csmp=$(realpath "$CSMP_BENCH_CSMP")
else
  scripts/build.sh >/dev/null
  csmp=$(pwd)/build/csmp
fi
out=$(pwd)/build/bench
mkdir -p "$out"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

# --- the peer and the timer, built beside csmp
compile_peer() {  # compile_peer SOURCE PROGRAM
  # As ../shared/bench/cpp/CMakeLists.txt builds peer_cvode_o2 (-O2, static SUNDIALS), but
  # linked to csmp's own SUNDIALS (build-deps, -O3), so that both use the same library.
  local sun=build-deps/sundials
  g++ -O2 -std=c++17 -isystem "$sun/include" "$1" -o "$2" \
    "$sun"/lib/libsundials_{cvode,arkode,sunnonlinsolfixedpoint,sunnonlinsolnewton}.a \
    "$sun"/lib/libsundials_{sunlinsoldense,sunmatrixdense,nvecserial,generic}.a -lm
}

build_peer() {
  local sun=build-deps/sundials
  [[ -f "$sun/lib/libsundials_cvode.a" ]] || {
    echo "bench.sh: no optimised SUNDIALS in $sun (scripts/build-sundials.sh makes it)" >&2
    return 1
  }
  [[ -f "$peer_src/peer_cvode.cpp" ]] || { echo "bench.sh: no $peer_src/peer_cvode.cpp" >&2; return 1; }
  if [[ ! -x "$out/peer_cvode_o2" || "$peer_src/peer_cvode.cpp" -nt "$out/peer_cvode_o2" ||
        "$sun/.csmp-sundials-version" -nt "$out/peer_cvode_o2" ]]; then
    compile_peer "$peer_src/peer_cvode.cpp" "$out/peer_cvode_o2"
  fi
  if [[ ! -x "$out/alternate" || bench/alternate.cpp -nt "$out/alternate" ]]; then
    g++ -O2 -std=c++20 -Wall -Wextra -Werror bench/alternate.cpp -o "$out/alternate"
  fi
}

# The chain of 10 000 masses is generated (1.7 MB, not kept in ../shared/bench).
chain_deck() {  # chain_deck N: prints the path of the M2 chain-N deck
  local f="$decks/m2_chain_$1.csm"
  if [[ ! -f "$f" ]]; then
    f="$out/m2_chain_$1.csm"
    [[ -f "$f" ]] || python3 "$decks/gen_chain.py" "$1" >"$f"
  fi
  echo "$f"
}

machine_line() {
  local cpu
  cpu=$(sed -n 's/^model name[[:space:]]*: //p' /proc/cpuinfo | head -n 1)
  echo "machine: $(nproc) cores (${cpu:-unknown CPU}), Debian $(cat /etc/debian_version 2>/dev/null || echo ?)," \
    "kernel $(uname -r); $("$csmp" --version), g++ $(g++ -dumpfullversion)," \
    "SUNDIALS $(sed -n 's/^#define SUNDIALS_VERSION "\(.*\)"/\1/p' \
      build-deps/sundials/include/sundials/sundials_config.h) -O3 (build-deps); $(date -u '+%Y-%m-%d %H:%M UTC')"
}

ratios() {
  build_peer
  local chain
  chain=$(chain_deck 10000)
  local peer=$out/peer_cvode_o2
  # row | csmp command | peer command   (the peer maps RKS to CVODE Adams, STIFF to BDF)
  local rows=(
    "M1 ship, one run (RKS as written)|$csmp run $decks/m1_ship.csm --format csv|$peer ship"
    "M3 Van der Pol (STIFF)|$csmp run $decks/m3_vdp.csm --format csv|$peer vdp"
    # CSMP's default DELMAX = PRDEL (1.0 here) holds csmp to 3000 steps or more; the peer
    # has no step limit. This row gives csmp the same freedom (docs/performance.md).
    "M3 Van der Pol, DELMAX=FINTIM (as free as the peer)|$csmp run $decks/m3_vdp.csm --format csv --set DELMAX=3000|$peer vdp"
    "M4 sweep, 1000 runs (PARAM list)|$csmp run $decks/m4_sweep_list.csm --format csv|$peer sweep"
    "M4 sweep, 1000 runs (END blocks)|$csmp run $decks/m4_sweep_ends.csm --format csv|$peer sweep"
    "M2 chain-10000 as written (RKS)|$csmp run $chain --format csv|$peer chain 10000"
    "M2 chain-10000 with --method MILNE|$csmp run $chain --format csv --method MILNE|$peer chain 10000"
    "M1 ship --native|$csmp run $decks/m1_ship.csm --format csv --native|$peer ship"
    "M3 Van der Pol --native|$csmp run $decks/m3_vdp.csm --format csv --native|$peer vdp"
    "M4 sweep (PARAM list) --native|$csmp run $decks/m4_sweep_list.csm --format csv --native|$peer sweep"
    "M4 sweep (END blocks) --native|$csmp run $decks/m4_sweep_ends.csm --format csv --native|$peer sweep"
    "M2 chain-10000 (RKS) --native|$csmp run $chain --format csv --native|$peer chain 10000"
    "M2 chain-10000 MILNE --native|$csmp run $chain --format csv --method MILNE --native|$peer chain 10000"
  )
  # --native rows: the code is compiled into a cache of the benchmark's own during the
  # warm-up pair (chain-10000: under a second since its statements are one loop), so the
  # timed pairs load it from there.
  export CSMP_CACHE_DIR="$out/native-cache"
  machine_line
  echo "runs: 1 warm-up pair + $runs timed pairs per row, alternating; whole processes, output to /dev/null"
  echo
  echo "| model (../shared/bench/decks) | csmp s | peer s | csmp / peer (median of pairs) |"
  echo "|---|---|---|---|"
  local r name a b res
  for r in "${rows[@]}"; do
    IFS='|' read -r name a b <<<"$r"
    [[ "$name" =~ $sel ]] || continue
    # shellcheck disable=SC2086  # the commands are word lists without blanks in words
    if ! res=$("$out/alternate" "$runs" -- $a -- $b 2>"$tmp/err"); then
      echo "| $name | FAILED: $(head -n 1 "$tmp/err") | | |"
      continue
    fi
    read -r ma mb ratio _ _ <<<"$res"
    printf '| %s | %.3f | %.3f | %.2fx |\n' "$name" "$ma" "$mb" "$ratio"
  done
}

# deck | check: "NAME=reference ..." on the last row, or "sum" for the sweep's sums
cases=(
  "m1_ship|X=1.333282927 Y=0.246999247 PSI=25.42858027"
  "m2_chain_10|X1=-1.547782515 V1=-0.4139881844"
  "m2_chain_100|X1=-0.9438466877 V1=-0.007854521631"
  "m2_chain_1000|X1=-0.9438466877 V1=-0.007854521631"
  "m3_vdp|X1=-1.510606937 X2=0.001178380001"
  "m3_rober|Y1=0.01786592114 Y2=7.274751469E-8 Y3=0.9821340061"
  "m4_sweep_ends|sum"
  "m4_sweep_list|sum"
)

# Largest absolute deviation of the named values from the references, in FORMAT (default
# %.2e): from the last row of csmp's CSV, or from the peer's "name=value" line (MAP:
# NAME=peer_name ...).
csv_dev() {  # csv_dev CSV SPEC [FORMAT]
  awk -F, -v spec="$2" -v fmt="${3:-%.2e}" 'NR == 1 { for (i = 1; i <= NF; i++) col[$i] = i; next }
    { for (i = 1; i <= NF; i++) last[i] = $i }
    END { n = split(spec, items, " "); w = 0
      for (k = 1; k <= n; k++) { split(items[k], kv, "="); d = last[col[kv[1]]] - kv[2]
        if (d < 0) d = -d; if (d > w) w = d }
      printf fmt "\n", w }' "$1"
}

# The check of a deck's CSV: the largest deviation of the named columns of the last row
# from the references; for the sweeps, the sums of X and |Y| at each run's last row (the
# peer table's check).
check() {  # check CSV SPEC
  if [[ "$2" != sum ]]; then
    printf 'max abs dev %s' "$(csv_dev "$1" "$2" %.1e)"
    return
  fi
  awk -F, '
    NR == 1 { for (i = 1; i <= NF; i++) col[$i] = i; next }
    { if ($1 != run && NR > 2) { sx += lastx; sy += (lasty < 0 ? -lasty : lasty) }
      run = $1; lastx = $col["X"]; lasty = $col["Y"] }
    END {
      sx += lastx; sy += (lasty < 0 ? -lasty : lasty)
      printf "sum X=%.6f sum|Y|=%.6f (peers: 3594.42 / 7134.13)", sx, sy
    }' "$1"
}

decks_section() {
  printf '%-16s %-28s %s\n' deck "wall s (median of 5)" "check"
  local c name spec deck t times s e
  for c in "${cases[@]}"; do
    name=${c%%|*} spec=${c#*|}
    [[ "$name" =~ $sel ]] || continue
    deck="$decks/$name.csm"
    [[ -f "$deck" ]] || { printf '%-16s missing\n' "$name"; continue; }
    if ! "$csmp" run "$deck" --format csv >"$tmp/out.csv" 2>"$tmp/err"; then
      printf '%-16s FAILED: %s\n' "$name" "$(head -n 1 "$tmp/err")"
      continue
    fi
    times=()
    for _ in 1 2 3 4 5; do
      s=$(date +%s.%N); "$csmp" run "$deck" --format csv >/dev/null 2>&1; e=$(date +%s.%N)
      times+=("$(awk -v s="$s" -v e="$e" 'BEGIN { printf "%.4f", e - s }')")
    done
    t=$(printf '%s\n' "${times[@]}" | sort -n | sed -n 3p)
    printf '%-16s %-28s %s\n' "$name" "$t" "$(check "$tmp/out.csv" "$spec")"
  done
}

# --- csmp against the peer at equal achieved accuracy
# The peer holds CVODE to the deck's RELERR/ABSERR with an RMS norm, csmp to CSMP's
# per-state test (and RKS to 0.05 of it): at the same settings the two reach different
# accuracies (M2 under RKS: csmp's X1 is 1E-9 off the reference where the peer's is 3E-6).
# Here the peer's tolerances are scaled by powers of ten until its deviation from the
# references is no larger than csmp's, and the two are timed at that scale.

# The peer at RTOL 1e-6*S, ATOL 1e-9*S (the same source, its one tolerance line scaled).
peer_scaled() {  # peer_scaled S: prints the program's path
  local s=$1 f="$out/peer-tol/peer_$1"
  if [[ ! -x "$f" || "$peer_src/peer_cvode.cpp" -nt "$f" ]]; then
    mkdir -p "$out/peer-tol"
    sed "s/static const double RTOL = 1e-6, ATOL = 1e-9;/static const double RTOL = 1e-6 * $s, ATOL = 1e-9 * $s;/" \
      "$peer_src/peer_cvode.cpp" >"$tmp/peer_$s.cpp"
    grep -q "RTOL = 1e-6 \* $s" "$tmp/peer_$s.cpp" || {
      echo "bench.sh: the peer's tolerance line is not 'static const double RTOL = 1e-6, ATOL = 1e-9;'" >&2
      return 1
    }
    compile_peer "$tmp/peer_$s.cpp" "$f"
  fi
  echo "$f"
}

# The same deviation from the peer's "name=value" line (MAP: NAME=peer_name ...).
peer_dev() {  # peer_dev LINE SPEC MAP
  awk -v line="$1" -v spec="$2" -v map="$3" 'BEGIN {
    n = split(line, tok, " "); for (i = 1; i <= n; i++) if (split(tok[i], kv, "=") == 2) val[kv[1]] = kv[2]
    n = split(map, m, " "); for (i = 1; i <= n; i++) { split(m[i], kv, "="); name[kv[1]] = kv[2] }
    n = split(spec, items, " "); w = 0
    for (k = 1; k <= n; k++) { split(items[k], kv, "="); if (!(name[kv[1]] in val)) { print "nan"; exit }
      d = val[name[kv[1]]] - kv[2]; if (d < 0) d = -d; if (d > w) w = d }
    printf "%.2e\n", w }'
}

equal_accuracy() {
  build_peer
  local chain
  chain=$(chain_deck 10000)
  local ship="X=1.333282927 Y=0.246999247 PSI=25.42858027"
  local m2="X1=-0.9438466877 V1=-0.007854521631" vdp="X1=-1.510606937 X2=0.001178380001"
  # row | csmp command | peer arguments | references | csmp name=peer name
  local rows=(
    "M1 ship (RKS; peer CVODE Adams)|$csmp run $decks/m1_ship.csm --format csv|ship|$ship|X=x Y=y PSI=psi"
    "M1 ship (RKS; peer ARKODE Dormand-Prince)|$csmp run $decks/m1_ship.csm --format csv|ship dp5|$ship|X=x Y=y PSI=psi"
    "M3 Van der Pol (STIFF)|$csmp run $decks/m3_vdp.csm --format csv|vdp|$vdp|X1=y1 X2=y2"
    "M3 Van der Pol, DELMAX=FINTIM|$csmp run $decks/m3_vdp.csm --format csv --set DELMAX=3000|vdp|$vdp|X1=y1 X2=y2"
    "M2 chain-10000 (RKS; peer CVODE Adams)|$csmp run $chain --format csv|chain 10000|$m2|X1=x1 V1=v1"
    "M2 chain-10000 (RKS; peer ARKODE Dormand-Prince)|$csmp run $chain --format csv|chain 10000 dp5|$m2|X1=x1 V1=v1"
    "M2 chain-10000 --method MILNE|$csmp run $chain --format csv --method MILNE|chain 10000|$m2|X1=x1 V1=v1"
    "M2 chain-10000 --native (RKS; peer CVODE Adams)|$csmp run $chain --format csv --native|chain 10000|$m2|X1=x1 V1=v1"
    "M2 chain-10000 --native (RKS; peer ARKODE Dormand-Prince)|$csmp run $chain --format csv --native|chain 10000 dp5|$m2|X1=x1 V1=v1"
    "M2 chain-10000 --native --method MILNE|$csmp run $chain --format csv --native --method MILNE|chain 10000|$m2|X1=x1 V1=v1"
  )
  # --native rows: compiled by their first (untimed) run into the benchmark's own cache.
  export CSMP_CACHE_DIR="$out/native-cache"
  local scales=(1e3 1e2 1e1 1 1e-1 1e-2 1e-3 1e-4 1e-5 1e-6 1e-7)
  machine_line
  echo "runs: 1 warm-up pair + $runs timed pairs per row, alternating; the peer at the loosest"
  echo "scale S of its tolerances (RTOL 1e-6*S, ATOL 1e-9*S) whose deviation from the references,"
  echo "and the next tighter one's, is no larger than csmp's (deviation: the largest absolute one"
  echo "of the listed end values from ../shared/bench/decks/README.md's references)"
  echo
  echo "| model | csmp deviation | peer S | peer deviation (at 1) | csmp s | peer s | csmp / peer |"
  echo "|---|---|---|---|---|---|---|"
  local r name a b spec map mine devs i p res ma mb ratio
  for r in "${rows[@]}"; do
    IFS='|' read -r name a b spec map <<<"$r"
    [[ "$name" =~ $sel ]] || continue
    # shellcheck disable=SC2086
    $a >"$tmp/acc.csv" 2>/dev/null || { echo "| $name | FAILED | | | | | |"; continue; }
    mine=$(csv_dev "$tmp/acc.csv" "$spec")
    # From the loosest scale on, each run once, until two in a row are as close as csmp.
    devs=()
    local pick=""
    for ((i = 0; i < ${#scales[@]}; i++)); do
      p=$(peer_scaled "${scales[i]}")
      # shellcheck disable=SC2086
      devs[i]=$(peer_dev "$("$p" $b)" "$spec" "$map")
      if ((i > 0)) && awk -v x="${devs[i - 1]}" -v y="${devs[i]}" -v m="$mine" \
        'BEGIN { exit !(x <= m && y <= m) }'; then
        pick=$((i - 1))
        break
      fi
    done
    if [[ -z "${devs[3]:-}" ]]; then
      p=$(peer_scaled 1)
      # shellcheck disable=SC2086
      devs[3]=$(peer_dev "$("$p" $b)" "$spec" "$map")
    fi
    local at1=${devs[3]}
    if [[ -z "$pick" ]]; then
      echo "| $name | $mine | none to 1e-7 | $at1 | | | |"
      continue
    fi
    p=$(peer_scaled "${scales[pick]}")
    # shellcheck disable=SC2086
    if ! res=$("$out/alternate" "$runs" -- $a -- $p $b 2>"$tmp/err"); then
      echo "| $name | FAILED: $(head -n 1 "$tmp/err") | | | | | |"
      continue
    fi
    read -r ma mb ratio _ _ <<<"$res"
    printf '| %s | %s | %s (%s) | %s | %.3f | %.3f | %.2fx |\n' "$name" "$mine" "${scales[pick]}" \
      "${devs[pick]}" "$at1" "$ma" "$mb" "$ratio"
  done
}

for section in "${sections[@]}"; do
  case "$section" in
    ratios) echo "== csmp / hand-written C++ on the same SUNDIALS (-O3)"; ratios ;;
    accuracy) echo "== csmp / the same peer at equal achieved accuracy"; equal_accuracy ;;
    frontend) echo "== front end: csmp check on generated chain decks"; scripts/bench-frontend.sh "$csmp" ;;
    decks) echo "== benchmark decks, with their reference check"; decks_section ;;
  esac
  echo
done
