# Warnings are errors everywhere in our own code; third-party headers come in as -isystem.
add_library(penscript_warnings INTERFACE)
target_compile_options(penscript_warnings INTERFACE -Wall -Wextra -Werror -Wshadow -Wno-error=deprecated-declarations)

if(PENSCRIPT_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# penscript_test(NAME SOURCES sources... LIBS libs... [LABELS labels] [TIMEOUT s]) — one
# GoogleTest binary, registered with CTest (label unit unless told).
include(GoogleTest)
function(penscript_test name)
  cmake_parse_arguments(T "" "TIMEOUT" "SOURCES;LIBS;LABELS" ${ARGN})
  if(NOT T_LABELS)
    set(T_LABELS unit)
  endif()
  set(timeout)
  if(T_TIMEOUT)
    set(timeout TIMEOUT ${T_TIMEOUT})
  endif()
  # A test whose source is missing is an error, named here: dropping it would let every other test
  # pass without it.
  foreach(src IN LISTS T_SOURCES)
    if(NOT IS_ABSOLUTE ${src})
      set(src ${CMAKE_CURRENT_SOURCE_DIR}/${src})
    endif()
    if(NOT EXISTS ${src})
      message(FATAL_ERROR "${name}: ${src} does not exist")
    endif()
  endforeach()
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest_main GTest::gmock penscript_warnings)
  # GoogleTest's discovered tests report a GTEST_SKIP() as skipped; a test that looks for a tool
  # reads PENSCRIPT_REQUIRE_TEST_TOOLS (cmake/test_tools.cmake) to fail instead.
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60
                       PROPERTIES LABELS "${T_LABELS}" ${timeout} ENVIRONMENT "${PENSCRIPT_TEST_TOOLS_ENV}")
endfunction()
