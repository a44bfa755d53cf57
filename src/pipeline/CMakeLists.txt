# One job pipeline: text -> pages of ink -> jobs with their machine time (planning), and jobs ->
# the machine with the journal, progress, stop and the home check (running), for every command
# and the server alike.
add_library(penscript_pipeline pages.cpp page_job.cpp document.cpp run.cpp resume_jobs.cpp
                                  block_writer.cpp)
target_include_directories(penscript_pipeline PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(penscript_pipeline PUBLIC penscript_text penscript_machine penscript_link
                      penscript_journal penscript_synth penscript_plot PRIVATE nlohmann_json::nlohmann_json penscript_warnings)

if(BUILD_TESTING AND TARGET penscript_vm)
  penscript_test(pipeline_tests SOURCES tests/plan_test.cpp tests/run_test.cpp
                 LIBS penscript_pipeline penscript_vm)
endif()
