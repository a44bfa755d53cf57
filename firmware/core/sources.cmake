# The firmware core's sources, for every build that compiles them: the host library
# (firmware/core/CMakeLists.txt) and the RP2040 cross build (firmware/rp2040). Portable C++17 with
# no heap, exceptions, RTTI or OS; include directory: the repository root (#include "firmware/core/...")
# or this folder.
set(PENSCRIPT_FIRMWARE_CORE_DIR ${CMAKE_CURRENT_LIST_DIR})
set(PENSCRIPT_FIRMWARE_CORE_SOURCES
  ${CMAKE_CURRENT_LIST_DIR}/config.cpp
  ${CMAKE_CURRENT_LIST_DIR}/firmware.cpp
  ${CMAKE_CURRENT_LIST_DIR}/planner.cpp
  ${CMAKE_CURRENT_LIST_DIR}/protocol.cpp
  ${CMAKE_CURRENT_LIST_DIR}/reply_text.cpp
  ${CMAKE_CURRENT_LIST_DIR}/settings.cpp
  ${CMAKE_CURRENT_LIST_DIR}/stepper.cpp)
