#!/usr/bin/env bash
# Shared by the bench/*/run.sh scripts: configure a release build, build the named targets in it and
# run a benchmark, all at low priority so that a benchmark never starves a build or a training run
# on the same cores. Source it from a script whose working directory is the repository root.

# bench_build BUILD_DIR "TARGET..." [CMAKE_OPTION...]: configure BUILD_DIR as a release build without
# the firmware or the tests (ccache when there is one), then build the space-separated targets.
bench_build() {
  local build=$1 targets=$2
  shift 2
  local launcher=()
  if command -v ccache >/dev/null; then
    launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache)
  fi
  cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release -DPENSCRIPT_FIRMWARE=OFF \
    -DBUILD_TESTING=OFF "${launcher[@]}" "$@" >/dev/null
  # shellcheck disable=SC2086 # the targets are one word each
  nice -n 15 cmake --build "$build" --target $targets -j2
}

# bench_run PROGRAM [ARG...]: run a benchmark with OpenMP threads that sleep when idle, so that
# libtorch's pool does not spin on a core another process needs.
bench_run() {
  OMP_WAIT_POLICY=PASSIVE nice -n 15 "$@"
}
