# style_bench and its measures (bench/style/CMakeLists.txt says why this is a separate file):
# included from bench/CMakeLists.txt once bench/humanlike's humanlike_measure exists.
set(_style ${CMAKE_CURRENT_LIST_DIR})
if(TARGET humanlike_measure)
  # The feature union, the writers' kinds and the table: no network, so unit-tested alone.
  add_library(style_features ${_style}/style_features.cpp ${_style}/writer_kind.cpp)
  target_include_directories(style_features PUBLIC ${_style})
  target_link_libraries(style_features PUBLIC humanlike_measure PRIVATE penscript_warnings)
  if(BUILD_TESTING)
    penscript_test(style_features_tests SOURCES ${_style}/tests/style_features_test.cpp
                                                ${_style}/tests/writer_kind_test.cpp
                   LIBS style_features)
  endif()
endif()
if(TARGET penscript_rnn_torch AND TARGET style_features)
  add_executable(style_bench ${_style}/style_bench.cpp ${_style}/bench_args.cpp
                             ${_style}/bench_writer.cpp ${_style}/results.cpp ${_style}/writers.cpp)
  set_target_properties(style_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY
                                               ${CMAKE_CURRENT_BINARY_DIR}/style)
  target_link_libraries(style_bench PRIVATE style_features penscript_legibility penscript_rnn_torch
                                            penscript_corpus penscript_warnings)
endif()
