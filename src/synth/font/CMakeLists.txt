# The stroke-font handwriting engine: font readers, writers' styles, layout and pen timing.
add_library(penscript_font
  text_util.cpp svg_font.cpp jhf_font.cpp normalize.cpp font_library.cpp
  writer_style.cpp line_layout.cpp motion.cpp font_engine.cpp)
target_include_directories(penscript_font PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(penscript_font PUBLIC penscript_ink PRIVATE penscript_svg penscript_paths penscript_warnings)

if(BUILD_TESTING)
  penscript_test(font_tests
    SOURCES tests/font_reader_test.cpp tests/font_engine_test.cpp tests/motion_test.cpp
    LIBS penscript_font penscript_paths)
endif()
