# The portable firmware core: a host library for the virtual machine and the tests; the RP2040
# build compiles the same sources (sources.cmake).
include(${CMAKE_CURRENT_SOURCE_DIR}/sources.cmake)

add_library(penscript_firmware_core STATIC ${PENSCRIPT_FIRMWARE_CORE_SOURCES})
# The virtual machine runs this core through every step of a job: in the Debug (test) build its
# step loop is still compiled -O2 (sanitizers stay on; src/vm/CMakeLists.txt says why).
if(CMAKE_BUILD_TYPE STREQUAL "Debug")
  set_source_files_properties(${PENSCRIPT_FIRMWARE_CORE_DIR}/firmware.cpp
                              ${PENSCRIPT_FIRMWARE_CORE_DIR}/stepper.cpp
                              ${PENSCRIPT_FIRMWARE_CORE_DIR}/planner.cpp
                              PROPERTIES COMPILE_OPTIONS "-O2")
endif()
target_include_directories(penscript_firmware_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(penscript_firmware_core PRIVATE penscript_warnings)

if(BUILD_TESTING)
  # The shared protocol cases' step interpreter (tests/protocol), for every C++ machine under test:
  # this core on its fake HAL here, the virtual machine in src/vm.
  add_library(penscript_protocol_cases STATIC ${PROJECT_SOURCE_DIR}/tests/protocol/case_runner.cpp)
  target_include_directories(penscript_protocol_cases PUBLIC ${PROJECT_SOURCE_DIR})
  target_link_libraries(penscript_protocol_cases PUBLIC nlohmann_json::nlohmann_json
                        PRIVATE penscript_warnings)
  penscript_test(protocol_case_runner_tests
    SOURCES ${PROJECT_SOURCE_DIR}/tests/protocol/case_runner_test.cpp LIBS penscript_protocol_cases)

  penscript_test(firmware_core_tests
    SOURCES tests/fake_hal.cpp tests/parser_test.cpp tests/commands_test.cpp tests/homing_test.cpp
            tests/motion_test.cpp tests/junction_test.cpp tests/safety_test.cpp
            tests/integrity_test.cpp tests/protocol_cases_test.cpp tests/config_test.cpp
    LIBS penscript_firmware_core penscript_protocol_cases)
  target_compile_definitions(firmware_core_tests PRIVATE
    PENSCRIPT_PROTOCOL_CASES="${PROJECT_SOURCE_DIR}/tests/protocol/cases.json")

  # A figure, not a test: simulated job time of a line of loops, look-ahead vs stop-and-go.
  add_executable(firmware_core_planner_timing tests/planner_timing.cpp tests/fake_hal.cpp)
  target_link_libraries(firmware_core_planner_timing PRIVATE penscript_firmware_core penscript_warnings)

  # Every core source must build for the Pico as it is: freestanding-ish Cortex-M0+, no exceptions,
  # no RTTI, warnings as errors, and no call into libatomic (the M0+ has no atomic read-modify-write).
  find_program(PENSCRIPT_ARM_GXX arm-none-eabi-g++)
  if(PENSCRIPT_ARM_GXX)
    add_test(NAME firmware_core_builds_for_cortex_m0plus
      COMMAND ${CMAKE_COMMAND} -DCOMPILER=${PENSCRIPT_ARM_GXX} -DINCLUDE=${PROJECT_SOURCE_DIR}
              "-DSOURCES=${PENSCRIPT_FIRMWARE_CORE_SOURCES}" -DOUT=${CMAKE_CURRENT_BINARY_DIR}/arm
              -P ${CMAKE_CURRENT_SOURCE_DIR}/check_arm_build.cmake)
    set_tests_properties(firmware_core_builds_for_cortex_m0plus PROPERTIES LABELS unit)
  endif()
endif()

if(PENSCRIPT_FUZZ)
  add_executable(firmware_core_fuzz tests/fuzz_firmware.cpp tests/fake_hal.cpp)
  target_compile_options(firmware_core_fuzz PRIVATE -fsanitize=fuzzer)
  target_link_options(firmware_core_fuzz PRIVATE -fsanitize=fuzzer)
  target_link_libraries(firmware_core_fuzz PRIVATE penscript_firmware_core penscript_warnings)
endif()
