# `penscript queue` end to end (owner: fleet): the command on an SQLite queue in the build tree.
if(TARGET penscript AND TARGET penscript_fleet)
  add_executable(queue_cli_tests ${CMAKE_CURRENT_LIST_DIR}/queue_cli_test.cpp)
  target_link_libraries(queue_cli_tests PRIVATE penscript_fleet penscript_merge nlohmann_json::nlohmann_json
                                                GTest::gtest_main GTest::gmock penscript_warnings)
  target_compile_definitions(queue_cli_tests PRIVATE PENSCRIPT_BIN="$<TARGET_FILE:penscript>"
                                                     QUEUE_CLI_TMP="${CMAKE_CURRENT_BINARY_DIR}/queue-cli")
  add_dependencies(queue_cli_tests penscript)
  # e2e-fleet: one label that `ctest -L e2e` and `-L fleet` both select (fleet_batch.cmake).
  gtest_discover_tests(queue_cli_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS e2e-fleet)
endif()
