#!/usr/bin/env bash
# Builds SUNDIALS (CVODE, ARKODE; serial; static; with the KLU sparse linear solver) with
# -O3 from Debian 12's own source package into build-deps/sundials, where CMakeLists.txt
# finds it. KLU itself is Debian's libsuitesparse-dev (scripts/setup.sh installs it).
#
# Why: Debian 12's libsundials-dev (6.4.1+dfsg1-3) is compiled without optimisation (its
# CMake build type was empty, so no -O flag), and SUNDIALS' vector kernels run 1.3-3.7x
# slower than the same source at -O2 (docs/performance.md). -O3, not -O2: GCC 12 vectorises
# the element-wise vector kernels (N_VLinearSum's y += a*x) only at -O3, which takes a
# further 20-38 % off a run of 2 000 states; the same IEEE operations on each element and no
# reassociated sums (no -ffast-math), so every result is the same to the bit. The source is
# Debian's, the version is Debian's: only the compiler flags differ.
#
# The static libraries are position-independent: the Python module (a shared object,
# docs/python.md) links them. SUNDIALS' build makes its static objects so already (the
# module's link checks it: a shared object refuses absolute relocations); the option says
# so.
#
# Idempotent: does nothing when build-deps/sundials already holds this version and build
# (the stamp is Debian's version plus the build's own revision: a tree of an older
# revision, e.g. one built before KLU was enabled, is rebuilt). On any
# failure (no network, no deb-src) it says so and exits 0 without a half-installed tree:
# the build then uses Debian's shared libraries. CSMP_SYSTEM_SUNDIALS=1 skips it.
set -euo pipefail
cd "$(dirname "$0")/.."
root=$(pwd)
prefix="$root/build-deps/sundials"
stamp="$prefix/.csmp-sundials-version"
log() { printf 'build-sundials.sh: %s\n' "$*" >&2; }

if [[ "${CSMP_SYSTEM_SUNDIALS:-0}" == 1 ]]; then
  log "CSMP_SYSTEM_SUNDIALS=1: using Debian's libsundials-dev as installed"
  exit 0
fi
version=$(dpkg-query -W -f='${Version}' libsundials-dev 2>/dev/null || true)
if [[ -z "$version" ]]; then
  log "libsundials-dev is not installed (run scripts/setup.sh first)"
  exit 1
fi
# The build's revision: bump it whenever the configure options below change.
want="$version+csmp3-klu-o3"
klu_include=/usr/include/suitesparse
klu_libdir=/usr/lib/x86_64-linux-gnu
if [[ ! -f "$klu_include/klu.h" ]]; then
  log "KLU (libsuitesparse-dev) is not installed (run scripts/setup.sh first)"
  exit 1
fi
if [[ -f "$stamp" && "$(cat "$stamp")" == "$want" ]]; then
  log "build-deps/sundials already holds SUNDIALS $want at -O3 (KLU); nothing to do"
  exit 0
fi

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fallback() {
  log "warning: $1; the build uses Debian's unoptimised libsundials-dev instead"
  exit 0
}

# A private deb-src list, derived from the machine's own package sources (the same
# mirrors, suites, components and keys, with Types deb-src), so that a machine with
# another mirror or a proxy works and no host is written here; the machine's apt
# configuration is left as it is (apt.conf, with any proxy, still applies).
mkdir -p "$work/lists/partial" "$work/parts"
eval "$(apt-config shell source_list Dir::Etc::sourcelist/f source_parts Dir::Etc::sourceparts/d)"
# deb822 stanzas (*.sources): a stanza whose Types include deb is repeated as deb-src.
for f in "${source_parts:-/etc/apt/sources.list.d/}"*.sources; do
  [[ -f "$f" ]] || continue
  awk 'function flush() { if (keep) printf "%s\n", text; text = ""; keep = 0 }
       /^[[:space:]]*$/ { flush(); next }
       /^Types:/ { if ($0 ~ /[[:space:]]deb([[:space:]]|$)/) keep = 1; $0 = "Types: deb-src" }
       { text = text $0 "\n" }
       END { flush() }' "$f" >"$work/parts/$(basename "$f")"
done
# One-line entries (sources.list and *.list): "deb [options] URI suite components".
{
  [[ -f "${source_list:-}" ]] && cat "$source_list"
  for f in "${source_parts:-/etc/apt/sources.list.d/}"*.list; do [[ -f "$f" ]] && cat "$f"; done
} 2>/dev/null | sed -n 's/^[[:space:]]*deb[[:space:]]/deb-src /p' >"$work/parts/machine.list" || true
if ! grep -qs . "$work"/parts/*; then
  fallback "the machine's package sources list no Debian repository to take deb-src from"
fi
apt=(apt-get -o Dir::Etc::SourceList=/dev/null -o Dir::Etc::SourceParts="$work/parts"
     -o Dir::State::Lists="$work/lists" -o Debug::NoLocking=1)
log "fetching Debian's source package sundials=$version"
"${apt[@]}" update -qq >/dev/null 2>&1 || fallback "apt-get update of the deb-src list failed"
(cd "$work" && "${apt[@]}" source --download-only -qq "sundials=$version" >/dev/null 2>&1) ||
  fallback "apt-get source sundials=$version failed"
orig=$(find "$work" -maxdepth 1 -name 'sundials_*.orig.tar.*' | head -n 1)
[[ -n "$orig" ]] || fallback "the source package has no orig tarball"
tar -C "$work" -xf "$orig"
src=$(find "$work" -maxdepth 1 -mindepth 1 -type d -name 'sundials-*' | head -n 1)
[[ -n "$src" ]] || fallback "the orig tarball has no sundials-* folder"

log "building SUNDIALS $version (CVODE, ARKODE, KLU) with -O3 into build-deps/sundials"
cmake -S "$src" -B "$work/build" -G Ninja -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_C_FLAGS_RELEASE="-O3 -DNDEBUG" -DCMAKE_INSTALL_PREFIX="$work/install" \
  -DCMAKE_INSTALL_LIBDIR=lib -DBUILD_SHARED_LIBS=OFF -DBUILD_STATIC_LIBS=ON \
  -DCMAKE_POSITION_INDEPENDENT_CODE=ON \
  -DBUILD_ARKODE=ON -DBUILD_CVODE=ON -DBUILD_CVODES=OFF -DBUILD_IDA=OFF -DBUILD_IDAS=OFF \
  -DBUILD_KINSOL=OFF -DEXAMPLES_ENABLE_C=OFF -DEXAMPLES_ENABLE_CXX=OFF -DEXAMPLES_INSTALL=OFF \
  -DBUILD_FORTRAN_MODULE_INTERFACE=OFF -DENABLE_KLU=ON -DKLU_INCLUDE_DIR="$klu_include" \
  -DKLU_LIBRARY_DIR="$klu_libdir" >"$work/configure.log" 2>&1 ||
  fallback "configuring SUNDIALS failed (see a rerun's output)"
cmake --build "$work/build" -j "${CSMP_JOBS:-2}" >"$work/build.log" 2>&1 ||
  fallback "building SUNDIALS failed"
cmake --install "$work/build" >/dev/null 2>&1 || fallback "installing SUNDIALS failed"
echo "$want" >"$work/install/.csmp-sundials-version"

# Replace the old tree in one step, so a reader never sees half of it.
mkdir -p "$root/build-deps"
rm -rf "$prefix.old"
[[ -d "$prefix" ]] && mv "$prefix" "$prefix.old"
mv "$work/install" "$prefix"
rm -rf "$prefix.old"
log "done: build-deps/sundials (SUNDIALS $want, -O3, static)"
