#!/usr/bin/env bash
# The test command: installs what is missing, builds the test build (ASan + UBSan) and runs every
# test through CTest: C++ unit and end-to-end tests, the firmware in the RP2040 emulator, the
# browser tests and the CAD checks.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
export OMP_NUM_THREADS=1 OMP_WAIT_POLICY=PASSIVE   # see docs/training.md: 1 thread in tests
# Tests that run `penscript write` journal their jobs (src/journal): keep that journal in the build,
# not in the user's ~/.local/share/penscript.
export XDG_DATA_HOME="$PWD/build/test/xdg-data"
mkdir -p "$XDG_DATA_HOME"
# Every test runs: a test whose tool is missing (Chromium, OpenSCAD, clang, ...) fails instead of
# being skipped (cmake/test_tools.cmake). Only PENSCRIPT_MINIMAL=1, which leaves the optional tools
# uninstalled, lets their tests report as skipped.
require=ON
[ -n "${PENSCRIPT_MINIMAL:-}" ] && require=OFF
cmake -S . -B build/test -G Ninja -DCMAKE_BUILD_TYPE=Debug -DPENSCRIPT_SANITIZE=ON \
  -DPENSCRIPT_REQUIRE_TEST_TOOLS=$require >/dev/null
cmake --build build/test
cd build/test
ctest --output-on-failure --timeout 900 -j2 "$@"
