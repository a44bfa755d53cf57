# The link to the firmware: serial ports and the flow-controlled streamer (docs/protocol.md).
add_library(penscript_link protocol.cpp posix_io.cpp serial_port.cpp streamer.cpp
            streamer_run.cpp machine_settings.cpp rtt_estimator.cpp)
target_include_directories(penscript_link PUBLIC ${PROJECT_SOURCE_DIR}/src)
# The host/firmware contract (firmware/core/host_contract.h): the CRC of every line, and the
# settings table that formats the settings the host pushes.
target_link_libraries(penscript_link PUBLIC penscript_machine
                      PRIVATE penscript_firmware_core penscript_warnings)

if(BUILD_TESTING)
  penscript_test(link_tests SOURCES tests/protocol_test.cpp tests/streamer_test.cpp
                 tests/rtt_estimator_test.cpp tests/recovery_test.cpp
                 tests/serial_port_test.cpp tests/pty_pair.cpp LIBS penscript_link)
  target_link_libraries(link_tests PRIVATE penscript_firmware_core)  # the fake firmware's CRC
endif()
