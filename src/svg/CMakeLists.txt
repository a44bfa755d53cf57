# SVG read into strokes: the XML tree, path data, curve flattening, units, styles and the drawing
# reader. Below both the drawings (src/plot) and the stroke fonts (src/synth/font), which read SVG.
# XML comes from Expat (Debian's libexpat1-dev); the SVG geometry is our own.
find_package(EXPAT REQUIRED)

add_library(penscript_svg
  flatten.cpp affine.cpp curve_builder.cpp
  xml_tree.cpp svg_numbers.cpp svg_path.cpp svg_style.cpp svg_units.cpp svg_reader.cpp)
target_include_directories(penscript_svg PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(penscript_svg PUBLIC penscript_ink PRIVATE EXPAT::EXPAT penscript_warnings)

if(BUILD_TESTING)
  penscript_test(svg_tests
    SOURCES tests/flatten_test.cpp tests/affine_test.cpp tests/svg_path_test.cpp
            tests/svg_reader_test.cpp
    LIBS penscript_svg)
  target_compile_definitions(svg_tests PRIVATE PENSCRIPT_PLOT_DATA="${PROJECT_SOURCE_DIR}/tests/data/plot")
endif()
