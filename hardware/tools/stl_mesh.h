// Reading STL files (ASCII or binary) and checking that a mesh is a closed, consistently oriented
// surface that fits a printer's bed: the checks every exported part must pass.
#pragma once
#include <array>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace hardware {

struct StlError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

using Vec3 = std::array<double, 3>;
using Triangle = std::array<Vec3, 3>;

struct Mesh {
  std::vector<Triangle> triangles;
};

// Parses STL bytes, telling ASCII from binary by content (a binary file may start with "solid"
// too). Throws StlError naming the problem: truncated data, bad numbers, a wrong facet count.
Mesh parse_stl(const std::string& bytes);
Mesh load_stl(const std::string& path);  // throws StlError, also when the file can't be read

struct Bounds {
  Vec3 min{0, 0, 0};
  Vec3 max{0, 0, 0};
  Vec3 size() const { return {max[0] - min[0], max[1] - min[1], max[2] - min[2]}; }
};
Bounds bounds(const Mesh& mesh);  // throws StlError on an empty mesh

// A triangle lower than this (the distance from its longest edge to the opposite corner, mm) has
// zero area: its corners are in a line but for float rounding. 0.1 um is far below any printer's
// resolution and a few float steps at the size of a part; the thinnest real triangle of the
// shipped parts is 10 um high.
constexpr double kZeroAreaHeightMm = 1e-4;

// What a slicer needs to take a mesh without repairing it by guessing: a closed two-manifold.
struct ManifoldReport {
  size_t vertices = 0;           // distinct vertex positions
  size_t edges = 0;              // distinct undirected edges
  size_t open_edges = 0;         // edges with only one triangle: holes in the surface
  size_t overused_edges = 0;     // edges shared by more than two triangles (bodies that touch)
  size_t misoriented_edges = 0;  // edges whose two triangles run the same way along them
  size_t degenerate = 0;         // triangles with two equal corners
  size_t zero_area = 0;          // other triangles of zero area (kZeroAreaHeightMm)
  double volume = 0;             // signed (divergence theorem): > 0 when normals point out
  // Every edge on exactly two triangles that run opposite ways along it, and no zero-area face.
  bool closed() const {
    return open_edges == 0 && overused_edges == 0 && misoriented_edges == 0 && degenerate == 0 &&
           zero_area == 0;
  }
};
// Vertices are matched exactly: exporters write a shared corner with the same bits every time.
ManifoldReport check_manifold(const Mesh& mesh);

// True when the part fits the bed in the orientation it is in (its extent on each axis) and
// lies on it (lowest point at z = 0, within tol).
bool fits_bed(const Bounds& b, const Vec3& bed, double tol = 1e-3);

}  // namespace hardware
