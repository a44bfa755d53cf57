# The profile's firmware settings reaching the machine (owner: link): `penscript write --port` to a
# `penscript vm` started with another profile, and the machine's CONFIG listing afterwards.
if(TARGET penscript AND TARGET penscript_vm)
  add_executable(write_config_e2e_tests ${CMAKE_CURRENT_LIST_DIR}/write_config_test.cpp)
  target_link_libraries(write_config_e2e_tests PRIVATE penscript_link nlohmann_json::nlohmann_json
                                                       GTest::gtest_main penscript_warnings)
  target_compile_definitions(write_config_e2e_tests PRIVATE PENSCRIPT_BIN="$<TARGET_FILE:penscript>"
                                                            PENSCRIPT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_dependencies(write_config_e2e_tests penscript)
  gtest_discover_tests(write_config_e2e_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS e2e TIMEOUT 240)
endif()
