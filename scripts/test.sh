#!/usr/bin/env bash
# The whole test suite, as CI runs it (.ci/run):
#   1. g++ build with warnings as errors into build/, then ctest;
#   2. clang++-14 AddressSanitizer + UndefinedBehaviorSanitizer build into build-asan/, then ctest;
#   3. the libFuzzer targets fuzz_parse and fuzz_analyze into build-fuzz/, each run for
#      CSMP_FUZZ_SECONDS (30) on a copy of tests/fuzz/corpus (fuzz_analyze: plus the decks);
#   4. a clang-format report (never fails).
# After step 1, `build/csmp test tests/golden` checks every golden deck that has an expected
# file beside it (docs/regression.md), with a JUnit report in build/golden-junit.xml, the
# Python module's pytest suite runs (tests/python, docs/python.md), and
# scripts/slurm-test.sh runs a sweep as a Slurm job array on a single-node cluster it
# starts (docs/sweeps.md; it says why when it skips).
# Every step runs even when an earlier one failed, so that one CI run reports everything;
# the exit status is non-zero if any step failed.
#
# Environment: CSMP_JOBS (default 2) parallel jobs; CSMP_TEST_TARGETS limits steps 1-2 to
# the named targets (e.g. "test_base test_deck") and runs only their tests;
# CSMP_SKIP="asan fuzz format slurm python" skips steps; CSMP_FUZZ_SECONDS sets the fuzzing time;
# CSMP_BUILD_DIR (default build) names the trees: build, build-asan, build-fuzz.
set -uo pipefail
cd "$(dirname "$0")/.." || exit 1
root=$(pwd)
# shellcheck source=scripts/common.sh
source scripts/common.sh

jobs=${CSMP_JOBS:-2}
targets=${CSMP_TEST_TARGETS:-}
skip=" ${CSMP_SKIP:-} "
fuzz_seconds=${CSMP_FUZZ_SECONDS:-30}
bdir=${CSMP_BUILD_DIR:-build}
failures=()
summary=()

log() { printf '\ntest.sh: %s\n' "$*" >&2; }
skipped() { [[ "$skip" == *" $1 "* ]]; }

# Builds one tree: configure with the given options, build the targets (all by default).
build_tree() {  # build_tree DIR COMPILER CMAKE-OPTIONS...
  local dir=$1 cxx
  cxx=$(compiler_arg "$dir" "$2") || return 1
  shift 2
  if ! cmake -S "$root" -B "$dir" -G Ninja "$cxx" "$@"; then
    summary+=("$dir: configure failed")
    return 1
  fi
  local what=()
  # shellcheck disable=SC2206  # a word list on purpose
  [[ -n "$targets" ]] && what=(--target $targets)
  # -k 0: go on past a failing file, so that one run shows every compile error.
  if ! cmake --build "$dir" -j "$jobs" "${what[@]}" -- -k 0; then
    summary+=("$dir: build failed (compile errors above)")
    return 1
  fi
}

# Runs ctest in a tree and keeps its summary lines ("100% tests passed, ...", failed tests).
run_ctest() {  # run_ctest DIR NAME [EXCLUDE-REGEX]
  local dir=$1 name=$2 exclude=${3:-} out rc
  local args=(--test-dir "$dir" --output-on-failure -j "$jobs" --timeout 600)
  # Test binaries left unbuilt on purpose (CSMP_TEST_TARGETS) are not failures.
  [[ -n "$targets" ]] && exclude="${exclude:+$exclude|}_NOT_BUILT\$"
  [[ -n "$exclude" ]] && args+=(-E "$exclude")
  out=$(mktemp)
  ctest "${args[@]}" 2>&1 | tee "$out"
  rc=${PIPESTATUS[0]}
  while IFS= read -r line; do summary+=("$name: $line"); done < <(
    grep -E 'tests passed|tests failed|No tests were found|Total Test time|^\s+[0-9]+ - ' "$out")
  if grep -q 'No tests were found' "$out"; then rc=1; fi
  rm -f "$out"
  return "$rc"
}

step() {  # step NAME COMMAND...: runs a step, records its result and time
  local name=$1 start rc
  shift
  start=$(date +%s)
  log "=== $name"
  "$@"
  rc=$?
  local took=$(($(date +%s) - start))
  if [[ $rc -ne 0 ]]; then
    failures+=("$name")
    summary+=("$name: FAILED (exit $rc, ${took}s)")
  else
    summary+=("$name: ok (${took}s)")
  fi
}

