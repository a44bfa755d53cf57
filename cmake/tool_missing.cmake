# The test that stands in for one whose tool is missing (test_tools.cmake):
#   cmake -DTOOL=what -DHINT=how-to-install -DREQUIRED=ON|OFF -P tool_missing.cmake
# Fails when every tool is required; otherwise prints the line CTest reports as a skip.
if(REQUIRED)
  message(FATAL_ERROR "${TOOL} is not installed, and this build requires every test tool "
                      "(PENSCRIPT_REQUIRE_TEST_TOOLS): ${HINT}")
endif()
message("test skipped, tool missing: ${TOOL} (${HINT})")
