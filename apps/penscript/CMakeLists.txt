# The penscript command. Every cmd_*.cpp in this folder is one subcommand; each links what it needs
# through the libraries below (the ones that exist yet).
file(GLOB PENSCRIPT_COMMAND_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cmd_*.cpp)
# What several commands share for a person: reading the text, the engine options, the output
# files, write's console.
add_executable(penscript main.cpp engine_options.cpp ${PENSCRIPT_COMMAND_SOURCES} machine_args.cpp
                         output_files.cpp write_console.cpp write_vm.cpp)
target_compile_definitions(penscript PRIVATE PENSCRIPT_VERSION="${PROJECT_VERSION}")
target_include_directories(penscript PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/src
                                              ${PROJECT_SOURCE_DIR})
target_link_libraries(penscript PRIVATE CLI11::CLI11 penscript_warnings Threads::Threads)
foreach(lib penscript_ink penscript_text penscript_merge penscript_synth penscript_font penscript_corpus penscript_rnn penscript_machine penscript_journal
            penscript_link penscript_vm penscript_plot penscript_pipeline penscript_server penscript_fleet penscript_fleet_worker penscript_fleet_merge penscript_firmware_core
            penscript_bench_lib)
  if(TARGET ${lib})
    target_link_libraries(penscript PRIVATE ${lib})
  endif()
endforeach()
# A worker whose PostgreSQL server restarts meets libpqxx 6.4.5's known leak (src/fleet).
if(PENSCRIPT_SANITIZE AND TARGET penscript_fleet_lsan)
  target_link_libraries(penscript PRIVATE penscript_fleet_lsan)
endif()
# Put the binary at the top of the build folder, where the README's commands look for it.
set_target_properties(penscript PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})

# penscript-torch: the commands that need libtorch (train, adapt, and adapt-job for the web
# server's Adapt button), beside penscript, which execs or runs it (cmd_torch.cpp,
# src/synth/rnn/torch_helper.h). penscript itself never links libtorch, so it starts in tens of
# milliseconds (`penscript bench startup`, docs/benchmarks.md). Its main() is penscript's.
if(TARGET penscript_rnn_torch)
  file(GLOB PENSCRIPT_TORCH_COMMAND_SOURCES CONFIGURE_DEPENDS
       ${CMAKE_CURRENT_SOURCE_DIR}/torch/cmd_*.cpp)
  add_executable(penscript-torch main.cpp ${PENSCRIPT_TORCH_COMMAND_SOURCES})
  target_compile_definitions(penscript-torch PRIVATE PENSCRIPT_VERSION="${PROJECT_VERSION}")
  target_include_directories(penscript-torch PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}
                                                     ${PROJECT_SOURCE_DIR}/src ${PROJECT_SOURCE_DIR})
  target_link_libraries(penscript-torch PRIVATE CLI11::CLI11 penscript_rnn_torch penscript_warnings
                                                Threads::Threads)
  if(TARGET penscript_server_base)  # `penscript adapt --db`: the web UI's stored lines
    target_link_libraries(penscript-torch PRIVATE penscript_server_base)
  endif()
  set_target_properties(penscript-torch PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
  # Building penscript builds what `penscript train` runs.
  add_dependencies(penscript penscript-torch)
endif()

if(BUILD_TESTING)
  # The engine options every writing command shares (engine_options.h).
  penscript_test(engine_options_tests SOURCES tests/engine_options_test.cpp engine_options.cpp
                 LIBS CLI11::CLI11 penscript_synth)
  target_include_directories(engine_options_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
endif()