# --- 1. g++, warnings as errors
gcc_suite() {
  build_tree "$bdir" g++ -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DCMAKE_COMPILE_WARNING_AS_ERROR=ON -DCSMP_BUILD_TESTS=ON -DCSMP_SANITIZE=OFF \
    -DCSMP_FUZZ=OFF || return 1
  # The Python module's tests are step 1d's, with pytest's own report.
  run_ctest "$bdir" "g++" -E '^python_module$'
}

# --- 1b. the golden decks through `csmp test`: the regression tool exercised on every change.
golden_suite() {
  if [[ ! -x "$bdir/csmp" ]]; then
    summary+=("csmp test: no $bdir/csmp (build failed)")
    return 1
  fi
  local out rc
  out=$(mktemp)
  "$bdir/csmp" test --jobs "$jobs" --junit "$bdir/golden-junit.xml" tests/golden | tee "$out"
  rc=${PIPESTATUS[0]}
  summary+=("csmp test tests/golden: $(grep -E '^[0-9]+ passed, [0-9]+ failed' "$out")")
  rm -f "$out"
  return "$rc"
}

sanitizer_env() {
  local leaks=0
  if lsan_works; then leaks=1; fi
  export ASAN_OPTIONS="detect_leaks=${leaks}:abort_on_error=0:strict_string_checks=1"
  export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
  log "ASAN_OPTIONS=$ASAN_OPTIONS UBSAN_OPTIONS=$UBSAN_OPTIONS"
}

# --- 2. clang++-14 with ASan + UBSan. -O1 keeps the stack traces readable and the
# tests quick. The environment is set before the build: test discovery runs the binaries.
asan_suite() {
  sanitizer_env
  build_tree "$bdir-asan" clang++-14 -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g" -DCMAKE_COMPILE_WARNING_AS_ERROR=ON \
    -DCSMP_BUILD_TESTS=ON -DCSMP_SANITIZE=ON -DCSMP_FUZZ=OFF || return 1
  run_ctest "$bdir-asan" "clang++-14 asan+ubsan"
}

# --- 3. libFuzzer, with ASan + UBSan so that memory errors count as crashes: fuzz_parse on
# the card reader and parser, then fuzz_analyze on the whole front end (parser, FORTRAN
# subset, semantic analysis, evaluation program), each for CSMP_FUZZ_SECONDS. The corpora
# are copies (tests/fuzz/corpus; for fuzz_analyze also every deck of the repository), so
# that the run's new inputs stay out of the repository; crash files go to build-fuzz/.
# fuzzer-no-link instruments the libraries for coverage too (the target's own
# -fsanitize=fuzzer covers only the fuzzer's file).
# -entropic=0 as in scripts/fuzz-long.sh (the entropic schedule halves the executions).
run_fuzzer() {
  local name=$1
  shift
  local corpus="$bdir-fuzz"/corpus-$name
  rm -rf "$corpus"
  mkdir -p "$corpus"
  if [[ -d tests/fuzz/corpus ]]; then cp -R tests/fuzz/corpus/. "$corpus/"; fi
  local seed
  for seed in "$@"; do cp "$seed" "$corpus/"; done
  "$bdir-fuzz"/"$name" -max_total_time="$fuzz_seconds" -timeout=10 -rss_limit_mb=2048 -entropic=0 \
    -print_final_stats=1 -artifact_prefix="$bdir-fuzz"/"$name"- "$corpus"
  local rc=$?
  if [[ $rc -ne 0 ]]; then
    log "$name failed (exit $rc); reproducers:"
    find "$bdir-fuzz" -maxdepth 1 \( -name "$name-crash-*" -o -name "$name-leak-*" \
      -o -name "$name-timeout-*" -o -name "$name-oom-*" \) -print >&2
  fi
  return "$rc"
}

fuzz_suite() {
  sanitizer_env
  local cxx
  cxx=$(compiler_arg "$bdir-fuzz" clang++-14) || return 1
  cmake -S "$root" -B "$bdir-fuzz" -G Ninja "$cxx" \
    -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g" \
    -DCMAKE_CXX_FLAGS="-fsanitize=fuzzer-no-link" -DCSMP_BUILD_TESTS=OFF -DCSMP_FUZZ=ON \
    -DCSMP_SANITIZE=ON || return 1
  if ! cmake --build "$bdir-fuzz" -j "$jobs" --target fuzz_parse fuzz_analyze -- -k 0; then
    summary+=("$bdir-fuzz: build failed (compile errors above)")
    return 1
  fi
  local rc=0
  run_fuzzer fuzz_parse || rc=1
  shopt -s nullglob
  run_fuzzer fuzz_analyze tests/golden/*.csmp tests/errors/*.csmp models/*.csmp models/*/*.csmp || rc=1
  shopt -u nullglob
  return "$rc"
}

