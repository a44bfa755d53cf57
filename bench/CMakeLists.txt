# Benchmarks (issue 9): precision, speed, synthesis, job shaping and backlash on the virtual
# machine, for `penscript bench`. bench/legibility and bench/rnn belong to the font and network work.
foreach(sub legibility rnn style humanlike)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${sub}/CMakeLists.txt)
    add_subdirectory(${sub})
  endif()
endforeach()
# style_bench reuses bench/humanlike's features, so its targets come once both directories are read.
include(style/targets.cmake OPTIONAL)

# Streaming under injected faults (issue 10): the link and the VM only, for the fault tests too.
if(TARGET penscript_vm AND TARGET penscript_link)
  add_library(penscript_bench_faults faults.cpp faults_wall.cpp stroke_match.cpp)
  target_include_directories(penscript_bench_faults PUBLIC ${PROJECT_SOURCE_DIR}/src
                                                           ${PROJECT_SOURCE_DIR})
  target_link_libraries(penscript_bench_faults
    PUBLIC penscript_ink penscript_vm penscript_link penscript_machine nlohmann_json::nlohmann_json
    PRIVATE penscript_warnings)
  add_executable(faults_bench faults_main.cpp)
  target_link_libraries(faults_bench PRIVATE penscript_bench_faults penscript_warnings)
  # The same on the wall clock, over a pseudo-terminal (issue 23): `penscript bench faults --wall`.
  add_executable(faults_wall_bench faults_wall_main.cpp)
  target_link_libraries(faults_wall_bench PRIVATE penscript_bench_faults penscript_warnings)
endif()

# The fleet queue's claim rate with many workers (issue 24), on SQLite and PostgreSQL.
if(TARGET penscript_fleet)
  add_executable(queue_claims_bench queue_claims.cpp)
  target_compile_definitions(queue_claims_bench PRIVATE
    QUEUE_BENCH_TMP="${CMAKE_CURRENT_BINARY_DIR}/queue-bench"
    QUEUE_BENCH_PG_SCRIPT="${PROJECT_SOURCE_DIR}/src/fleet/tests/pg_server.sh")
  target_link_libraries(queue_claims_bench PRIVATE penscript_fleet Threads::Threads penscript_warnings)
endif()

# The benchmarks run the virtual machine; the deviation measure is ink's (src/ink/deviation.h).
if(TARGET penscript_vm AND TARGET penscript_link AND TARGET penscript_text AND TARGET penscript_synth
   AND TARGET penscript_journal)
  add_library(penscript_bench_lib vm_run.cpp pages.cpp svg_canvas.cpp shaping.cpp precision.cpp
                                  speed.cpp backlash.cpp synth_bench.cpp shaping_bench.cpp
                                  long_run.cpp startup.cpp)
  target_include_directories(penscript_bench_lib PUBLIC ${PROJECT_SOURCE_DIR}/src ${PROJECT_SOURCE_DIR})
  target_link_libraries(penscript_bench_lib
    PUBLIC penscript_ink penscript_vm penscript_link penscript_text penscript_synth
           penscript_machine penscript_bench_faults penscript_journal nlohmann_json::nlohmann_json
    PRIVATE penscript_warnings)
  # A drawing's precision (the test card, issue 12): the same measurement on an SVG or G-code file.
  if(TARGET penscript_plot)
    target_sources(penscript_bench_lib PRIVATE drawing_precision.cpp)
    target_link_libraries(penscript_bench_lib PUBLIC penscript_plot)
    target_compile_definitions(penscript_bench_lib PUBLIC PENSCRIPT_BENCH_HAS_PLOT=1)
  endif()
  # The long run without the whole penscript binary: long_bench [PAGES] prints its JSON.
  add_executable(long_bench long_main.cpp)
  target_link_libraries(long_bench PRIVATE penscript_bench_lib penscript_warnings)
endif()

if(BUILD_TESTING)
  if(TARGET penscript_bench_faults)
    penscript_test(fault_tests SOURCES tests/faults_test.cpp tests/stroke_match_test.cpp
                               tests/home_check_test.cpp
                   LIBS penscript_bench_faults)
  endif()
  if(TARGET penscript_bench_lib)
    penscript_test(bench_tests SOURCES tests/backlash_test.cpp tests/vm_run_test.cpp
                   LIBS penscript_bench_lib)
    # The headline targets of `penscript bench speed` on the whole A5 page (docs/benchmarks.md):
    # three simulated runs of the page, 12 s of CPU in the ASan build with the VM's and the
    # firmware's step loop at -O2 (60 s at -O0); label bench, and a timeout for a loaded machine.
    penscript_test(bench_speed_targets SOURCES tests/speed_targets_test.cpp
                   LIBS penscript_bench_lib LABELS bench TIMEOUT 600)
    if(TARGET penscript_plot)
      penscript_test(drawing_precision_tests SOURCES tests/drawing_precision_test.cpp
                     LIBS penscript_bench_lib)
      target_compile_definitions(drawing_precision_tests
        PRIVATE PENSCRIPT_PLOT_DATA="${PROJECT_SOURCE_DIR}/tests/data/plot")
    endif()
  endif()
  # The smoke test: `penscript bench speed --json --tiny` prints its keys, and the look-ahead
  # planner is no slower than stop-and-go (simulated times, not wall clock).
  if("apps/penscript" IN_LIST PENSCRIPT_PARTS AND TARGET penscript_bench_lib)
    add_test(NAME bench_speed_smoke
             COMMAND ${CMAKE_COMMAND} -DPENSCRIPT=$<TARGET_FILE:penscript>
                     -P ${CMAKE_CURRENT_SOURCE_DIR}/tests/speed_smoke.cmake)
    set_tests_properties(bench_speed_smoke PROPERTIES LABELS bench TIMEOUT 300)
  endif()
endif()
