# fdem: combined finite-discrete element method for rock slopes under earthquakes.
# One library (libfdem) and a thin executable (fdem); tests picked up deal.II-style.
cmake_minimum_required(VERSION 3.13.4)

find_package(deal.II 9.4.0 REQUIRED
  HINTS ${deal.II_DIR} ${DEAL_II_DIR} $ENV{DEAL_II_DIR})
deal_ii_initialize_cached_variables()

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

project(fdem CXX)

if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Debug or Release" FORCE)
endif()

option(FDEM_NATIVE "Compile for the host processor (-march=native)" ON)
# AddressSanitizer and UndefinedBehaviorSanitizer on libfdem, the executable
# and the tests; meant for a Debug build in its own folder, see
# tools/run_sanitizers.sh and doc/robustness.md.
option(FDEM_SANITIZE "Build with ASan and UBSan (use with CMAKE_BUILD_TYPE=Debug)" OFF)

file(GLOB_RECURSE FDEM_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_SOURCE_DIR}/source/*/*.cc)

add_library(fdem SHARED ${FDEM_SOURCES})
target_include_directories(fdem PUBLIC ${CMAKE_SOURCE_DIR}/include)
deal_ii_setup_target(fdem)
# Eigen (Debian's libeigen3-dev) for the small dense algebra of the studies
# (fragility fit); only .cc files include it (deal.II's macro uses the
# plain signature of target_link_libraries, so this one must too).
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
target_link_libraries(fdem Eigen3::Eigen)
if(FDEM_NATIVE)
  target_compile_options(fdem PUBLIC -march=native)
endif()
# The continuum and cohesive forces go onto the nodes straight on one
# thread and through a buffer on several: without contraction into fused
# multiply-adds both ways round the same, so the results stay bit-identical
# across thread counts (tests/core/threads_determinism). Their set-up files
# are compiled the same way, so that what they compute (penalties,
# strengths, lumped masses) is rounded as before they were split off.
set_source_files_properties(
  ${CMAKE_SOURCE_DIR}/source/discrete/cohesive_interfaces.cc
  ${CMAKE_SOURCE_DIR}/source/discrete/cohesive_interfaces_setup.cc
  ${CMAKE_SOURCE_DIR}/source/fe/continuum_forces.cc
  ${CMAKE_SOURCE_DIR}/source/fe/continuum_forces_setup.cc
  PROPERTIES COMPILE_OPTIONS -ffp-contract=off)
if(CMAKE_BUILD_TYPE STREQUAL "Release")
  # The per-step kernels gain from -O3 over deal.II's -O2.
  target_compile_options(fdem PUBLIC -O3)
endif()
if(FDEM_SANITIZE)
  # float-cast-overflow is not part of "undefined" in GCC: a double out of
  # the range of the integer it is cast to (an infinite coordinate binned
  # in the contact search) is undefined behaviour we want reported.
  target_compile_options(fdem PUBLIC
    -fsanitize=address,undefined,float-cast-overflow -fno-omit-frame-pointer)
  target_link_options(fdem PUBLIC
    -fsanitize=address,undefined,float-cast-overflow)
endif()

add_executable(fdem_exe ${CMAKE_SOURCE_DIR}/source/main.cc)
set_target_properties(fdem_exe PROPERTIES OUTPUT_NAME fdem)
target_link_libraries(fdem_exe fdem)
deal_ii_setup_target(fdem_exe)

# Benchmarks: a separate target, never part of the test suite.
add_executable(fdem_bench EXCLUDE_FROM_ALL ${CMAKE_SOURCE_DIR}/bench/bench.cc)
target_link_libraries(fdem_bench fdem)
target_compile_definitions(fdem_bench PRIVATE FDEM_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
deal_ii_setup_target(fdem_bench)
# Stand-alone benchmark programs built with the same flags as libfdem
# (deal.II's, then -O3 -march=native).
function(fdem_standalone_bench target source)
  add_executable(${target} EXCLUDE_FROM_ALL ${source})
  deal_ii_setup_target(${target})
  target_include_directories(${target} PRIVATE ${CMAKE_SOURCE_DIR}/include)
  if(FDEM_NATIVE)
    target_compile_options(${target} PRIVATE -march=native)
  endif()
  if(CMAKE_BUILD_TYPE STREQUAL "Release")
    target_compile_options(${target} PRIVATE -O3)
  endif()
endfunction()
# The yardstick (a byte-identical copy of shared/bench/roofline_probe.cc).
fdem_standalone_bench(roofline_probe
  ${CMAKE_SOURCE_DIR}/bench/roofline/roofline_probe.cc)
# The contact's narrow phase alone, on a fixed set of triangle pairs.
fdem_standalone_bench(contact_pair_kernel
  ${CMAKE_SOURCE_DIR}/bench/contact_pair_kernel.cc)
add_custom_target(bench
  COMMAND ${CMAKE_COMMAND} -E env FDEM_PROBE=$<TARGET_FILE:roofline_probe>
          $<TARGET_FILE:fdem_bench>
  DEPENDS fdem_bench roofline_probe
  WORKING_DIRECTORY ${CMAKE_BINARY_DIR}
  USES_TERMINAL)

enable_testing()
add_subdirectory(tests)

# Contact benchmark (rubble scene at two sizes); see doc/contact.md.
add_executable(contact_bench EXCLUDE_FROM_ALL
  ${CMAKE_SOURCE_DIR}/bench/contact_bench.cc)
target_link_libraries(contact_bench fdem)
deal_ii_setup_target(contact_bench)
