# Handwriting engines: each in its own folder and library; penscript_synth is the registry over them.

# The Engine interface alone (engine.h, header-only), for a stage that writes through any engine
# without choosing one (src/text).
add_library(penscript_synth_engine INTERFACE)
target_include_directories(penscript_synth_engine INTERFACE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(penscript_synth_engine INTERFACE penscript_ink)

foreach(engine font corpus rnn)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${engine}/CMakeLists.txt)
    if(engine STREQUAL "rnn" AND NOT PENSCRIPT_TORCH)
      continue()
    endif()
    add_subdirectory(${engine})
  endif()
endforeach()

add_library(penscript_synth engines.cpp caching_engine.cpp)
target_include_directories(penscript_synth PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(penscript_synth PUBLIC penscript_synth_engine PRIVATE penscript_warnings)
if(TARGET penscript_font)
  target_compile_definitions(penscript_synth PRIVATE PENSCRIPT_HAVE_FONT)
  target_link_libraries(penscript_synth PUBLIC penscript_font)
endif()
if(TARGET penscript_rnn)
  target_compile_definitions(penscript_synth PRIVATE PENSCRIPT_HAVE_RNN)
  target_link_libraries(penscript_synth PUBLIC penscript_rnn)
endif()

# The engine used without --engine: the network, since its CER at the default bias and style is
# within 1.5x the font engine's (bash bench/rnn/run.sh; docs/training.md). Tests that write
# without --engine (tests/e2e/write_*, the server's and browser tests) run the network; `font`
# remains for builds without libtorch.
set(PENSCRIPT_DEFAULT_ENGINE "rnn" CACHE STRING "handwriting engine used without --engine: font or rnn")
set_property(CACHE PENSCRIPT_DEFAULT_ENGINE PROPERTY STRINGS font rnn)
if(NOT PENSCRIPT_DEFAULT_ENGINE MATCHES "^(font|rnn)$")
  message(FATAL_ERROR "PENSCRIPT_DEFAULT_ENGINE must be font or rnn, not '${PENSCRIPT_DEFAULT_ENGINE}'")
endif()
if(PENSCRIPT_DEFAULT_ENGINE STREQUAL "rnn")
  if(TARGET penscript_rnn)
    target_compile_definitions(penscript_synth PRIVATE PENSCRIPT_RNN_IS_DEFAULT)
  else()
    message(WARNING "PENSCRIPT_DEFAULT_ENGINE=rnn needs the network (PENSCRIPT_TORCH); using font")
  endif()
endif()

if(BUILD_TESTING)
  penscript_test(synth_tests SOURCES tests/caching_engine_test.cpp LIBS penscript_synth)
endif()
