# Parametric CAD of the machine's printed parts (OpenSCAD) and its checks, label "cad":
#  - every part renders without an OpenSCAD warning, is a closed manifold and fits the bed;
#  - the CAD parameters equal profiles/default.json (steps per mm, travel, the nut stays on the
#    thread over the whole travel);
#  - the nut clears the screw by the clearance, the motor shaft and the hex tips fit the coupler.
# Targets outside the default build: hardware_stl (all STLs into <build>/hardware/stl) and
# hardware_images (the pictures in docs/images/hardware-*.png; needs xvfb-run without a display).

add_library(hardware_cad STATIC tools/stl_mesh.cpp tools/echo_file.cpp tools/fit_geometry.cpp tools/checks.cpp)
target_include_directories(hardware_cad PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/tools)
target_link_libraries(hardware_cad PUBLIC nlohmann_json::nlohmann_json PRIVATE penscript_warnings)

add_executable(stl_check tools/stl_check_main.cpp)
target_link_libraries(stl_check PRIVATE hardware_cad penscript_warnings)
add_executable(cad_check tools/cad_check_main.cpp)
target_link_libraries(cad_check PRIVATE hardware_cad penscript_warnings)

penscript_test(hardware_tools_test
  SOURCES tests/stl_mesh_test.cpp tests/echo_file_test.cpp tests/fit_geometry_test.cpp tests/checks_test.cpp
  LIBS hardware_cad)
if(TARGET hardware_tools_test)
  target_compile_definitions(hardware_tools_test PRIVATE HARDWARE_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/tests/data")
endif()

# The part list lives in parts.scad (part_names); read it so the two never drift apart.
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/parts.scad parts_text)
string(REGEX MATCH "part_names = \\[[^]]*\\]" names_block "${parts_text}")
string(REGEX MATCHALL "\"[a-z0-9_]+\"" quoted "${names_block}")
set(HARDWARE_PARTS)
foreach(q IN LISTS quoted)
  string(REPLACE "\"" "" name ${q})
  list(APPEND HARDWARE_PARTS ${name})
endforeach()
list(LENGTH HARDWARE_PARTS part_count)
if(part_count LESS 10)
  message(FATAL_ERROR "hardware: could not read part_names from parts.scad")
endif()

