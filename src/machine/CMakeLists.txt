add_library(penscript_machine profile.cpp job.cpp job_json.cpp job_time.cpp transform.cpp gcode_export.cpp resume.cpp
                              preview.cpp shaping.cpp)
target_include_directories(penscript_machine PUBLIC ${PROJECT_SOURCE_DIR}/src)
# The host/firmware contract (firmware/core/host_contract.h): the profile derives the firmware's Config.
target_link_libraries(penscript_machine PUBLIC penscript_ink penscript_firmware_core nlohmann_json::nlohmann_json
                                        PRIVATE penscript_paths penscript_warnings)

if(BUILD_TESTING)
  penscript_test(machine_tests SOURCES tests/profile_test.cpp tests/transform_test.cpp
                 tests/job_test.cpp tests/gcode_export_test.cpp tests/resume_test.cpp
                 tests/shaping_test.cpp LIBS penscript_machine)
  # The G-code round trip through src/plot's reader is in tests/e2e/write_gcode.cmake.
endif()
