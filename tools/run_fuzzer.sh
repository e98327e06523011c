#!/usr/bin/env bash
# Builds the libFuzzer targets with clang, ASan, UBSan and float-cast-overflow
# and runs each for a while on a seeded corpus. Not part of the default
# set-up or test suite.
#   tools/run_fuzzer.sh [seconds] [target ...]   (default 180 s each; all)
# Targets (fuzz/<target>_fuzzer.cc): parameters (the scene parser, seeded
# with the scenes of prm/ and tests/), mesh (a .msh read through Gmsh,
# fuzz/seeds/mesh), record (PEER AT2 and CSV records, fuzz/seeds/record),
# checkpoint (a checkpoint opened as --restart does;
# seeded with fuzz/seeds/checkpoint and build-fuzz/seed.h5 if present, see
# doc/robustness.md).
# Each run is capped at RSS_MB (default 2048) MB of memory and 512 MB per
# allocation; ASan's quarantine is kept small so that the cap holds for
# long runs. Needs clang and libFuzzer; on Debian/Ubuntu:
#   apt-get install clang libclang-rt-14-dev
# Findings (crash-*, timeout-*, oom-*) are written to build-fuzz/<target>/.
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-180}
shift || true
targets=${*:-parameters mesh record checkpoint}
command -v clang++ > /dev/null || {
  echo "run_fuzzer.sh: clang++ not found (apt-get install clang libclang-rt-14-dev)" >&2
  exit 1
}
# deal.II's include paths and libraries (MPI, Trilinos, HDF5, Gmsh, ...) as
# CMake found them for the Release build; configure it if that has not
# been done.
[ -f build/CMakeFiles/fdem.dir/flags.make ] ||
  cmake -S . -B build -DCMAKE_BUILD_TYPE=Release > /dev/null
includes=$(sed -n 's/^CXX_INCLUDES = //p' build/CMakeFiles/fdem.dir/flags.make)
libs=$(tr ' ' '\n' < build/CMakeFiles/fdem.dir/link.txt |
  grep -E '^/.*\.so|^-l' | tr '\n' ' ')
# Only our sources are instrumented (coverage and sanitizers); deal.II,
# HDF5 and Gmsh are used from the installed libraries.
flags="-std=c++17 -O1 -g -fno-omit-frame-pointer -DBOOST_NO_AUTO_PTR -DNDEBUG"
san="address,undefined,float-cast-overflow"
parser="source/scene/parameters.cc source/scene/parameters_bodies.cc
  source/scene/parameters_run.cc source/scene/contact_parameters.cc
  source/scene/scene_includes.cc source/scene/plausibility.cc"
export ASAN_OPTIONS=detect_leaks=0:quarantine_size_mb=64:malloc_context_size=10
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
for t in $targets; do
  case $t in
    parameters) sources="$parser" max_len=4096 ;;
    mesh)
      sources="source/scene/mesh_reader.cc source/scene/mesh_process.cc"
      max_len=8192 ;;
    record) sources="source/scene/time_history.cc source/scene/record_reader.cc
      source/base/warnings.cc" max_len=8192 ;;
    checkpoint)
      sources="source/base/checkpoint.cc source/driver/checkpoint_parameters.cc $parser"
      max_len=131072 ;;
    *) echo "run_fuzzer.sh: unknown target $t" >&2; exit 1 ;;
  esac
  dir=build-fuzz/$t
  mkdir -p "$dir/corpus" "$dir/obj"
  case $t in
    parameters)
      cp prm/*.prm "$dir/corpus/" 2> /dev/null || true
      find tests -name '*.prm' -exec cp {} "$dir/corpus/" \; ;;
    mesh) cp fuzz/seeds/mesh/* "$dir/corpus/" ;;
    record) cp fuzz/seeds/record/* "$dir/corpus/" ;;
    checkpoint)
      cp fuzz/seeds/checkpoint/* "$dir/corpus/"
      [ -f build-fuzz/seed.h5 ] && cp build-fuzz/seed.h5 "$dir/corpus/" ;;
  esac
  objs=""
  for f in $sources fuzz/${t}_fuzzer.cc; do
    o="$dir/obj/$(basename "$f" .cc).o"
    clang++ -c $flags -fsanitize=fuzzer-no-link,$san $includes -Iinclude \
      "$f" -o "$o"
    objs="$objs $o"
  done
  clang++ -fsanitize=fuzzer,$san $objs -o "$dir/${t}_fuzzer" $libs
  (cd "$dir" && "./${t}_fuzzer" -max_total_time="$seconds" -timeout=10 \
    -rss_limit_mb="${RSS_MB:-2048}" -malloc_limit_mb=512 \
    -max_len=$max_len -print_final_stats=1 corpus)
done
