// stl_check [--bed X,Y,Z] FILE.stl...: for each file, whether it is a closed two-manifold (every
// edge on exactly two triangles running opposite ways, no zero-area face), outside out, and fits
// the bed lying as exported. Exit status 1 when any file fails.
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "stl_mesh.h"

int main(int argc, char** argv) {
  hardware::Vec3 bed{220, 220, 250};
  std::vector<std::string> files;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--bed" && i + 1 < argc) {
      if (std::sscanf(argv[++i], "%lf,%lf,%lf", &bed[0], &bed[1], &bed[2]) != 3) {
        std::fprintf(stderr, "stl_check: --bed wants X,Y,Z in mm\n");
        return 2;
      }
    } else {
      files.push_back(arg);
    }
  }
  if (files.empty()) {
    std::fprintf(stderr, "usage: stl_check [--bed X,Y,Z] FILE.stl...\n");
    return 2;
  }
  bool all_good = true;
  for (const auto& file : files) {
    try {
      const hardware::Mesh mesh = hardware::load_stl(file);
      const hardware::Bounds b = hardware::bounds(mesh);
      const hardware::ManifoldReport m = hardware::check_manifold(mesh);
      const auto s = b.size();
      const bool fits = hardware::fits_bed(b, bed);
      const bool good = m.closed() && m.volume > 0 && fits;
      all_good = all_good && good;
      std::printf("%s %s: %zu triangles, %.1f x %.1f x %.1f mm, %.1f cm3%s%s%s\n",
                  good ? "ok  " : "FAIL", file.c_str(), mesh.triangles.size(), s[0], s[1], s[2],
                  m.volume / 1000.0, m.closed() ? "" : ", NOT CLOSED",
                  m.volume > 0 ? "" : ", INSIDE OUT",
                  fits ? "" : ", DOES NOT FIT THE BED (or not lying on z = 0)");
      if (!m.closed())
        std::printf(
            "     open edges %zu, edges on 3+ triangles %zu, misoriented %zu, degenerate %zu, "
            "zero-area %zu\n",
            m.open_edges, m.overused_edges, m.misoriented_edges, m.degenerate, m.zero_area);
    } catch (const hardware::StlError& e) {
      std::printf("FAIL %s\n", e.what());
      all_good = false;
    }
  }
  return all_good ? 0 : 1;
}
