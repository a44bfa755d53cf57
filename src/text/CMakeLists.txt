# Text to lines and pages of ink (segmentation, width wrap, pages); any engine behind synth::Engine.
add_library(penscript_text segment.cpp page.cpp page_format.cpp layout.cpp)
target_include_directories(penscript_text PUBLIC ${PROJECT_SOURCE_DIR}/src)
# Only the Engine interface (synth/engine.h) is used; which engines exist is the app's choice.
target_link_libraries(penscript_text PUBLIC penscript_ink penscript_synth_engine PRIVATE penscript_warnings)

if(BUILD_TESTING)
  penscript_test(text_tests SOURCES tests/segment_test.cpp tests/layout_test.cpp tests/page_format_test.cpp
                 LIBS penscript_text)
endif()
