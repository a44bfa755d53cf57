# Issue 24's batch end to end (owner: fleet): forty letters over four `penscript worker --vm`, on
# SQLite and on a PostgreSQL server the test starts with src/fleet/tests/pg_server.sh (through
# penscript_fleet_test_backends) and stops and starts again mid-batch; a worker killed mid-letter.
if(TARGET penscript AND TARGET penscript_fleet_test_backends)
  add_executable(fleet_batch_tests ${CMAKE_CURRENT_LIST_DIR}/fleet_batch_test.cpp)
  target_link_libraries(fleet_batch_tests PRIVATE penscript_fleet penscript_fleet_test_backends
                                                  penscript_fleet_lsan GTest::gtest_main
                                                  penscript_warnings)
  target_compile_definitions(fleet_batch_tests PRIVATE PENSCRIPT_BIN="$<TARGET_FILE:penscript>"
                             FLEET_BATCH_TMP="${CMAKE_CURRENT_BINARY_DIR}/fleet-batch")
  add_dependencies(fleet_batch_tests penscript)
  # One label, e2e-fleet: gtest_discover_tests (CMake 3.25) splits a list value such as
  # "e2e;fleet" into words, which shifts the properties after it. ctest -L takes a regular
  # expression, so both `ctest -L e2e` and `ctest -L fleet` select these tests.
  gtest_discover_tests(fleet_batch_tests DISCOVERY_TIMEOUT 60
                       PROPERTIES LABELS e2e-fleet TIMEOUT 300
                                  ENVIRONMENT "${PENSCRIPT_TEST_TOOLS_ENV}")
endif()
