// The wall-clock faults benchmark without the whole penscript binary (no handwriting engines):
//   faults_wall_bench [ROUNDS [SPEED [MAX_WALL_S [STROKES]]]]
// prints the JSON of `penscript bench faults --wall`.
#include <cstdio>
#include <cstdlib>
#include <iostream>

#include "faults_wall.h"

int main(int argc, char** argv) {
  bench::WallBenchOptions o;
  if (argc > 1) o.seeds = std::atoi(argv[1]);
  if (argc > 2) o.speed = std::atof(argv[2]);
  if (argc > 3) o.max_wall_s = std::atof(argv[3]);
  if (argc > 4) o.strokes = std::atoi(argv[4]);
  if (o.seeds < 1 || !(o.speed > 0) || !(o.max_wall_s > 0) || o.strokes < 1) {
    std::fprintf(stderr, "usage: faults_wall_bench [ROUNDS [SPEED [MAX_WALL_S [STROKES]]]]\n");
    return 2;
  }
  try {
    std::cout << bench::run_faults_wall_bench(machine::default_profile(), o).dump(2) << std::endl;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "faults_wall_bench: %s\n", e.what());
    return 1;
  }
  return 0;
}
