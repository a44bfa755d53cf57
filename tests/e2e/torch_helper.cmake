# penscript without libtorch, and training through penscript-torch (owner: build, issue 22).
if(TARGET penscript AND TARGET penscript-torch)
  add_executable(torch_helper_tests ${CMAKE_CURRENT_LIST_DIR}/torch_helper_test.cpp)
  target_link_libraries(torch_helper_tests PRIVATE nlohmann_json::nlohmann_json GTest::gtest_main
                                                   penscript_warnings)
  target_compile_definitions(torch_helper_tests PRIVATE PENSCRIPT_BIN="$<TARGET_FILE:penscript>"
                             PENSCRIPT_TORCH_BIN="$<TARGET_FILE:penscript-torch>")
  add_dependencies(torch_helper_tests penscript penscript-torch)
  # LeakSanitizer reports libtorch's process-lifetime allocations in the helper (as in rnn_tests).
  gtest_discover_tests(torch_helper_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS e2e TIMEOUT 600
                       ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0")
endif()
