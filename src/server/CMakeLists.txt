find_package(PkgConfig REQUIRED)
pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)
find_package(SQLite3 REQUIRED)

# The parts of the server with no machine behind them: request guards, events, storage, the Z fit.
add_library(penscript_server_base http_guard.cpp access_token.cpp json_limits.cpp event_hub.cpp
                                  store.cpp z_fit.cpp samples.cpp)
target_include_directories(penscript_server_base PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(penscript_server_base PUBLIC SQLite::SQLite3 penscript_machine Threads::Threads
                                            penscript_ink PRIVATE penscript_corpus
                                            nlohmann_json::nlohmann_json penscript_warnings)

if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/session.cpp)
  add_library(penscript_server server.cpp request_policy.cpp http_json.cpp session.cpp job_plan.cpp
                              job_worker.cpp machine_control.cpp z_fit_api.cpp drawing_library.cpp
                              drawing_pages.cpp styles.cpp adapt_job.cpp queue_api.cpp
                              queue_merge_request.cpp preview_supersession.cpp)
  target_link_libraries(penscript_server PUBLIC penscript_server_base PkgConfig::HTTPLIB
                        nlohmann_json::nlohmann_json penscript_link penscript_vm penscript_text
                        penscript_synth penscript_plot penscript_journal penscript_pipeline
                        penscript_paths penscript_fleet_merge
                        PRIVATE penscript_warnings)
  # The whole-request deadline on every connection (deadline_server.h).
  target_sources(penscript_server PRIVATE request_deadline.cpp deadline_stream.cpp
                                          deadline_server.cpp)
endif()

if(BUILD_TESTING)
  penscript_test(server_base_tests SOURCES tests/http_guard_test.cpp tests/store_test.cpp
                 tests/z_fit_test.cpp tests/samples_test.cpp tests/secret_and_json_test.cpp
                 LIBS penscript_server_base)
  if(TARGET penscript_server)
    penscript_test(server_api_tests SOURCES tests/api_test.cpp tests/interrupted_test.cpp
                   tests/request_policy_test.cpp LIBS penscript_server)
    penscript_test(server_deadline_tests SOURCES tests/request_deadline_test.cpp
                   tests/deadline_stream_test.cpp LIBS penscript_server)
    penscript_test(server_drawing_tests SOURCES tests/drawing_api_test.cpp LIBS penscript_server)
    penscript_test(server_queue_api_tests SOURCES tests/queue_api_test.cpp LIBS penscript_server)
    penscript_test(server_styles_api_tests SOURCES tests/styles_api_test.cpp LIBS penscript_server)
    if(TARGET penscript_rnn)  # supersession is tested on the network's seconds of sampling
      penscript_test(server_preview_tests SOURCES tests/preview_supersede_test.cpp
                     tests/preview_supersession_test.cpp LIBS penscript_server)
    endif()
    # Whether the server must offer the network: a build with it that does not is a failure.
    if(TARGET penscript_rnn)
      target_compile_definitions(server_styles_api_tests PRIVATE PENSCRIPT_TEST_HAS_RNN=1)
    endif()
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
# Without Chromium each skips itself, reported by CTest as skipped, or fails where every test tool
# is required (cmake/test_tools.cmake); without node the test stands in for itself the same way.
find_program(PENSCRIPT_NODE node)
function(penscript_node_test name file timeout)
  if(NOT BUILD_TESTING)
    return()
  endif()
  if(NOT EXISTS ${PROJECT_SOURCE_DIR}/tests/browser/${file})
    message(FATAL_ERROR "${name}: tests/browser/${file} does not exist")
  endif()
  if(NOT PENSCRIPT_NODE)
    penscript_tool_missing_test(NAME ${name} TOOL node HINT "scripts/setup.sh installs nodejs")
    return()
  endif()
  add_test(NAME ${name}
           COMMAND ${PENSCRIPT_NODE} --test --test-reporter=tap
                   ${PROJECT_SOURCE_DIR}/tests/browser/${file}
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(${name} PROPERTIES TIMEOUT ${timeout}
    SKIP_REGULAR_EXPRESSION "${PENSCRIPT_NODE_SKIP_REGEX}"
    ENVIRONMENT "PENSCRIPT_BIN=${PROJECT_BINARY_DIR}/penscript;PENSCRIPT_SOURCE_DIR=${PROJECT_SOURCE_DIR};${PENSCRIPT_TEST_TOOLS_ENV}")
endfunction()
function(penscript_browser_test name file timeout)
  if(TARGET penscript_server)
    penscript_node_test(${name} ${file} ${timeout})
  endif()
endfunction()
penscript_browser_test(browser_ui ui.test.mjs 300)
penscript_browser_test(browser_drawings drawings.test.mjs 300)
penscript_browser_test(browser_queue queue.test.mjs 480)

# The Styles page: its prompt lines cover every character (node only), capture in the browser, and
# post-training from it (needs the network).
penscript_node_test(web_prompts prompts.test.mjs 60)
penscript_browser_test(browser_capture capture.test.mjs 300)
if(TARGET penscript_rnn)
  penscript_browser_test(browser_adapt adapt.test.mjs 600)
endif()

# The security tests (issue 21, tests/security): attacks against a real `penscript serve`, on raw
# sockets and from a Chromium page on another port. They fail, never skip, when node or Chromium
# is missing.
function(penscript_security_test name file timeout)
  if(NOT (BUILD_TESTING AND TARGET penscript_server))
    return()
  endif()
  if(PENSCRIPT_NODE)
    add_test(NAME ${name} COMMAND ${PENSCRIPT_NODE} --test ${PROJECT_SOURCE_DIR}/tests/security/${file}
             WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  else()
    add_test(NAME ${name} COMMAND ${CMAKE_COMMAND} -E false)
  endif()
  set_tests_properties(${name} PROPERTIES TIMEOUT ${timeout} LABELS security ENVIRONMENT
                       "PENSCRIPT_BIN=${PROJECT_BINARY_DIR}/penscript")
endfunction()
penscript_security_test(security_requests requests.test.mjs 180)
penscript_security_test(security_starvation starvation.test.mjs 180)
penscript_security_test(security_trickle trickle.test.mjs 180)
penscript_security_test(security_cross_site cross_site.test.mjs 240)
if(TARGET penscript_rnn)  # the network's long previews
  penscript_security_test(security_previews previews.test.mjs 600)
endif()
