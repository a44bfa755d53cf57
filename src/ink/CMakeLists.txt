add_library(penscript_ink ink.cpp ink_json.cpp ink_svg.cpp simplify.cpp deviation.cpp resample.cpp)
target_include_directories(penscript_ink PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(penscript_ink PUBLIC nlohmann_json::nlohmann_json PRIVATE penscript_warnings)

if(BUILD_TESTING)
  penscript_test(ink_tests SOURCES tests/ink_test.cpp tests/simplify_test.cpp tests/deviation_test.cpp
                 tests/resample_test.cpp
                 LIBS penscript_ink)
endif()
