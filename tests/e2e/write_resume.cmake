# penscript write interrupted (a host crash, a firmware reset, a pulled cable) and then
# `penscript write --resume` on the virtual machine, end to end (owner: journal).
if(TARGET penscript AND TARGET penscript_vm AND TARGET penscript_font AND TARGET penscript_journal)
  penscript_e2e_test(write_resume_tests SOURCES ${CMAKE_CURRENT_LIST_DIR}/write_resume_test.cpp
                     LIBS penscript_journal penscript_ink TIMEOUT 300)
endif()
