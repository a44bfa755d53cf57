# The job journal (SQLite): every job sent, with its progress, so an interrupted one can be resumed.
find_package(SQLite3 REQUIRED)
add_library(penscript_journal journal.cpp progress_writer.cpp resume_check.cpp)
target_include_directories(penscript_journal PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(penscript_journal PUBLIC penscript_machine penscript_paths SQLite::SQLite3 nlohmann_json::nlohmann_json
                                        PRIVATE penscript_warnings)

if(BUILD_TESTING)
  penscript_test(journal_tests SOURCES tests/journal_test.cpp LIBS penscript_journal)
endif()
