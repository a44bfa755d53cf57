# Tests across parts. Each owner registers theirs in its own tests/e2e/<name>.cmake, so no two
# people edit one list.

# penscript_e2e_test(NAME SOURCES files... LIBS libs... [TIMEOUT s]): a test that runs the penscript
# binary (built first; its path in PENSCRIPT_BIN, the source tree in PENSCRIPT_SOURCE_DIR), label
# e2e, each case with a timeout for a loaded machine (default 240 s).
function(penscript_e2e_test name)
  cmake_parse_arguments(E2E "" "TIMEOUT" "SOURCES;LIBS" ${ARGN})
  if(NOT E2E_TIMEOUT)
    set(E2E_TIMEOUT 240)
  endif()
  add_executable(${name} ${E2E_SOURCES})
  target_link_libraries(${name} PRIVATE ${E2E_LIBS} GTest::gtest_main penscript_warnings)
  target_compile_definitions(${name} PRIVATE PENSCRIPT_BIN="$<TARGET_FILE:penscript>"
                                             PENSCRIPT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_dependencies(${name} penscript)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS e2e TIMEOUT ${E2E_TIMEOUT})
endfunction()

file(GLOB PENSCRIPT_E2E_FRAGMENTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/e2e/*.cmake)
foreach(fragment IN LISTS PENSCRIPT_E2E_FRAGMENTS)
  include(${fragment})
endforeach()
