# The test of run_openscad.cmake's own warning check (cad_warnings_fail_the_build): run it on a file
# that renders but warns, and pass only when it refused that file for that warning.
#   cmake -DRUN=run_openscad.cmake -DOPENSCAD=openscad -DSCAD=warns.scad -DOUT=warns.stl
#         "-DEXPECT=warning text" -P expect_refusal.cmake
# A failure for any other reason (OpenSCAD missing or failing, a bad path, another message) fails.
foreach(var RUN OPENSCAD SCAD OUT EXPECT)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "expect_refusal: ${var} not set")
  endif()
endforeach()
file(REMOVE "${OUT}")
execute_process(COMMAND ${CMAKE_COMMAND} -DOPENSCAD=${OPENSCAD} -DSCAD=${SCAD} -DOUT=${OUT} -P ${RUN}
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
# CMake wraps the lines of its error messages: compare with the white space made single spaces.
string(REGEX REPLACE "[ \t\r\n]+" " " said "${out}${err}")
if(rc EQUAL 0)
  message(FATAL_ERROR "run_openscad.cmake accepted ${SCAD}, which renders with a warning")
endif()
if(NOT EXISTS "${OUT}" OR NOT said MATCHES "\\(exit 0\\):")
  message(FATAL_ERROR "OpenSCAD itself failed on ${SCAD}, before the warning check:\n${out}${err}")
endif()
string(FIND "${said}" "${EXPECT}" at)
if(at EQUAL -1)
  message(FATAL_ERROR "run_openscad.cmake refused ${SCAD}, but not for '${EXPECT}':\n${out}${err}")
endif()
message(STATUS "refused for its warning: ${EXPECT}")
