// The faults benchmark without the whole penscript binary (no handwriting engines needed):
//   faults_bench [SEEDS [STROKES]]   prints the JSON of `penscript bench faults`.
#include <cstdio>
#include <cstdlib>
#include <iostream>

#include "faults.h"

int main(int argc, char** argv) {
  bench::FaultsBenchOptions o;
  if (argc > 1) o.seeds = std::atoi(argv[1]);
  if (argc > 2) o.strokes = std::atoi(argv[2]);
  if (o.seeds < 1 || o.strokes < 1) {
    std::fprintf(stderr, "usage: faults_bench [SEEDS [STROKES]]\n");
    return 2;
  }
  try {
    std::cout << bench::run_faults_bench(machine::default_profile(), o).dump(2) << std::endl;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "faults_bench: %s\n", e.what());
    return 1;
  }
  return 0;
}
