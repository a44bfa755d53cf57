# The handwriting network (Graves 2013): Eigen samples it (penscript_rnn, in every penscript
# command), libtorch trains it (penscript_rnn_torch: trainer.cpp, the only file that includes
# torch, and adapt.cpp). Only the penscript-torch helper (apps/penscript/torch), the tests and the
# benchmarks that train link libtorch, so that `penscript --help` does not load its 289 libraries.
find_package(Torch REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)

add_library(penscript_rnn model_file.cpp network_shape.cpp dataset.cpp corpus_lines.cpp sampler.cpp
                         rehearsal.cpp resampling.cpp line_ink.cpp line_pieces.cpp
                         style.cpp style_file.cpp style_sample.cpp
                         adapt_options.cpp adapt_wire.cpp adapt_process.cpp torch_helper.cpp
                         rnn_engine.cpp style_inputs.cpp symbol_fallback.cpp line_plan.cpp)
target_include_directories(penscript_rnn PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(penscript_rnn PUBLIC penscript_ink penscript_corpus
                                           nlohmann_json::nlohmann_json
                                    PRIVATE Eigen3::Eigen penscript_paths penscript_warnings)
# Where penscript-torch is when it is neither named by PENSCRIPT_TORCH_HELPER nor beside the
# running executable (a test binary in a subfolder of the build): torch_helper.h.
target_compile_definitions(penscript_rnn
                           PRIVATE PENSCRIPT_TORCH_HELPER_BUILT="${PROJECT_BINARY_DIR}/penscript-torch")

add_library(penscript_rnn_torch trainer.cpp adapt.cpp)
target_link_libraries(penscript_rnn_torch PUBLIC penscript_rnn
                                          PRIVATE ${TORCH_LIBRARIES} penscript_warnings)
# The sampler is Eigen arithmetic, some 20x slower unoptimised: in the Debug (test) build it is
# still compiled with -O2 (sanitizers stay on), so tests and the web UI's Write can use the
# network as the default engine without minutes per page.
if(CMAKE_BUILD_TYPE STREQUAL "Debug")
  set_source_files_properties(sampler.cpp PROPERTIES COMPILE_OPTIONS "-O2")
endif()
# Code that uses the network (the server's Adapt button, cmd_torch.cpp) is compiled only when it is
# in the build, and with it the penscript-torch helper.
target_compile_definitions(penscript_rnn PUBLIC PENSCRIPT_RNN_HAVE_CORPUS)

if(BUILD_TESTING)
  file(GLOB RNN_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tests/*_test.cpp)
  if(RNN_TEST_SOURCES)
    # Not penscript_test(): these tests need an environment. libtorch keeps allocations alive until
    # exit (thread pools, operator registries) that LeakSanitizer reports as leaks in the ASan build;
    # they are not ours, so leak checks are off for this binary (also in tests/asan_options.cpp,
    # which covers gtest's discovery run at build time).
    add_executable(rnn_tests ${RNN_TEST_SOURCES} tests/asan_options.cpp)
    target_link_libraries(rnn_tests PRIVATE penscript_rnn_torch GTest::gtest_main GTest::gmock
                                            penscript_warnings)
    gtest_discover_tests(rnn_tests DISCOVERY_TIMEOUT 60
                         PROPERTIES LABELS unit ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0")
  endif()
endif()
