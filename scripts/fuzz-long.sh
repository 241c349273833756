#!/usr/bin/env bash
# Long fuzzing, not in CI: each libFuzzer target (fuzz_parse, fuzz_analyze) runs for at
# least CSMP_FUZZ_RUNS (1,000,000) executions with ASan + UBSan, a 1 s limit per input,
# seeded from tests/fuzz/corpus, tests/errors, tests/golden and models/. The corpora are
# copies in build-fuzz/ (the repository is never written); crash, leak and timeout inputs
# go to build-fuzz/NAME-*. Exit status non-zero if a target found anything.
#
# Environment: CSMP_JOBS (default 2), CSMP_FUZZ_RUNS, CSMP_FUZZ_MAX_LEN (default 2048),
# CSMP_BUILD_DIR (default build).
set -uo pipefail
cd "$(dirname "$0")/.." || exit 1
root=$(pwd)
# shellcheck source=scripts/common.sh
source scripts/common.sh

jobs=${CSMP_JOBS:-2}
runs=${CSMP_FUZZ_RUNS:-1000000}
# libFuzzer mutates inputs up to the largest seed (6.5 KB thesis decks): with those, fuzz_parse
# ran 55 exec/s against 615/s for the CI's run whose seeds are under 1 KB. Longer seeds are
# read truncated to this length; the defects found so far were all in inputs under 1 KB.
max_len=${CSMP_FUZZ_MAX_LEN:-2048}
dir=${CSMP_BUILD_DIR:-build}-fuzz

# Leak checking needs ptrace, which some containers forbid: as test.sh, only where it works.
leaks=0
if lsan_works; then leaks=1; fi
# A smaller quarantine (ASan's default is 256 MiB): freeing memory recycles the quarantine
# in one go, and with a corpus of a few hundred MiB that pause alone passed the 1 s limit on
# a loaded machine (inputs that run in 0.1 s reported as timeouts). The limit is for the input.
export ASAN_OPTIONS="detect_leaks=${leaks}:abort_on_error=0:strict_string_checks=1:quarantine_size_mb=32"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
# The -O3 SUNDIALS tree as setup.sh leaves it (idempotent; rebuilt when its build changed).
scripts/build-sundials.sh >&2
cxx=$(compiler_arg "$dir" clang++-14) || exit 1
cmake -S "$root" -B "$dir" -G Ninja "$cxx" \
  -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g" \
  -DCMAKE_CXX_FLAGS="-fsanitize=fuzzer-no-link" \
  -DCSMP_BUILD_TESTS=OFF -DCSMP_FUZZ=ON -DCSMP_SANITIZE=ON || exit 1
cmake --build "$dir" -j "$jobs" --target fuzz_parse fuzz_analyze || exit 1

seeds=(tests/errors/*.csmp tests/errors/cli/*.csmp tests/golden/*.csmp models/*.csmp models/*/*.csmp)

# One target: a fresh corpus from the seeds, then libFuzzer for $runs executions; its
# output goes to $dir/NAME.log, and its last lines are shown when it ends.
# -entropic=0: libFuzzer 14's entropic schedule spent 64-72 % of the time in its own
# feature-frequency bookkeeping on these targets (perf), halving the executions per
# second (fuzz_analyze 107/s against 196/s, measured side by side); the classic
# schedule reaches the same coverage in this budget sooner.
fuzz_one() {
  local name=$1 corpus="$dir/long-corpus-$1"
  rm -rf "$corpus"
  mkdir -p "$corpus"
  [[ -d tests/fuzz/corpus ]] && cp -R tests/fuzz/corpus/. "$corpus/"
  for f in "${seeds[@]}"; do [[ -f "$f" ]] && cp "$f" "$corpus/$(echo "$f" | tr / _)"; done
  echo "fuzz-long: $name, $runs executions (log: $dir/$name.log)" >&2
  "$dir/$name" -runs="$runs" -timeout=1 -rss_limit_mb=2048 -entropic=0 -max_len="$max_len" \
    -print_final_stats=1 \
    -artifact_prefix="$dir/$name-" "$corpus" > "$dir/$name.log" 2>&1
  local status=$?
  grep -E '^stat::|ERROR|SUMMARY' "$dir/$name.log" | sed "s/^/$name: /" >&2
  if [[ $status -eq 72 ]]; then  # libFuzzer's -interrupted_exitcode: stopped by a signal
    echo "fuzz-long: $name interrupted before $runs executions (nothing found)" >&2
  elif [[ $status -ne 0 ]]; then
    echo "fuzz-long: $name FOUND A PROBLEM (inputs in $dir/$name-*, details in $dir/$name.log)" >&2
  fi
  return "$status"
}

# The targets are independent: with two jobs or more they run side by side.
rc=0
targets=(fuzz_parse fuzz_analyze)
if [[ $jobs -ge 2 ]]; then
  pids=()
  for name in "${targets[@]}"; do
    fuzz_one "$name" &
    pids+=($!)
  done
  for pid in "${pids[@]}"; do wait "$pid" || rc=1; done
else
  for name in "${targets[@]}"; do fuzz_one "$name" || rc=1; done
fi
exit "$rc"
