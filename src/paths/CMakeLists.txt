# Where the shipped data is found (data_dir.h): the lowest host library, used by machine and synth.
add_library(penscript_paths data_dir.cpp user_data.cpp)
target_include_directories(penscript_paths PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_compile_definitions(penscript_paths PRIVATE PENSCRIPT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(penscript_paths PRIVATE penscript_warnings)

if(BUILD_TESTING)
  penscript_test(paths_tests SOURCES tests/data_dir_test.cpp tests/user_data_test.cpp
                 LIBS penscript_paths)
endif()
