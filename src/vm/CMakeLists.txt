# The virtual machine: a simulated mechanism driven from the coil pins, and the real firmware core
# running against it (once firmware/core builds; until then only the mechanism is built).
add_library(penscript_vm_mechanism coil_decoder.cpp axis_sim.cpp trace_recorder.cpp mechanism.cpp
                                   faults.cpp)
target_include_directories(penscript_vm_mechanism PUBLIC ${PROJECT_SOURCE_DIR}/src ${PROJECT_SOURCE_DIR})
target_link_libraries(penscript_vm_mechanism PUBLIC penscript_ink penscript_machine
                                             PRIVATE penscript_warnings)

# The simulation steps the mechanism through every half-step of a job: in the Debug (test) build
# these files are still compiled -O2 (sanitizers stay on), as src/synth/rnn/sampler.cpp is, so a
# test can run a whole page (bench_speed_targets) in seconds rather than a minute.
if(CMAKE_BUILD_TYPE STREQUAL "Debug")
  set_source_files_properties(coil_decoder.cpp axis_sim.cpp trace_recorder.cpp mechanism.cpp
                              sim_hal.cpp virtual_machine.cpp junction_meter.cpp
                              PROPERTIES COMPILE_OPTIONS "-O2")
endif()

if(TARGET penscript_firmware_core)
  add_library(penscript_vm sim_hal.cpp virtual_machine.cpp in_process_transport.cpp pty_server.cpp
                           trace_files.cpp junction_meter.cpp)
  target_link_libraries(penscript_vm PUBLIC penscript_vm_mechanism penscript_firmware_core
                                            Threads::Threads PRIVATE penscript_warnings)
endif()

if(BUILD_TESTING)
  penscript_test(vm_mechanism_tests
    SOURCES tests/coil_decoder_test.cpp tests/axis_sim_test.cpp tests/trace_recorder_test.cpp
            tests/mechanism_test.cpp tests/faults_test.cpp
    LIBS penscript_vm_mechanism)
  if(TARGET penscript_vm)
    penscript_test(vm_tests
      SOURCES tests/virtual_machine_test.cpp tests/in_process_transport_test.cpp
              tests/pty_server_test.cpp tests/machine_settings_test.cpp
      LIBS penscript_vm penscript_link nlohmann_json::nlohmann_json)
    # The shared protocol cases (tests/protocol/cases.json) against the virtual machine.
    penscript_test(vm_protocol_cases_tests SOURCES tests/protocol_cases_test.cpp
      LIBS penscript_vm penscript_protocol_cases)
    if(TARGET vm_protocol_cases_tests)
      target_compile_definitions(vm_protocol_cases_tests PRIVATE
        PENSCRIPT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
    endif()
  endif()
endif()
