# libFuzzer targets for every parser and file reader (docs/fuzzing.md).
#
# The main build is GCC; libFuzzer needs clang. So this file has two sides:
#  - in the main build it registers CTest tests (label "fuzz") that configure and build a clang
#    sub-build of this same source tree in <build>/fuzz-build, then run each target briefly;
#  - inside that sub-build (PENSCRIPT_FUZZ=ON) it defines the fuzz targets themselves.

set(PENSCRIPT_FUZZ_TARGETS
  firmware_core_fuzz ink_json_fuzz profile_fuzz svg_font_fuzz jhf_font_fuzz corpus_jsonl_fuzz
  iam_ondb_fuzz unipen_fuzz gcode_reader_fuzz svg_reader_fuzz gcode_roundtrip_fuzz csv_fuzz)

if(PENSCRIPT_FUZZ)
  function(penscript_fuzzer name)
    add_executable(${name} targets/${name}.cpp)
    target_compile_options(${name} PRIVATE -fsanitize=fuzzer)
    target_link_options(${name} PRIVATE -fsanitize=fuzzer)
    target_link_libraries(${name} PRIVATE ${ARGN} penscript_warnings)
  endfunction()
  penscript_fuzzer(ink_json_fuzz penscript_ink)
  penscript_fuzzer(profile_fuzz penscript_machine)
  penscript_fuzzer(svg_font_fuzz penscript_font)
  penscript_fuzzer(jhf_font_fuzz penscript_font)
  penscript_fuzzer(corpus_jsonl_fuzz penscript_corpus)
  penscript_fuzzer(iam_ondb_fuzz penscript_corpus)
  penscript_fuzzer(unipen_fuzz penscript_corpus)
  penscript_fuzzer(gcode_reader_fuzz penscript_plot)
  penscript_fuzzer(svg_reader_fuzz penscript_svg)
  penscript_fuzzer(gcode_roundtrip_fuzz penscript_machine penscript_plot)
  penscript_fuzzer(csv_fuzz penscript_merge)
  # firmware_core_fuzz is firmware/core's own target (tests/fuzz_firmware.cpp).
  add_custom_target(penscript_fuzzers DEPENDS ${PENSCRIPT_FUZZ_TARGETS})
  return()
endif()

if(NOT BUILD_TESTING)
  return()
endif()
find_program(PENSCRIPT_CLANGXX NAMES clang++ clang++-14)
find_program(PENSCRIPT_CLANG NAMES clang clang-14)
if(NOT PENSCRIPT_CLANGXX OR NOT PENSCRIPT_CLANG)
  # Skipped, or failed where every test tool is required (cmake/test_tools.cmake).
  penscript_tool_missing_test(NAME fuzz_build TOOL "clang and clang++" LABELS fuzz
                              HINT "scripts/setup.sh installs clang libclang-rt-14-dev")
  return()
endif()

set(PENSCRIPT_FUZZ_BUILD ${CMAKE_BINARY_DIR}/fuzz-build)
set(build_args
  -DSOURCE=${PROJECT_SOURCE_DIR} -DBUILD=${PENSCRIPT_FUZZ_BUILD}
  -DCLANG=${PENSCRIPT_CLANG} -DCLANGXX=${PENSCRIPT_CLANGXX}
  -P ${CMAKE_CURRENT_SOURCE_DIR}/build_fuzzers.cmake)

# `cmake --build <build> --target fuzzers` builds them by hand (not part of the default build).
add_custom_target(fuzzers COMMAND ${CMAKE_COMMAND} ${build_args} USES_TERMINAL VERBATIM)

add_test(NAME fuzz_build COMMAND ${CMAKE_COMMAND} ${build_args})
# It compiles with -j2, so CTest -j2 runs nothing beside it.
set_tests_properties(fuzz_build PROPERTIES FIXTURES_SETUP fuzzers LABELS fuzz TIMEOUT 600 PROCESSORS 2)

# A short run of each target over its seed corpus. New inputs go to a scratch corpus in the build
# tree (never into the source tree); a crash leaves its input in <build>/fuzz-runs/<target>/.
set(PENSCRIPT_FUZZ_SECONDS 8 CACHE STRING "seconds each fuzz target runs under CTest")
foreach(target IN LISTS PENSCRIPT_FUZZ_TARGETS)
  add_test(NAME fuzz_${target}
    COMMAND ${CMAKE_COMMAND} -DFUZZER=${PENSCRIPT_FUZZ_BUILD}/bin/${target}
            -DSEEDS=${CMAKE_CURRENT_SOURCE_DIR}/corpus/${target}
            -DWORK=${CMAKE_BINARY_DIR}/fuzz-runs/${target} -DSECONDS=${PENSCRIPT_FUZZ_SECONDS}
            -DCRASHES=${CMAKE_CURRENT_SOURCE_DIR}/crashes
            -P ${CMAKE_CURRENT_SOURCE_DIR}/run_fuzzer.cmake)
  set_tests_properties(fuzz_${target} PROPERTIES FIXTURES_REQUIRED fuzzers LABELS fuzz
                       TIMEOUT 120)
endforeach()
