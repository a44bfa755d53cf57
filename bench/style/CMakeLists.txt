# The personal-style benchmark (issues #7, #20): style distance and CER before adaptation, with
# priming, a fitted style vector and post-training, on writers the network never trained on. Not a
# unit test: run bench/style/run.sh. style_bench itself reuses bench/humanlike's line features,
# defined after this directory, so its targets are in targets.cmake, included by bench/ after both.
add_library(style_measure style_measure.cpp)
target_include_directories(style_measure PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(style_measure PUBLIC penscript_ink PRIVATE penscript_warnings)
if(BUILD_TESTING)
  penscript_test(style_measure_tests SOURCES tests/style_measure_test.cpp LIBS style_measure)
endif()
