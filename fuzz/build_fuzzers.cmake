# cmake -DSOURCE=<tree> -DBUILD=<dir> -DCLANG=.. -DCLANGXX=.. -P build_fuzzers.cmake
# Configures the clang sub-build (only the libraries the fuzz targets need, no tests, no torch, no
# Pico firmware) and builds the fuzz targets into <dir>/bin. -fsanitize=fuzzer-no-link on every
# library gives libFuzzer coverage of the parsers themselves; ASan and UBSan come from
# PENSCRIPT_SANITIZE. -O1 with assertions kept: fast enough, and an assert is a finding.
set(parts "firmware/core;src/paths;src/ink;src/svg;src/machine;src/synth;src/text;src/merge;src/plot;fuzz")
execute_process(
  COMMAND ${CMAKE_COMMAND} -S ${SOURCE} -B ${BUILD} -G Ninja
          -DCMAKE_C_COMPILER=${CLANG} -DCMAKE_CXX_COMPILER=${CLANGXX}
          -DCMAKE_BUILD_TYPE=Fuzz "-DCMAKE_CXX_FLAGS_FUZZ=-O1 -g" "-DCMAKE_C_FLAGS_FUZZ=-O1 -g"
          -DCMAKE_CXX_FLAGS=-fsanitize=fuzzer-no-link
          -DCMAKE_RUNTIME_OUTPUT_DIRECTORY=${BUILD}/bin
          -DPENSCRIPT_FUZZ=ON -DPENSCRIPT_SANITIZE=ON -DPENSCRIPT_TORCH=OFF
          -DPENSCRIPT_FIRMWARE=OFF -DBUILD_TESTING=OFF "-DPENSCRIPT_ONLY=${parts}"
  RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "fuzz: configuring the clang build in ${BUILD} failed")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} --build ${BUILD} --target penscript_fuzzers -j2
                RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "fuzz: building the fuzz targets failed")
endif()
