cmake_minimum_required(VERSION 3.25)
project(penscript VERSION 0.1.0 LANGUAGES C CXX)

# One build for the host: the penscript command, its library, the tests and benchmarks.
# The Pico firmware is a separate cross build (firmware/rp2040), driven from here when the
# arm-none-eabi toolchain is present.

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()

option(PENSCRIPT_SANITIZE "Build with AddressSanitizer and UBSan (the test build)" OFF)
option(PENSCRIPT_TORCH "Build the handwriting network (needs libtorch-dev)" ON)
option(PENSCRIPT_FIRMWARE "Cross-build the RP2040 firmware (needs gcc-arm-none-eabi)" ON)
option(PENSCRIPT_FUZZ "Build libFuzzer targets (needs clang)" OFF)

include(cmake/warnings.cmake)
include(CTest)
include(cmake/test_tools.cmake)

find_package(nlohmann_json 3.10 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(GTest REQUIRED)
find_package(Threads REQUIRED)

# Every folder builds itself; a folder without a CMakeLists.txt yet is simply skipped, so the
# parts of the system can grow independently.
set(PENSCRIPT_PARTS
  firmware/core
  src/paths src/ink src/svg src/text src/synth src/merge src/machine src/journal src/link src/vm
  src/plot src/pipeline src/server src/fleet
  firmware/rp2040
  hardware
  bench
  apps/penscript
  tests
  fuzz)
# -DPENSCRIPT_ONLY="firmware/core;src/ink" builds just those parts (for working on one corner).
if(PENSCRIPT_ONLY)
  set(PENSCRIPT_PARTS ${PENSCRIPT_ONLY})
endif()
# Every C++ file as clang-format writes it (the project's standard, checked like any test).
if(BUILD_TESTING)
  find_program(PENSCRIPT_CLANG_FORMAT clang-format)
  if(PENSCRIPT_CLANG_FORMAT)
    add_test(NAME clang_format COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/scripts/check-format.sh)
    set_tests_properties(clang_format PROPERTIES LABELS unit)
  else()
    penscript_tool_missing_test(NAME clang_format TOOL clang-format
                                HINT "apt install clang-format" LABELS unit)
  endif()
endif()
foreach(part IN LISTS PENSCRIPT_PARTS)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt)
    add_subdirectory(${part})
  endif()
endforeach()
