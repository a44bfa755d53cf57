# penscript write on the virtual machine, end to end (owner: host). Needs the penscript binary with
# the VM and the font engine.
if(TARGET penscript AND TARGET penscript_vm AND TARGET penscript_font)
  penscript_e2e_test(write_e2e_tests
                     SOURCES ${CMAKE_CURRENT_LIST_DIR}/write_vm_test.cpp
                             ${CMAKE_CURRENT_LIST_DIR}/write_cli_test.cpp
                             ${CMAKE_CURRENT_LIST_DIR}/synth_cli_test.cpp
                     LIBS penscript_machine penscript_ink TIMEOUT 300)
endif()
