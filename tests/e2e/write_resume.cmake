# penscript write interrupted (a host crash, a firmware reset, a pulled cable) and then
# `penscript write --resume` on the virtual machine, end to end (owner: journal).
if(TARGET penscript AND TARGET penscript_vm AND TARGET penscript_font AND TARGET penscript_journal)
  add_executable(write_resume_tests ${CMAKE_CURRENT_LIST_DIR}/write_resume_test.cpp)
  target_link_libraries(write_resume_tests PRIVATE penscript_journal penscript_ink GTest::gtest_main
                                                   penscript_warnings)
  target_compile_definitions(write_resume_tests PRIVATE PENSCRIPT_BIN="$<TARGET_FILE:penscript>"
                                                        PENSCRIPT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_dependencies(write_resume_tests penscript)
  gtest_discover_tests(write_resume_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS e2e TIMEOUT 300)
endif()