find_program(OPENSCAD_EXECUTABLE openscad)
find_program(XVFB_RUN_EXECUTABLE xvfb-run)
set(run ${CMAKE_CURRENT_SOURCE_DIR}/cmake/run_openscad.cmake)
set(scad_dir ${CMAKE_CURRENT_SOURCE_DIR})
file(GLOB_RECURSE scad_sources CONFIGURE_DEPENDS ${scad_dir}/*.scad)
set(profile ${CMAKE_SOURCE_DIR}/profiles/default.json)

if(NOT OPENSCAD_EXECUTABLE)
  # Skipped, or failed where every test tool is required (cmake/test_tools.cmake).
  penscript_tool_missing_test(NAME cad_openscad_missing TOOL openscad LABELS cad
                              HINT "scripts/setup.sh installs it")
  return()
endif()

# ---- Tests -------------------------------------------------------------------------------------
set(test_out ${CMAKE_CURRENT_BINARY_DIR}/test-out)
foreach(part IN LISTS HARDWARE_PARTS)
  add_test(NAME cad_part_${part}
    COMMAND ${CMAKE_COMMAND} -DOPENSCAD=${OPENSCAD_EXECUTABLE} -DSCAD=${scad_dir}/parts.scad -DPART=${part}
            -DOUT=${test_out}/${part}.stl "-DCHECK=$<TARGET_FILE:stl_check>|--bed|220,220,250" -P ${run})
  set_tests_properties(cad_part_${part} PROPERTIES LABELS cad TIMEOUT 120)
endforeach()
add_test(NAME cad_profile_matches_params
  COMMAND ${CMAKE_COMMAND} -DOPENSCAD=${OPENSCAD_EXECUTABLE} -DSCAD=${scad_dir}/checks/params_echo.scad
          -DOUT=${test_out}/params.echo "-DCHECK=$<TARGET_FILE:cad_check>|profile" -DCHECK_AFTER=${profile} -P ${run})
add_test(NAME cad_fit
  COMMAND ${CMAKE_COMMAND} -DOPENSCAD=${OPENSCAD_EXECUTABLE} -DSCAD=${scad_dir}/checks/fit_echo.scad
          -DOUT=${test_out}/fit.echo "-DCHECK=$<TARGET_FILE:cad_check>|fit" -P ${run})
# The assembly is evaluated (every module, every placement) without rendering it.
add_test(NAME cad_assembly_evaluates
  COMMAND ${CMAKE_COMMAND} -DOPENSCAD=${OPENSCAD_EXECUTABLE} -DSCAD=${scad_dir}/assembly.scad
          -DOUT=${test_out}/assembly.echo -P ${run})
set_tests_properties(cad_profile_matches_params cad_fit cad_assembly_evaluates PROPERTIES LABELS cad TIMEOUT 120)
# The warning check itself: a file that uses an undefined variable renders (OpenSCAD exits 0), and
# run_openscad.cmake must refuse it for its warning; a failure for any other reason fails the test.
add_test(NAME cad_warnings_fail_the_build
  COMMAND ${CMAKE_COMMAND} -DRUN=${run} -DOPENSCAD=${OPENSCAD_EXECUTABLE}
          -DSCAD=${scad_dir}/tests/data/warns.scad -DOUT=${test_out}/warns.stl
          "-DEXPECT=WARNING: Ignoring unknown variable 'size_that_is_not_defined'"
          -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/expect_refusal.cmake)
set_tests_properties(cad_warnings_fail_the_build PROPERTIES LABELS cad TIMEOUT 60)

# ---- hardware_stl: every part as STL, then the checker over all of them -------------------------
set(stl_dir ${CMAKE_CURRENT_BINARY_DIR}/stl)
set(stl_files)
foreach(part IN LISTS HARDWARE_PARTS)
  add_custom_command(OUTPUT ${stl_dir}/${part}.stl
    COMMAND ${CMAKE_COMMAND} -DOPENSCAD=${OPENSCAD_EXECUTABLE} -DSCAD=${scad_dir}/parts.scad -DPART=${part}
            -DOUT=${stl_dir}/${part}.stl -P ${run}
    DEPENDS ${scad_sources} ${run}
    COMMENT "OpenSCAD: ${part}.stl" VERBATIM)
  list(APPEND stl_files ${stl_dir}/${part}.stl)
endforeach()
add_custom_target(hardware_stl
  COMMAND stl_check --bed 220,220,250 ${stl_files}
  DEPENDS ${stl_files} stl_check
  COMMENT "Checking the STLs in ${stl_dir}" VERBATIM)

# ---- hardware_images: the pictures for docs/hardware.md ------------------------------------------
set(img_dir ${CMAKE_SOURCE_DIR}/docs/images)
set(images)
set(common "--colorscheme=Tomorrow|--projection=p")
# name | view | pen position | camera (centre x,y,z, rotation x,y,z, distance) | size
set(image_specs
  "assembly|all|[80,110,10]|60,160,40,55,0,210,760|1200,900"
  "frame|frame|[0,0,0]|100,140,10,55,0,210,700|1000,750"
  "gantry|gantry|[40,0,10]|90,20,50,62,0,215,700|1000,750"
  "pen|pen|[0,0,10]|0,45,60,65,0,230,300|800,800")
foreach(spec IN LISTS image_specs)
  string(REPLACE "|" ";" f "${spec}")
  list(GET f 0 name)
  list(GET f 1 view)
  list(GET f 2 pos)
  list(GET f 3 camera)
  list(GET f 4 size)
  set(png ${img_dir}/hardware-${name}.png)
  add_custom_command(OUTPUT ${png}
    COMMAND ${CMAKE_COMMAND} -DOPENSCAD=${OPENSCAD_EXECUTABLE} -DXVFB=${XVFB_RUN_EXECUTABLE}
            -DSCAD=${scad_dir}/assembly.scad -DOUT=${png} "-DDEFS=view=\"${view}\"|pos=${pos}"
            "-DIMG_ARGS=--imgsize=${size}|--camera=${camera}|${common}" -P ${run}
    DEPENDS ${scad_sources} ${run}
    COMMENT "OpenSCAD: hardware-${name}.png" VERBATIM)
  list(APPEND images ${png})
endforeach()
add_custom_target(hardware_images DEPENDS ${images})
