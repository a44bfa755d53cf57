// The long run without the whole penscript binary:
//   long_bench [PAGES [JOURNAL]]   prints the JSON of `penscript bench long`, a line per page on
//   stderr.
#include <cstdio>
#include <cstdlib>
#include <iostream>

#include "long_run.h"

int main(int argc, char** argv) {
  bench::LongRunOptions o;
  if (argc > 1) o.pages = std::atoi(argv[1]);
  if (argc > 2) o.journal_path = argv[2];
  if (o.pages < 1) {
    std::fprintf(stderr, "usage: long_bench [PAGES [JOURNAL]]\n");
    return 2;
  }
  o.on_page = [](const nlohmann::json& p) { std::fprintf(stderr, "%s\n", p.dump().c_str()); };
  try {
    std::cout << bench::run_long(machine::default_profile(), o).dump(2) << std::endl;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "long_bench: %s\n", e.what());
    return 1;
  }
  return 0;
}
