find_package(PkgConfig REQUIRED)
pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)
find_package(SQLite3 REQUIRED)

# The parts of the server with no machine behind them: request guards, events, storage, the Z fit.
add_library(penscript_server_base http_guard.cpp event_hub.cpp store.cpp z_fit.cpp samples.cpp)
target_include_directories(penscript_server_base PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(penscript_server_base PUBLIC SQLite::SQLite3 penscript_machine Threads::Threads
                                            penscript_ink PRIVATE penscript_corpus
                                            nlohmann_json::nlohmann_json penscript_warnings)

if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/session.cpp)
  add_library(penscript_server server.cpp session.cpp drawing_library.cpp drawing_pages.cpp
                              styles.cpp adapt_job.cpp)
  target_link_libraries(penscript_server PUBLIC penscript_server_base PkgConfig::HTTPLIB
                        nlohmann_json::nlohmann_json penscript_link penscript_vm penscript_text
                        penscript_synth penscript_plot penscript_journal PRIVATE penscript_warnings)
endif()

if(BUILD_TESTING)
  penscript_test(server_base_tests SOURCES tests/http_guard_test.cpp tests/store_test.cpp
                 tests/z_fit_test.cpp tests/samples_test.cpp LIBS penscript_server_base)
  if(TARGET penscript_server)
    penscript_test(server_api_tests SOURCES tests/api_test.cpp tests/interrupted_test.cpp
                   LIBS penscript_server)
    penscript_test(server_drawing_tests SOURCES tests/drawing_api_test.cpp LIBS penscript_server)
    penscript_test(server_styles_api_tests SOURCES tests/styles_api_test.cpp LIBS penscript_server)
  endif()
  # Post-training from the Styles page on a tiny network. Not penscript_test(): libtorch's
  # process-lifetime allocations look like leaks to LeakSanitizer (src/synth/rnn/CMakeLists.txt),
  # so leak checks are off for this binary (and the penscript-torch it starts, which inherits the
  # environment), and it needs the source folder for its data folder. It links libtorch only to
  # write its tiny network; the server runs the training in penscript-torch, as `penscript serve`.
  if(TARGET penscript_server AND TARGET penscript_rnn_torch)
    add_executable(server_adapt_api_tests tests/adapt_api_test.cpp
                                          ${PROJECT_SOURCE_DIR}/src/synth/rnn/tests/asan_options.cpp)
    target_link_libraries(server_adapt_api_tests PRIVATE penscript_server penscript_rnn_torch
                                                         GTest::gtest_main penscript_warnings)
    add_dependencies(server_adapt_api_tests penscript-torch)
    target_compile_definitions(server_adapt_api_tests
                               PRIVATE PENSCRIPT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
    gtest_discover_tests(server_adapt_api_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit
                         ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0")
  endif()
endif()

# The browser tests: headless Debian Chromium (playwright-core) drives `penscript serve` on the VM.
# Each skips itself when chromium is missing.
find_program(PENSCRIPT_NODE node)
function(penscript_browser_test name file timeout)
  if(BUILD_TESTING AND PENSCRIPT_NODE AND TARGET penscript_server
     AND EXISTS ${PROJECT_SOURCE_DIR}/tests/browser/${file})
    add_test(NAME ${name} COMMAND ${PENSCRIPT_NODE} --test ${PROJECT_SOURCE_DIR}/tests/browser/${file}
             WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
    set_tests_properties(${name} PROPERTIES TIMEOUT ${timeout} ENVIRONMENT
                         "PENSCRIPT_BIN=${PROJECT_BINARY_DIR}/penscript;PENSCRIPT_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
  endif()
endfunction()
penscript_browser_test(browser_ui ui.test.mjs 300)
penscript_browser_test(browser_drawings drawings.test.mjs 300)

# The Styles page: its prompt lines cover every character (node only), capture in the browser, and
# post-training from it (needs the network).
if(BUILD_TESTING AND PENSCRIPT_NODE)
  add_test(NAME web_prompts COMMAND ${PENSCRIPT_NODE} --test
                                    ${PROJECT_SOURCE_DIR}/tests/browser/prompts.test.mjs)
endif()
penscript_browser_test(browser_capture capture.test.mjs 300)
if(TARGET penscript_rnn)
  penscript_browser_test(browser_adapt adapt.test.mjs 600)
endif()
