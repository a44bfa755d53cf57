# The virtual machine end to end (owner: vm): `penscript vm` as a separate process, driven over its
# pseudo-terminal like a Pico, and its trace compared with the figure that was sent.
if(TARGET penscript AND TARGET penscript_vm)
  add_executable(vm_e2e_tests ${CMAKE_CURRENT_LIST_DIR}/vm_pty_test.cpp)
  target_link_libraries(vm_e2e_tests PRIVATE penscript_machine penscript_ink penscript_link
                                             GTest::gtest_main penscript_warnings)
  target_compile_definitions(vm_e2e_tests PRIVATE PENSCRIPT_BIN="$<TARGET_FILE:penscript>")
  add_dependencies(vm_e2e_tests penscript)
  gtest_discover_tests(vm_e2e_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS e2e TIMEOUT 240)
endif()
