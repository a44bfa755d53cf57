# Drawings beside the handwriting: SVG (src/svg) and G-code read into ink, path ordering, page
# composition.
add_library(penscript_plot
  path_order.cpp gcode_reader.cpp drawing_file.cpp placement.cpp drawing_page.cpp page_json.cpp)
target_include_directories(penscript_plot PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(penscript_plot PUBLIC penscript_svg penscript_ink nlohmann_json::nlohmann_json
                      PRIVATE penscript_warnings)

if(BUILD_TESTING)
  penscript_test(plot_tests
    SOURCES tests/gcode_reader_test.cpp tests/path_order_test.cpp tests/drawing_page_test.cpp
    LIBS penscript_plot)
  target_compile_definitions(plot_tests PRIVATE PENSCRIPT_PLOT_DATA="${PROJECT_SOURCE_DIR}/tests/data/plot")
endif()
