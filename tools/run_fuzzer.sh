#!/usr/bin/env bash
# Builds the libFuzzer target for the scene parser (fuzz/parameters_fuzzer.cc)
# with clang, ASan and UBSan, and runs it for a while on a corpus seeded with
# the scenes of prm/ and tests/. Not part of the default set-up or test suite.
#   tools/run_fuzzer.sh [seconds]      (default 180)
# Needs clang and libFuzzer; on Debian/Ubuntu:
#   apt-get install clang libclang-rt-14-dev
# Findings (crash-*, timeout-*, leak-*) are written to build-fuzz/.
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-180}
command -v clang++ > /dev/null || {
  echo "run_fuzzer.sh: clang++ not found (apt-get install clang libclang-rt-14-dev)" >&2
  exit 1
}
mkdir -p build-fuzz/corpus
cp prm/*.prm build-fuzz/corpus/ 2> /dev/null || true
find tests -name '*.prm' -exec cp {} build-fuzz/corpus/ \;
# deal.II's include paths and libraries (MPI, Trilinos, ...) as CMake found
# them for the Release build; configure it if that has not been done.
[ -f build/CMakeFiles/fdem.dir/flags.make ] ||
  cmake -S . -B build -DCMAKE_BUILD_TYPE=Release > /dev/null
includes=$(sed -n 's/^CXX_INCLUDES = //p' build/CMakeFiles/fdem.dir/flags.make)
libs=$(tr ' ' '\n' < build/CMakeFiles/fdem.dir/link.txt |
  grep -E '^/.*\.so|^-l' | tr '\n' ' ')
# Only the parser is instrumented (coverage, ASan, UBSan); deal.II's
# ParameterHandler is used from the installed library.
flags="-std=c++17 -O1 -g -fno-omit-frame-pointer -DBOOST_NO_AUTO_PTR -DNDEBUG"
san="address,undefined,float-cast-overflow"
for f in source/scene/parameters.cc source/scene/contact_parameters.cc \
  source/scene/scene_includes.cc source/scene/plausibility.cc \
  fuzz/parameters_fuzzer.cc; do
  clang++ -c $flags -fsanitize=fuzzer-no-link,$san $includes -Iinclude "$f" \
    -o "build-fuzz/$(basename "$f" .cc).o"
done
clang++ -fsanitize=fuzzer,$san build-fuzz/parameters.o \
  build-fuzz/contact_parameters.o build-fuzz/scene_includes.o \
  build-fuzz/plausibility.o build-fuzz/parameters_fuzzer.o \
  -o build-fuzz/parameters_fuzzer $libs
cd build-fuzz
./parameters_fuzzer -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 \
  -max_len=4096 corpus
