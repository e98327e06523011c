#!/usr/bin/env bash
# Builds fdem and its tests with AddressSanitizer, UndefinedBehaviorSanitizer
# and -fsanitize=float-cast-overflow (not part of "undefined" in GCC)
# (CMake option FDEM_SANITIZE, Debug build against deal.II's debug library
# libdeal.ii.g.so) in build-asan/, and runs the test suite there. A separate,
# CI-able job; the default build and CI stay Release.
#   tools/run_sanitizers.sh [ctest arguments, e.g. -R blow_up]
# Tests run 10-40 times slower than in Release: each test may take up to
# TEST_TIME_LIMIT seconds (default 3600; deal.II's own default is 600).
# Leak checking is off: MPI and the Gmsh API keep allocations until exit that
# LeakSanitizer reports. UBSan findings stop the test (halt_on_error).
set -euo pipefail
cd "$(dirname "$0")/.."
export CCACHE_BASEDIR=${CCACHE_BASEDIR:-$(pwd)/..}
cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=Debug -DFDEM_SANITIZE=ON \
  -DTEST_TIME_LIMIT="${TEST_TIME_LIMIT:-3600}" \
  -DFDEM_NATIVE=OFF
cmake --build build-asan -j"${JOBS:-1}"
export ASAN_OPTIONS=detect_leaks=0:abort_on_error=0:halt_on_error=1
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
cd build-asan
ctest --output-on-failure "$@"
