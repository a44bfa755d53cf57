# Human-likeness and legibility of network models and the font engine against people's own lines
# (issue 19): feature distributions, a classifier two-sample test, Tesseract CER on new sentences.
# Not a unit test: run bench/humanlike/run.sh. The features and the classifier are unit-tested.
if(TARGET penscript_rnn AND TARGET penscript_synth AND TARGET style_measure
   AND TARGET penscript_legibility)
  find_package(Eigen3 3.4 REQUIRED NO_MODULE)
  add_library(humanlike_measure line_features.cpp classifier.cpp compare.cpp eval_set.cpp)
  target_include_directories(humanlike_measure PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(humanlike_measure PUBLIC style_measure penscript_font
                                          PRIVATE Eigen3::Eigen penscript_warnings)
  add_executable(humanlike_bench humanlike_bench.cpp lines.cpp sources.cpp figure.cpp report.cpp)
  target_link_libraries(humanlike_bench PRIVATE humanlike_measure penscript_legibility penscript_rnn
                                                penscript_corpus penscript_synth penscript_warnings)
  target_compile_definitions(humanlike_bench
    PRIVATE HUMANLIKE_SENTENCES="${CMAKE_CURRENT_SOURCE_DIR}/eval_sentences.txt")
  if(BUILD_TESTING)
    penscript_test(humanlike_tests SOURCES tests/line_features_test.cpp tests/classifier_test.cpp
                                           tests/eval_set_test.cpp tests/compare_test.cpp
                   LIBS humanlike_measure)
  endif()
endif()
