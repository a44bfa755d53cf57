# The profile's firmware settings reaching the machine (owner: link): `penscript write --port` to a
# `penscript vm` started with another profile, and the machine's CONFIG listing afterwards.
if(TARGET penscript AND TARGET penscript_vm)
  penscript_e2e_test(write_config_e2e_tests SOURCES ${CMAKE_CURRENT_LIST_DIR}/write_config_test.cpp
                     LIBS penscript_link nlohmann_json::nlohmann_json)
endif()
