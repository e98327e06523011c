# deal.II-style tests: tests/<layer>/<name>.cc (linked against libfdem) or
# <name>.prm (run by fdem), with <name>.output beside it.
set(TEST_LIBRARIES fdem)
add_compile_definitions(FDEM_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
                        FDEM_BINARY="$<TARGET_FILE:fdem_exe>")
set(TEST_TARGET fdem_exe)
# Tests named <name>.mpirun=N.output run under deal.II's DEAL_II_MPIEXEC.
# Open MPI refuses to start as root (CI containers, this machine) unless
# told it may; the flag is harmless for other users.
execute_process(COMMAND ${DEAL_II_MPIEXEC} --version
                OUTPUT_VARIABLE _mpiexec_version ERROR_QUIET)
if(_mpiexec_version MATCHES "Open MPI|OpenRTE")
  list(APPEND DEAL_II_MPIEXEC_PREFLAGS --allow-run-as-root)
endif()
file(GLOB _layers RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(_layer ${_layers})
  if(IS_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/${_layer}
     AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${_layer}/CMakeLists.txt)
    add_subdirectory(${_layer})
  endif()
endforeach()
