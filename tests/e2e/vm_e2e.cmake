# The virtual machine end to end (owner: vm): `penscript vm` as a separate process, driven over its
# pseudo-terminal like a Pico, and its trace compared with the figure that was sent.
if(TARGET penscript AND TARGET penscript_vm)
  penscript_e2e_test(vm_e2e_tests SOURCES ${CMAKE_CURRENT_LIST_DIR}/vm_pty_test.cpp
                     LIBS penscript_machine penscript_ink penscript_link)
endif()
