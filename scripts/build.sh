#!/usr/bin/env bash
# Configures and builds the csmp program (g++, RelWithDebInfo, Ninja) into ./build;
# the program is ./build/csmp, and the Python module build/python/csmp*.so when pybind11
# is installed (docs/python.md). Extra arguments go to the configure step.
# CSMP_JOBS sets the parallel jobs (default 2).
set -euo pipefail
cd "$(dirname "$0")/.."

jobs=${CSMP_JOBS:-2}
echo "build.sh: configuring build/ (g++, RelWithDebInfo, Ninja)" >&2
# The same compiler and options as scripts/test.sh's first build, which shares build/,
# minus warnings-as-errors: a user's build is not stopped by a new compiler's warning.
# shellcheck source=scripts/common.sh
source scripts/common.sh
cxx=$(compiler_arg build g++)
cmake -S . -B build -G Ninja "$cxx" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_COMPILE_WARNING_AS_ERROR=OFF -DCSMP_SANITIZE=OFF -DCSMP_FUZZ=OFF "$@"
# The Python module too, when CMake found pybind11 (docs/python.md).
targets=(csmp)
if grep -q '^CSMP_PYTHON_BUILD_DONE:INTERNAL=ON' build/CMakeCache.txt; then
  targets+=(csmp_python)
fi
echo "build.sh: building ${targets[*]} with -j${jobs}" >&2
cmake --build build -j "${jobs}" --target "${targets[@]}"
if [[ ${#targets[@]} -gt 1 ]]; then
  echo "build.sh: done: ./build/csmp, the Python module in ./build/python" >&2
else
  echo "build.sh: done: ./build/csmp (no Python module: pybind11 not found)" >&2
fi
