# Tests that need a tool from outside the build (Chromium, OpenSCAD, clang, the arm toolchain,
# rsvg-convert): a test never passes without running. Where every tool is required (the test
# command, scripts/test.sh, and so CI) a missing tool fails its test; in any other build the test
# is reported as skipped (CTest's "Not Run ... Skipped"), never as passed.
if(DEFINED ENV{CI})
  set(penscript_require_default ON)
else()
  set(penscript_require_default OFF)
endif()
option(PENSCRIPT_REQUIRE_TEST_TOOLS
       "A test whose tool is missing fails instead of being skipped (scripts/test.sh, CI)"
       ${penscript_require_default})

# Tests that look for their tool when they run read this from their environment.
if(PENSCRIPT_REQUIRE_TEST_TOOLS)
  set(PENSCRIPT_TEST_TOOLS_ENV "PENSCRIPT_REQUIRE_TEST_TOOLS=1")
else()
  set(PENSCRIPT_TEST_TOOLS_ENV "PENSCRIPT_REQUIRE_TEST_TOOLS=0")
endif()

# Node's test runner (run with --test-reporter=tap) exits 0 when a test called t.skip(); its
# summary then says so. Skipped only when nothing failed: CTest's skip expression wins over the
# exit status, so it must not match a run that also had a failure.
set(PENSCRIPT_NODE_SKIP_REGEX "# fail 0\n# cancelled 0\n# skipped [1-9]")

# penscript_tool_missing_test(NAME test TOOL what HINT how-to-install [LABELS labels]): stands in,
# under the test's own name, for a test that cannot be built or run because `what` is missing.
set(PENSCRIPT_TOOL_MISSING_SCRIPT ${CMAKE_CURRENT_LIST_DIR}/tool_missing.cmake)
function(penscript_tool_missing_test)
  cmake_parse_arguments(T "" "NAME;TOOL;HINT" "LABELS" ${ARGN})
  add_test(NAME ${T_NAME}
           COMMAND ${CMAKE_COMMAND} "-DTOOL=${T_TOOL}" "-DHINT=${T_HINT}"
                   -DREQUIRED=${PENSCRIPT_REQUIRE_TEST_TOOLS} -P ${PENSCRIPT_TOOL_MISSING_SCRIPT})
  set_tests_properties(${T_NAME} PROPERTIES LABELS "${T_LABELS}"
                       SKIP_REGULAR_EXPRESSION "test skipped, tool missing:")
  if(PENSCRIPT_REQUIRE_TEST_TOOLS)
    message(STATUS "${T_NAME}: ${T_TOOL} not found, the test fails (${T_HINT})")
  else()
    message(STATUS "${T_NAME}: ${T_TOOL} not found, the test reports as skipped (${T_HINT})")
  endif()
endfunction()
