# The job queue a fleet of machines shares (issue 24): SQLite for one computer, PostgreSQL for
# several, behind one interface (queue.h).
find_package(SQLite3 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(PQXX REQUIRED IMPORTED_TARGET libpqxx)
add_library(penscript_fleet open_queue.cpp states.cpp schema.cpp sql_queue.cpp sqlite_db.cpp
                            postgres_db.cpp batch_files.cpp queue_view.cpp)
target_include_directories(penscript_fleet PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(penscript_fleet PUBLIC nlohmann_json::nlohmann_json
                                      PRIVATE SQLite::SQLite3 PkgConfig::PQXX penscript_paths
                                              penscript_warnings)

# In the sanitizer build, LeakSanitizer is told of libpqxx 6.4.5's leak on a lost connection
# (lsan_suppressions.cpp), for penscript and the tests that restart a server under it.
add_library(penscript_fleet_lsan OBJECT lsan_suppressions.cpp)
target_link_libraries(penscript_fleet_lsan PRIVATE penscript_warnings)

# The worker: a machine's loop over the queue, writing each job through the job pipeline.
add_library(penscript_fleet_worker document_pages.cpp worker.cpp)
target_include_directories(penscript_fleet_worker PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(penscript_fleet_worker PUBLIC penscript_fleet penscript_pipeline penscript_merge
                                             PRIVATE penscript_warnings)

# A mail merge checked and made into one batch of jobs (`queue add --template`, the web Queue page).
add_library(penscript_fleet_merge merge_jobs.cpp)
target_include_directories(penscript_fleet_merge PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(penscript_fleet_merge PUBLIC penscript_fleet penscript_merge penscript_machine
                                            PRIVATE penscript_warnings)

if(BUILD_TESTING)
  penscript_test(fleet_merge_tests SOURCES tests/merge_jobs_test.cpp
                 LIBS penscript_fleet_merge penscript_synth)
  # PostgreSQL's server programs, for a throwaway server per test run: Debian's, never another
  # pg_ctl found first on the PATH.
  file(GLOB penscript_pg_initdbs /usr/lib/postgresql/*/bin/initdb)
  list(SORT penscript_pg_initdbs COMPARE NATURAL)
  list(POP_BACK penscript_pg_initdbs penscript_pg_initdb)
  set(pg_dir ${CMAKE_CURRENT_BINARY_DIR}/pg-fixture)
  set(pg_script ${CMAKE_CURRENT_SOURCE_DIR}/tests/pg_server.sh)

  # The two stores the tests run on (backends.h), for the fleet's tests and the end-to-end ones
  # (tests/e2e/fleet_batch.cmake), which start their PostgreSQL servers with the same script.
  add_library(penscript_fleet_test_backends STATIC tests/backends.cpp)
  target_include_directories(penscript_fleet_test_backends PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/tests)
  target_compile_definitions(penscript_fleet_test_backends PRIVATE FLEET_PG_DIR="${pg_dir}"
                             FLEET_PG_SCRIPT="${pg_script}"
                             FLEET_TEST_TMP="${CMAKE_CURRENT_BINARY_DIR}/tmp")
  target_link_libraries(penscript_fleet_test_backends PRIVATE SQLite::SQLite3 PkgConfig::PQXX
                                                              penscript_warnings)

  set(fleet_test_sources tests/queue_test.cpp tests/sqlite_queue_test.cpp
                         tests/postgres_restart_test.cpp tests/batch_files_test.cpp
                         tests/queue_view_test.cpp)
  foreach(src IN LISTS fleet_test_sources)
    if(NOT EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${src})
      message(FATAL_ERROR "fleet_tests: ${src} does not exist")
    endif()
  endforeach()
  add_executable(fleet_tests ${fleet_test_sources})
  target_compile_definitions(fleet_tests PRIVATE FLEET_PG_DIR="${pg_dir}"
                                                 FLEET_PG_SCRIPT="${pg_script}"
                                                 FLEET_TEST_TMP="${CMAKE_CURRENT_BINARY_DIR}/tmp")
  target_link_libraries(fleet_tests PRIVATE penscript_fleet penscript_fleet_test_backends
                                            penscript_fleet_lsan
                                            SQLite::SQLite3 PkgConfig::PQXX
                                            GTest::gtest_main GTest::gmock Threads::Threads
                                            penscript_warnings)
  # The same cases on both stores; the PostgreSQL ones need the server the fixture starts.
  gtest_discover_tests(fleet_tests TEST_FILTER "-Postgres*" DISCOVERY_TIMEOUT 60
                       PROPERTIES LABELS fleet ENVIRONMENT "${PENSCRIPT_TEST_TOOLS_ENV}")
  # The worker's own loop, on the in-process virtual machine and a queue that goes away on cue.
  if(TARGET penscript_vm)
    add_executable(fleet_worker_tests tests/worker_queue_lost_test.cpp)
    target_compile_definitions(fleet_worker_tests PRIVATE
                               FLEET_TEST_TMP="${CMAKE_CURRENT_BINARY_DIR}/tmp")
    target_link_libraries(fleet_worker_tests PRIVATE penscript_fleet_worker penscript_vm
                                                     GTest::gtest_main GTest::gmock penscript_warnings)
    gtest_discover_tests(fleet_worker_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS fleet)
  endif()
  if(penscript_pg_initdb)
    get_filename_component(pg_bin ${penscript_pg_initdb} DIRECTORY)
    add_test(NAME fleet_postgres_start COMMAND bash ${pg_script} start ${pg_dir} ${pg_bin})
    add_test(NAME fleet_postgres_stop COMMAND bash ${pg_script} destroy ${pg_dir} ${pg_bin})
    set_tests_properties(fleet_postgres_start PROPERTIES FIXTURES_SETUP fleet_postgres LABELS fleet)
    set_tests_properties(fleet_postgres_stop PROPERTIES FIXTURES_CLEANUP fleet_postgres LABELS fleet)
    gtest_discover_tests(fleet_tests TEST_FILTER "Postgres*" DISCOVERY_TIMEOUT 60
                         PROPERTIES LABELS fleet FIXTURES_REQUIRED fleet_postgres
                                    ENVIRONMENT "${PENSCRIPT_TEST_TOOLS_ENV}")
  else()
    penscript_tool_missing_test(NAME fleet_postgres_tests TOOL "PostgreSQL server (initdb)"
                                HINT "apt-get install postgresql" LABELS fleet)
  endif()
endif()
