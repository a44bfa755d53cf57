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
cmake -S . -B build/test -G Ninja -DCMAKE_BUILD_TYPE=Debug -DPENSCRIPT_SANITIZE=ON >/dev/null
cmake --build build/test
cd build/test
ctest --output-on-failure --timeout 900 -j2 "$@"
