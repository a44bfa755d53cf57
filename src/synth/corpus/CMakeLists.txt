# The training corpus: JSON Lines records of text and ink, its generator, and readers for real
# online handwriting (IAM-OnDB XML, UNIPEN, the project's ink JSON).
add_library(penscript_corpus corpus.cpp iam_ondb.cpp normalize.cpp text_gen.cpp generate.cpp
  detokenize.cpp unipen.cpp unipen_lines.cpp unipen_corpus.cpp unipen_sheet.cpp)
target_include_directories(penscript_corpus PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(penscript_corpus PUBLIC penscript_font penscript_ink penscript_svg nlohmann_json::nlohmann_json
                                       PRIVATE penscript_warnings)

if(BUILD_TESTING)
  penscript_test(corpus_tests SOURCES tests/corpus_test.cpp tests/text_gen_test.cpp tests/unipen_test.cpp
                LIBS penscript_corpus)
endif()
