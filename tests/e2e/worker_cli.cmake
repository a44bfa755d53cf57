# `penscript worker` end to end (owner: fleet): several workers on virtual machines share an SQLite
# queue; each letter is written once, a killed worker's letter stays with its machine.
if(TARGET penscript AND TARGET penscript_fleet)
  add_executable(worker_cli_tests ${CMAKE_CURRENT_LIST_DIR}/worker_cli_test.cpp)
  target_link_libraries(worker_cli_tests PRIVATE penscript_fleet nlohmann_json::nlohmann_json
                                                 GTest::gtest_main GTest::gmock penscript_warnings)
  target_compile_definitions(worker_cli_tests PRIVATE PENSCRIPT_BIN="$<TARGET_FILE:penscript>"
                                                      WORKER_CLI_TMP="${CMAKE_CURRENT_BINARY_DIR}/worker-cli")
  add_dependencies(worker_cli_tests penscript)
  # e2e-fleet: one label that `ctest -L e2e` and `-L fleet` both select (fleet_batch.cmake).
  gtest_discover_tests(worker_cli_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS e2e-fleet TIMEOUT 300)
endif()
