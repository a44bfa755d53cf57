#include "stl_mesh.h"

#include <gtest/gtest.h>

#include <cstring>
#include <sstream>

namespace hardware {
namespace {

// A cube of side s with outward-facing triangles (counter-clockwise seen from outside).
Mesh cube(double s) {
  const Vec3 p[8] = {{0, 0, 0}, {s, 0, 0}, {s, s, 0}, {0, s, 0},
                     {0, 0, s}, {s, 0, s}, {s, s, s}, {0, s, s}};
  const int f[12][3] = {{0, 2, 1}, {0, 3, 2}, {4, 5, 6}, {4, 6, 7}, {0, 1, 5}, {0, 5, 4},
                        {1, 2, 6}, {1, 6, 5}, {2, 3, 7}, {2, 7, 6}, {3, 0, 4}, {3, 4, 7}};
  Mesh m;
  for (const auto& t : f) m.triangles.push_back({p[t[0]], p[t[1]], p[t[2]]});
  return m;
}

std::string to_ascii(const Mesh& m) {
  std::ostringstream out;
  out << "solid test\n";
  for (const auto& t : m.triangles) {
    out << "  facet normal 0 0 0\n    outer loop\n";
    for (const auto& v : t) out << "      vertex " << v[0] << " " << v[1] << " " << v[2] << "\n";
    out << "    endloop\n  endfacet\n";
  }
  out << "endsolid test\n";
  return out.str();
}

std::string to_binary(const Mesh& m, const std::string& header = "binary") {
  std::string out(80, '\0');
  std::memcpy(&out[0], header.data(), std::min<size_t>(header.size(), 80));
  const uint32_t n = static_cast<uint32_t>(m.triangles.size());
  out.append(reinterpret_cast<const char*>(&n), 4);
  for (const auto& t : m.triangles) {
    out.append(12, '\0');
    for (const auto& v : t)
      for (double c : v) {
        const float f = static_cast<float>(c);
        out.append(reinterpret_cast<const char*>(&f), 4);
      }
    out.append(2, '\0');
  }
  return out;
}

TEST(StlMesh, AsciiCubeIsClosedWithItsVolume) {
  const Mesh m = parse_stl(to_ascii(cube(10)));
  ASSERT_EQ(m.triangles.size(), 12u);
  const ManifoldReport r = check_manifold(m);
  EXPECT_TRUE(r.closed());
  EXPECT_EQ(r.vertices, 8u);
  EXPECT_EQ(r.edges, 18u);
  EXPECT_NEAR(r.volume, 1000.0, 1e-9);
}

TEST(StlMesh, BinaryCubeEvenWithASolidHeader) {
  for (const std::string header : {"binary", "solid but binary"}) {
    const Mesh m = parse_stl(to_binary(cube(2), header));
    ASSERT_EQ(m.triangles.size(), 12u) << header;
    EXPECT_TRUE(check_manifold(m).closed());
    const Bounds b = bounds(m);
    EXPECT_DOUBLE_EQ(b.size()[0], 2.0);
    EXPECT_DOUBLE_EQ(b.min[2], 0.0);
  }
}

TEST(StlMesh, MissingTriangleLeavesOpenEdges) {
  Mesh m = cube(1);
  m.triangles.pop_back();
  const ManifoldReport r = check_manifold(m);
  EXPECT_FALSE(r.closed());
  EXPECT_EQ(r.open_edges, 3u);
}

TEST(StlMesh, FlippedTriangleIsMisoriented) {
  Mesh m = cube(1);
  std::swap(m.triangles[3][1], m.triangles[3][2]);
  const ManifoldReport r = check_manifold(m);
  EXPECT_FALSE(r.closed());
  EXPECT_GT(r.misoriented_edges, 0u);
}

TEST(StlMesh, ThirdTriangleOnAnEdgeIsNotManifold) {
  Mesh m = cube(1);
  m.triangles.push_back({Vec3{0, 0, 0}, Vec3{1, 0, 0}, Vec3{0.5, -1, 0.5}});
  EXPECT_GT(check_manifold(m).overused_edges, 0u);
}

TEST(StlMesh, InsideOutCubeHasNegativeVolume) {
  Mesh m = cube(1);
  for (auto& t : m.triangles) std::swap(t[1], t[2]);
  const ManifoldReport r = check_manifold(m);
  EXPECT_TRUE(r.closed());
  EXPECT_LT(r.volume, 0);
}

TEST(StlMesh, DegenerateTriangleIsReported) {
  Mesh m = cube(1);
  m.triangles.push_back({Vec3{0, 0, 0}, Vec3{0, 0, 0}, Vec3{1, 0, 0}});
  EXPECT_EQ(check_manifold(m).degenerate, 1u);
}

// Each rule of a closed two-manifold on its own, on tiny hand-made STLs read back as a file is.
Mesh translated(Mesh m, const Vec3& by) {
  for (auto& t : m.triangles)
    for (auto& v : t)
      for (int c = 0; c < 3; ++c) v[c] += by[c];
  return m;
}

// The cube with its top front edge (corners 4 and 5) split at `mid`: the top face's first
// triangle becomes two, and the triangle (4, 5, mid) fills the gap. Every edge is still on two
// triangles running opposite ways, so only the area rule can refuse it.
Mesh cube_with_split_edge(const Vec3& mid) {
  Mesh m = cube(1);
  const Vec3 c4{0, 0, 1}, c5{1, 0, 1}, c6{1, 1, 1};
  m.triangles[2] = {c4, mid, c6};
  m.triangles.push_back({mid, c5, c6});
  m.triangles.push_back({c4, c5, mid});
  return m;
}

// Binary, as OpenSCAD exports the parts: float coordinates, so 1 nm off a line survives (ASCII
// here prints 6 digits).
ManifoldReport read_back(const Mesh& m) {
  return check_manifold(parse_stl(to_binary(m)));
}

TEST(StlMesh, BodiesTouchingAlongAnEdgeAreRefused) {
  // Two cubes meeting along the line x = y = 1: that edge is on four triangles. Slicers repair
  // this by guessing; the check must not call it closed.
  Mesh m = cube(1);
  const Mesh other = translated(cube(1), {1, 1, 0});
  m.triangles.insert(m.triangles.end(), other.triangles.begin(), other.triangles.end());
  const ManifoldReport r = read_back(m);
  EXPECT_EQ(r.overused_edges, 1u);
  EXPECT_EQ(r.open_edges, 0u);
  EXPECT_EQ(r.misoriented_edges, 0u);
  EXPECT_EQ(r.zero_area, 0u);
  EXPECT_FALSE(r.closed());
}

TEST(StlMesh, ApartTheSameTwoCubesAreClosed) {
  Mesh m = cube(1);
  const Mesh other = translated(cube(1), {1.5, 1.5, 0});
  m.triangles.insert(m.triangles.end(), other.triangles.begin(), other.triangles.end());
  EXPECT_TRUE(read_back(m).closed());
}

TEST(StlMesh, ZeroAreaTriangleIsRefusedThoughEveryEdgeIsShared) {
  const ManifoldReport r = read_back(cube_with_split_edge({0.5, 0, 1}));  // mid on the edge
  EXPECT_EQ(r.open_edges + r.overused_edges + r.misoriented_edges + r.degenerate, 0u);
  EXPECT_EQ(r.zero_area, 1u);
  EXPECT_FALSE(r.closed());
}

TEST(StlMesh, ZeroAreaMeansLowerThanATenthOfAMicron) {
  // 1 nm off the line is float noise, not a face; 10 um is a thin face of a real part.
  EXPECT_EQ(read_back(cube_with_split_edge({0.5, 0, 1 + 1e-6})).zero_area, 1u);
  const ManifoldReport thin = read_back(cube_with_split_edge({0.5, 0, 1 + 1e-2}));
  EXPECT_EQ(thin.zero_area, 0u);
  EXPECT_TRUE(thin.closed());
}

TEST(StlMesh, OrientationMustAgreeAcrossEveryEdge) {
  // The split cube is consistently oriented; turn the filling triangle round and its three edges
  // each run the same way as their neighbour's.
  Mesh m = cube_with_split_edge({0.5, 0, 1 + 1e-2});
  std::swap(m.triangles.back()[1], m.triangles.back()[2]);
  const ManifoldReport r = read_back(m);
  EXPECT_EQ(r.misoriented_edges, 3u);
  EXPECT_EQ(r.open_edges + r.overused_edges + r.zero_area, 0u);
  EXPECT_FALSE(r.closed());
}

TEST(StlMesh, BrokenFilesGiveClearErrors) {
  const std::string bin = to_binary(cube(1));
  EXPECT_THROW(parse_stl(bin.substr(0, bin.size() - 7)), StlError);  // truncated binary
  EXPECT_THROW(parse_stl(""), StlError);
  EXPECT_THROW(parse_stl("hello"), StlError);
  std::string ascii = to_ascii(cube(1));
  EXPECT_THROW(parse_stl(ascii.substr(0, ascii.size() / 2)), StlError);  // no endsolid
  const size_t at = ascii.find("vertex ") + 7;
  ascii.replace(at, 1, "x");
  EXPECT_THROW(parse_stl(ascii), StlError);
  EXPECT_THROW(parse_stl("solid a\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 "
                         "0\nendloop\nendfacet\nendsolid a\n"),
               StlError);  // two vertices
  EXPECT_THROW(load_stl("/nonexistent/part.stl"), StlError);
  EXPECT_THROW(bounds(Mesh{}), StlError);
}

TEST(StlMesh, BedFitUsesExtentAndFloor) {
  Bounds b{{10, 10, 0}, {230, 120, 40}};
  EXPECT_TRUE(fits_bed(b, {220, 220, 250}));
  b.max[0] = 231;
  EXPECT_FALSE(fits_bed(b, {220, 220, 250}));
  Bounds floating{{0, 0, 5}, {10, 10, 15}};
  EXPECT_FALSE(fits_bed(floating, {220, 220, 250}));
}

}  // namespace
}  // namespace hardware
