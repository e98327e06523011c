# deal.II-style tests: tests/<layer>/<name>.cc (linked against libfdem) or
# <name>.prm (run by fdem), with <name>.output beside it.
set(TEST_LIBRARIES fdem)
add_compile_definitions(FDEM_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
                        FDEM_BINARY="$<TARGET_FILE:fdem_exe>")
set(TEST_TARGET fdem_exe)
file(GLOB _layers RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(_layer ${_layers})
  if(IS_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/${_layer}
     AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${_layer}/CMakeLists.txt)
    add_subdirectory(${_layer})
  endif()
endforeach()
