# `penscript merge` end to end (owner: merge): the example template and CSV into previews and
# documents, and a merge with a bad row that writes nothing.
if(TARGET penscript AND TARGET penscript_merge)
  add_executable(merge_cli_tests ${CMAKE_CURRENT_LIST_DIR}/merge_cli_test.cpp)
  target_link_libraries(merge_cli_tests PRIVATE penscript_merge nlohmann_json::nlohmann_json
                                                GTest::gtest_main penscript_warnings)
  target_compile_definitions(merge_cli_tests PRIVATE PENSCRIPT_BIN="$<TARGET_FILE:penscript>"
                                                     PENSCRIPT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_dependencies(merge_cli_tests penscript)
  gtest_discover_tests(merge_cli_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS e2e TIMEOUT 240)
endif()
