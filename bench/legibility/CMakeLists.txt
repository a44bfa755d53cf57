# The legibility benchmark (Tesseract CER per font, variation off and on) and corpus speed.
# Not a unit test: run it with bench/legibility/run.sh.

# The one rendering and OCR every CER figure uses (this benchmark, bench/rnn, and any other).
add_library(penscript_legibility ocr.cpp)
target_include_directories(penscript_legibility PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(penscript_legibility PUBLIC penscript_ink PRIVATE penscript_warnings)

if(TARGET penscript_corpus)
  add_executable(legibility_bench legibility.cpp)
  target_link_libraries(legibility_bench PRIVATE penscript_legibility penscript_corpus penscript_font
                                                 penscript_warnings)
endif()
if(BUILD_TESTING)
  penscript_test(cer_tests SOURCES tests/cer_test.cpp tests/ocr_test.cpp LIBS penscript_legibility)
endif()
