# The Raspberry Pi Pico port. The host build makes the host tool (pico_image: boot2 checksum and
# UF2) and its tests, then cross-builds the firmware in ${CMAKE_CURRENT_BINARY_DIR}/cross with
# arm-none-eabi-gcc and runs the emulator tests (tests/rp2040) against the .uf2 it produced.
add_library(pico_image_lib STATIC tools/pico_image.cpp)
target_include_directories(pico_image_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/tools)
target_link_libraries(pico_image_lib PRIVATE penscript_warnings)
add_executable(pico_image tools/pico_image_main.cpp)
target_link_libraries(pico_image PRIVATE pico_image_lib penscript_warnings)
if(BUILD_TESTING)
  penscript_test(pico_image_test SOURCES tools/tests/pico_image_test.cpp LIBS pico_image_lib)
endif()

if(NOT PENSCRIPT_FIRMWARE)
  message(STATUS "rp2040: PENSCRIPT_FIRMWARE is OFF, not cross-building the Pico firmware")
  return()
endif()
# Without the cross compiler, node or rp2040js the emulator test cannot run: it is then skipped,
# or failed where every test tool is required (cmake/test_tools.cmake).
find_program(PENSCRIPT_ARM_GXX arm-none-eabi-g++)
if(NOT PENSCRIPT_ARM_GXX)
  message(STATUS "rp2040: arm-none-eabi-g++ not found, not building the Pico firmware")
  if(BUILD_TESTING)
    penscript_tool_missing_test(NAME rp2040_emulator TOOL arm-none-eabi-g++ LABELS "firmware;emulator"
      HINT "scripts/setup.sh installs gcc-arm-none-eabi libnewlib-arm-none-eabi libstdc++-arm-none-eabi-newlib")
  endif()
  return()
endif()

include(ExternalProject)
set(PENSCRIPT_PICO_DIR ${CMAKE_CURRENT_BINARY_DIR}/cross)
set(PENSCRIPT_USB_PID "" CACHE STRING "USB product ID under VID 0x1209 (default: 0x0001, pid.codes' test PID)")
ExternalProject_Add(penscript_rp2040_firmware
  SOURCE_DIR ${CMAKE_CURRENT_SOURCE_DIR}/cross
  BINARY_DIR ${PENSCRIPT_PICO_DIR}
  CMAKE_ARGS
    -DCMAKE_TOOLCHAIN_FILE=${CMAKE_CURRENT_SOURCE_DIR}/cross/toolchain-arm-none-eabi.cmake
    -DCMAKE_BUILD_TYPE=MinSizeRel
    -DPICO_IMAGE_TOOL=$<TARGET_FILE:pico_image>
    -DPENSCRIPT_USB_PID=${PENSCRIPT_USB_PID}
  # One job: the host build already runs in parallel around it (the project allows -j2 in all).
  BUILD_COMMAND ${CMAKE_COMMAND} --build <BINARY_DIR> -j1
  BUILD_ALWAYS ON  # the sub-build tracks its own sources; its no-op build takes a moment
  INSTALL_COMMAND ""
  DEPENDS pico_image
  BUILD_BYPRODUCTS ${PENSCRIPT_PICO_DIR}/penscript-firmware.uf2
                   ${PENSCRIPT_PICO_DIR}/penscript-firmware-test.uf2
                   ${PENSCRIPT_PICO_DIR}/penscript-bringup.uf2)
# Put the images where users look for them: the top of the build folder.
ExternalProject_Add_Step(penscript_rp2040_firmware copy_images
  COMMAND ${CMAKE_COMMAND} -DFROM=${PENSCRIPT_PICO_DIR} -DTO=${PROJECT_BINARY_DIR}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/cross/copy_images.cmake
  DEPENDEES build ALWAYS ON)

find_program(PENSCRIPT_NODE node)
if(BUILD_TESTING AND PENSCRIPT_NODE AND EXISTS ${PROJECT_SOURCE_DIR}/node_modules/rp2040js)
  file(GLOB rp2040_tests CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/tests/rp2040/*.test.mjs)
  if(NOT rp2040_tests)
    message(FATAL_ERROR "rp2040: no tests/rp2040/*.test.mjs")
  endif()
  add_test(NAME rp2040_emulator
    COMMAND ${PENSCRIPT_NODE} --test --test-reporter=tap --test-concurrency=1 ${rp2040_tests}
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  # A test that skips itself makes the run "skipped" (when nothing failed), never "passed".
  set_tests_properties(rp2040_emulator PROPERTIES
    LABELS "firmware;emulator" TIMEOUT 600 SKIP_REGULAR_EXPRESSION "${PENSCRIPT_NODE_SKIP_REGEX}"
    ENVIRONMENT "PENSCRIPT_UF2=${PENSCRIPT_PICO_DIR}/penscript-firmware.uf2;PENSCRIPT_UF2_TEST=${PENSCRIPT_PICO_DIR}/penscript-firmware-test.uf2;PENSCRIPT_UF2_BRINGUP=${PENSCRIPT_PICO_DIR}/penscript-bringup.uf2;PENSCRIPT_PROTOCOL_CASES=${PROJECT_SOURCE_DIR}/tests/protocol/cases.json")
elseif(BUILD_TESTING)
  penscript_tool_missing_test(NAME rp2040_emulator TOOL "node and node_modules/rp2040js"
                              LABELS "firmware;emulator" HINT "scripts/setup.sh runs npm ci")
endif()