# --- 4. clang-format: a report only; .clang-format is a guide, not a law.
format_report() {
  local files differ=0
  if git rev-parse --is-inside-work-tree >/dev/null 2>&1; then
    files=$(git ls-files 'src/*.cpp' 'src/*.hpp' 'grammar/*.cpp' 'grammar/*.hpp' 'tests/*.cpp' \
      'tests/*.hpp')
  else
    files=$(find src grammar tests -name '*.cpp' -o -name '*.hpp' 2>/dev/null)
  fi
  for f in $files; do
    [[ -f "$f" ]] || continue
    if ! clang-format --style=file "$f" | cmp -s - "$f"; then
      echo "clang-format: $f differs"
      differ=$((differ + 1))
    fi
  done
  summary+=("clang-format: $differ file(s) differ from .clang-format (report only)")
  return 0
}

step "g++ -Werror build and ctest" gcc_suite
step "csmp test tests/golden" golden_suite
# --- 1d. the Python module's pytest suite (tests/python) on build/python, with Debian's
# interpreter (the one pybind11 and NumPy are installed for). ctest knows it as
# python_module (for the dev loop); step 1 leaves it to this step.
python_suite() {
  if [[ ! -f "$bdir/CMakeCache.txt" ]] || ! grep -q '^CSMP_PYTHON_BUILD_DONE:INTERNAL=ON' "$bdir/CMakeCache.txt"; then
    log "the Python module was not configured (pybind11-dev or python3-dev missing: scripts/setup.sh)"
    summary+=("python: skipped (pybind11 not found; scripts/setup.sh installs it)")
    return 0
  fi
  if [[ -n "$targets" && " $targets " != *" csmp_python "* ]]; then
    summary+=("python: skipped (CSMP_TEST_TARGETS does not name csmp_python)")
    return 0
  fi
  local dir out rc
  dir=$(cd "$bdir" && pwd)
  if ! compgen -G "$dir/python/csmp*.so" >/dev/null; then
    summary+=("python: no $bdir/python/csmp*.so (build failed)")
    return 1
  fi
  out=$(mktemp)
  PYTHONPATH="$dir/python" CSMP_BINARY="$dir/csmp" CSMP_SOURCE_DIR="$root" \
    /usr/bin/python3 -m pytest -q -p no:cacheprovider tests/python 2>&1 | tee "$out"
  rc=${PIPESTATUS[0]}
  summary+=("python: $(grep -E '[0-9]+ (passed|failed)' "$out" | tail -1)")
  rm -f "$out"
  return "$rc"
}
if skipped python; then
  summary+=("python: skipped (CSMP_SKIP)")
else
  step "Python module pytest" python_suite
fi
# --- 1c. a sweep as a Slurm job array on a single-node cluster started for the test;
# it says why when it skips (no Slurm, or the cluster did not come up in 2 minutes).
slurm_suite() {
  local out rc
  out=$(mktemp)
  scripts/slurm-test.sh "$bdir/csmp" 2>&1 | tee "$out"
  rc=${PIPESTATUS[0]}
  summary+=("slurm: $(tail -1 "$out")")
  rm -f "$out"
  return "$rc"
}
if skipped slurm; then
  summary+=("slurm: skipped (CSMP_SKIP)")
elif [[ -x "$bdir/csmp" ]]; then
  step "Slurm job array sweep" slurm_suite
else
  summary+=("slurm: no $bdir/csmp (build failed)")
fi
if skipped asan; then
  summary+=("asan: skipped (CSMP_SKIP)")
else
  step "clang++-14 asan+ubsan build and ctest" asan_suite
fi
if skipped fuzz; then
  summary+=("fuzz: skipped (CSMP_SKIP)")
elif [[ -f tests/fuzz/parse_deck_fuzzer.cpp ]]; then
  step "libFuzzer 2x${fuzz_seconds}s" fuzz_suite
else
  summary+=("fuzz: skipped (no tests/fuzz/parse_deck_fuzzer.cpp)")
fi
if skipped format; then
  summary+=("clang-format: skipped (CSMP_SKIP)")
elif [[ -f .clang-format ]] && command -v clang-format >/dev/null 2>&1; then
  format_report
else
  summary+=("clang-format: skipped (no .clang-format or no clang-format)")
fi

echo
echo "===== test.sh summary"
for line in "${summary[@]}"; do echo "  $line"; done
if [[ ${#failures[@]} -ne 0 ]]; then
  echo "FAILED: ${failures[*]}"
  exit 1
fi
echo "all steps passed"
