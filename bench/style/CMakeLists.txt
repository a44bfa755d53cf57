# The personal-style benchmark (issue #7): style distance and CER before adaptation, with priming,
# after post-training, on held-out writers. Not a unit test: run bench/style/run.sh.
if(TARGET penscript_rnn_torch)
  add_library(style_measure style_measure.cpp)
  target_include_directories(style_measure PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(style_measure PUBLIC penscript_ink PRIVATE penscript_warnings)
  add_executable(style_bench style_bench.cpp)
  target_link_libraries(style_bench PRIVATE style_measure penscript_legibility penscript_rnn_torch
                                            penscript_corpus penscript_warnings)
  if(BUILD_TESTING)
    penscript_test(style_measure_tests SOURCES tests/style_measure_test.cpp LIBS style_measure)
  endif()
endif()
