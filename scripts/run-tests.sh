#!/usr/bin/env bash
# Builds hexcp and runs the whole test suite twice:
#   1. Release build in build/, ctest;
#   2. AddressSanitizer + UndefinedBehaviorSanitizer build (RelWithDebInfo,
#      -O1 -g1) in build-asan/, without MPI and without precompiled headers,
#      ctest.
#
#   scripts/run-tests.sh            both
#   scripts/run-tests.sh release    the Release build only
#   scripts/run-tests.sh asan       the sanitizer build only
#   scripts/run-tests.sh all|release|asan CTEST_ARGS...
#                                   passes the rest to ctest, e.g. -R cli
#
# Installs the missing Debian packages first when run as root (see
# scripts/deps.sh); otherwise prints the apt-get line to run and stops.
# HEXCP_BUILD_DIR and HEXCP_ASAN_BUILD_DIR override the build folders.
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="$(realpath -m "${HEXCP_BUILD_DIR:-$root/build}")"
asan_build="$(realpath -m "${HEXCP_ASAN_BUILD_DIR:-$root/build-asan}")"
jobs="$(nproc)"

what="${1:-all}"
case "$what" in
  all | release | asan) ;;
  *)
    echo "usage: scripts/run-tests.sh [all|release|asan [CTEST_ARGS...]]" >&2
    exit 2
    ;;
esac
shift $(($# > 0 ? 1 : 0))

source "$root/scripts/deps.sh"
# python3 reads the JSON output in tests/cli/*.sh.
# regina-normal-dev: Regina decides whether meshes found by `hexcp bound` are balls (the build
# works without it; the tests then check that it says it cannot decide).
# libboost-mpi-dev, openmpi-bin: the MPI search (hexcp search --mpi), tested with mpirun in the
# Release build; the sanitizer build is made without MPI, so that the build without it is
# tested too (Open MPI's own allocations would also swamp the leak checker).
hexcp_ensure_deps python3 regina-normal-dev libboost-mpi-dev openmpi-bin

start=$SECONDS

if [[ "$what" != asan ]]; then
  echo "== Release build and tests ($build)"
  cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release
  cmake --build "$build" -j "$jobs"
  ctest --test-dir "$build" --output-on-failure --no-tests=error -j 2 "$@"
fi

if [[ "$what" != release ]]; then
  echo "== AddressSanitizer + UndefinedBehaviorSanitizer build and tests ($asan_build)"
  # -O1 -g1 (line tables: the sanitizers' stack traces keep file and line): a shorter build
  # than with -O2 -g, for slower tests, less time in all (measured: docs/benchmarks/build.md).
  # Without precompiled headers (-DHEXCP_PCH=OFF), so that a file that does not include what it
  # uses fails here (the Release build's precompiled headers would hide it).
  cmake -S "$root" -B "$asan_build" -DHEXCP_SANITIZE=ON -DHEXCP_MPI=OFF -DHEXCP_PCH=OFF \
    -DCMAKE_BUILD_TYPE=RelWithDebInfo "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1 -g1 -DNDEBUG"
  cmake --build "$asan_build" -j "$jobs"
  # Leak checking is on: Gecode frees what hexcp's spaces allocate, and the
  # suite passes with it. Any UB report aborts (the build also sets
  # -fno-sanitize-recover=undefined) and prints a stack trace.
  ASAN_OPTIONS="detect_leaks=1:abort_on_error=0:strict_string_checks=1" \
    UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1" \
    ctest --test-dir "$asan_build" --output-on-failure --no-tests=error -j 2 "$@"
fi

echo "all tests passed ($what) in $((SECONDS - start)) s"
