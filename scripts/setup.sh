#!/usr/bin/env bash
# Installs the Debian 12 packages needed to build, test, sanitize, fuzz and plot csmp.
#
# Idempotent: when every package is already installed it touches nothing (no
# apt-get at all), so a second run is instant. Run as root, or as a user who may
# use sudo. Everything it does is said on stderr. Last it builds SUNDIALS at -O3 from
# Debian's source package into build-deps/ (scripts/build-sundials.sh), also idempotent.
set -euo pipefail

# Build: compiler, CMake, Ninja, lld (the link of csmp lays out its hot code) and the
# libraries (header-only ones included; KLU from libsuitesparse-dev is the sparse linear
# solver of METHOD STIFF).
# Test: GoogleTest. Sanitize and fuzz: clang 14 with its runtime (ASan, UBSan,
# libFuzzer live in libclang-rt-14-dev). Format check: clang-format. Plot: gnuplot.
# JUnit report schema check (tests/junit.xsd): xmllint from libxml2-utils.
# Sweeps over several processes and machines (docs/sweeps.md): GNU parallel for the
# sharded end-to-end test, and a single-node Slurm (slurm-wlm, with munge for its
# authentication) for scripts/slurm-test.sh.
# Python module (docs/python.md): pybind11, NumPy and the interpreter's headers; its tests
# use pytest, pandas (Result.to_pandas) and matplotlib (the docs' worked example).
PACKAGES=(
  cmake
  ninja-build
  g++
  lld
  libeigen3-dev
  libcli11-dev
  libboost-dev
  libsundials-dev
  libsuitesparse-dev
  libgtest-dev
  libfmt-dev
  nlohmann-json3-dev
  clang
  libclang-rt-14-dev
  clang-format
  gnuplot-nox
  libxml2-utils
  parallel
  slurm-wlm
  munge
  python3-dev
  pybind11-dev
  python3-pybind11
  python3-numpy
  python3-pytest
  python3-pandas
  python3-matplotlib
)

log() { printf 'setup.sh: %s\n' "$*" >&2; }

# A package counts as installed only in dpkg's "install ok installed" state
# (a removed package keeps a "deinstall ok config-files" entry).
missing=()
for pkg in "${PACKAGES[@]}"; do
  status=$(dpkg-query -W -f='${Status}' "$pkg" 2>/dev/null || true)
  if [[ "$status" != "install ok installed" ]]; then
    missing+=("$pkg")
  fi
done

# Then SUNDIALS at -O3 from Debian's own source package (scripts/build-sundials.sh): Debian's
# libsundials-dev is unoptimised. Idempotent too; without network it keeps Debian's build.
optimised_sundials() { "$(dirname "$0")/build-sundials.sh"; }

if [[ ${#missing[@]} -eq 0 ]]; then
  log "all ${#PACKAGES[@]} packages already installed; nothing to do"
  optimised_sundials
  exit 0
fi

log "missing packages: ${missing[*]}"

# Root runs apt-get directly (a fresh container has no sudo); anyone else goes through sudo.
if [[ $(id -u) -eq 0 ]]; then
  as_root=()
elif command -v sudo >/dev/null 2>&1; then
  as_root=(sudo)
  log "not root: using sudo"
else
  log "error: not root and sudo is not available; install as root: ${missing[*]}"
  exit 1
fi

export DEBIAN_FRONTEND=noninteractive
log "running apt-get update"
"${as_root[@]}" env DEBIAN_FRONTEND=noninteractive apt-get update >&2
# Install the whole list, not only the missing ones, so that apt resolves them
# together; already installed packages are left as they are.
log "running apt-get install -y --no-install-recommends ${PACKAGES[*]}"
"${as_root[@]}" env DEBIAN_FRONTEND=noninteractive \
  apt-get install -y --no-install-recommends "${PACKAGES[@]}" >&2

# Check the result rather than trusting apt's exit status alone.
for pkg in "${PACKAGES[@]}"; do
  status=$(dpkg-query -W -f='${Status}' "$pkg" 2>/dev/null || true)
  if [[ "$status" != "install ok installed" ]]; then
    log "error: $pkg is still not installed after apt-get install"
    exit 1
  fi
done
log "done: all ${#PACKAGES[@]} packages installed"
optimised_sundials
