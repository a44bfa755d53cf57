# Mail merge: CSV data and templates into documents (one letter each, with its own seed), their
# JSON for a queue, and each written as ink on its card or envelope by the text layout.
add_library(penscript_merge csv.cpp template.cpp document.cpp merge.cpp letter.cpp)
target_include_directories(penscript_merge PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(penscript_merge PUBLIC penscript_text penscript_ink nlohmann_json::nlohmann_json
                      PRIVATE penscript_warnings)

if(BUILD_TESTING)
  penscript_test(merge_tests SOURCES tests/csv_test.cpp tests/template_test.cpp tests/merge_test.cpp
                 tests/document_test.cpp tests/letter_test.cpp
                 LIBS penscript_merge penscript_font)
endif()
