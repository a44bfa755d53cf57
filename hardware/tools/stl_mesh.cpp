#include "stl_mesh.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>
#include <sstream>
#include <tuple>
#include <unordered_map>

namespace hardware {
namespace {

// Binary STL: 80-byte header, uint32 count, then 50 bytes per facet.
constexpr size_t kHeader = 80;
constexpr size_t kFacet = 50;

// Exact matching of positions: hash their bits (+0.0 and -0.0 are made equal first).
struct VecHash {
  size_t operator()(const Vec3& v) const {
    size_t h = 1469598103934665603ull;
    for (double c : v) {
      double d = c == 0 ? 0.0 : c;
      uint64_t bits = 0;
      std::memcpy(&bits, &d, sizeof bits);
      h = (h ^ bits) * 1099511628211ull;
    }
    return h;
  }
};

// The distance from the triangle's longest edge to its opposite corner: twice its area over that
// edge's length.
double height(const Triangle& t) {
  double longest = 0;
  for (int e = 0; e < 3; ++e) {
    const Vec3 &p = t[e], &q = t[(e + 1) % 3];
    longest = std::max(longest, std::hypot(q[0] - p[0], q[1] - p[1], q[2] - p[2]));
  }
  const Vec3 u{t[1][0] - t[0][0], t[1][1] - t[0][1], t[1][2] - t[0][2]};
  const Vec3 v{t[2][0] - t[0][0], t[2][1] - t[0][1], t[2][2] - t[0][2]};
  const double twice_area =
      std::hypot(u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]);
  return longest > 0 ? twice_area / longest : 0;
}

bool looks_binary(const std::string& bytes) {
  if (bytes.size() < kHeader + 4) return false;
  uint32_t count = 0;
  std::memcpy(&count, bytes.data() + kHeader, 4);
  return bytes.size() == kHeader + 4 + static_cast<size_t>(count) * kFacet;
}

Mesh parse_binary(const std::string& bytes) {
  uint32_t count = 0;
  std::memcpy(&count, bytes.data() + kHeader, 4);
  Mesh mesh;
  mesh.triangles.reserve(count);
  for (uint32_t i = 0; i < count; ++i) {
    const char* facet = bytes.data() + kHeader + 4 + static_cast<size_t>(i) * kFacet;
    Triangle t;
    for (int v = 0; v < 3; ++v)
      for (int c = 0; c < 3; ++c) {
        float f = 0;
        std::memcpy(&f, facet + 12 + 12 * v + 4 * c, 4);  // skip the normal (12 bytes)
        if (!std::isfinite(f))
          throw StlError("binary STL: facet " + std::to_string(i) + " has a non-finite coordinate");
        t[v][c] = f;
      }
    mesh.triangles.push_back(t);
  }
  return mesh;
}

Mesh parse_ascii(const std::string& bytes) {
  std::istringstream in(bytes);
  std::string word;
  if (!(in >> word) || word != "solid")
    throw StlError("not an STL file: no 'solid' and wrong size for binary");
  std::getline(in, word);  // the solid's name
  Mesh mesh;
  Triangle t;
  int corner = 0;
  size_t line_facet = 0;
  while (in >> word) {
    if (word == "vertex") {
      if (corner >= 3)
        throw StlError("ASCII STL: facet " + std::to_string(line_facet) +
                       " has more than 3 vertices");
      for (int c = 0; c < 3; ++c) {
        std::string num;
        if (!(in >> num))
          throw StlError("ASCII STL: truncated vertex in facet " + std::to_string(line_facet));
        char* end = nullptr;
        double v = std::strtod(num.c_str(), &end);
        if (end == num.c_str() || *end != '\0' || !std::isfinite(v))
          throw StlError("ASCII STL: bad number '" + num + "' in facet " +
                         std::to_string(line_facet));
        t[corner][c] = v;
      }
      ++corner;
    } else if (word == "endfacet") {
      if (corner != 3)
        throw StlError("ASCII STL: facet " + std::to_string(line_facet) +
                       " does not have 3 vertices");
      mesh.triangles.push_back(t);
      corner = 0;
      ++line_facet;
    } else if (word == "endsolid") {
      if (corner != 0) throw StlError("ASCII STL: file ends inside a facet");
      return mesh;
    }
    // facet, normal, outer, loop, endloop and the normal's numbers carry nothing we need
  }
  throw StlError("ASCII STL: no 'endsolid' (truncated file?)");
}

}  // namespace

Mesh parse_stl(const std::string& bytes) {
  if (looks_binary(bytes)) return parse_binary(bytes);
  if (bytes.compare(0, 5, "solid") == 0) return parse_ascii(bytes);
  if (bytes.size() >= kHeader + 4)
    throw StlError("binary STL: size does not match its facet count (truncated?)");
  throw StlError("not an STL file: too short");
}

Mesh load_stl(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw StlError("cannot open " + path);
  std::ostringstream data;
  data << in.rdbuf();
  try {
    return parse_stl(data.str());
  } catch (const StlError& e) {
    throw StlError(path + ": " + e.what());
  }
}

Bounds bounds(const Mesh& mesh) {
  if (mesh.triangles.empty()) throw StlError("empty mesh: no triangles");
  Bounds b{mesh.triangles[0][0], mesh.triangles[0][0]};
  for (const auto& t : mesh.triangles)
    for (const auto& v : t)
      for (int c = 0; c < 3; ++c) {
        b.min[c] = std::min(b.min[c], v[c]);
        b.max[c] = std::max(b.max[c], v[c]);
      }
  return b;
}

ManifoldReport check_manifold(const Mesh& mesh) {
  ManifoldReport r;
  std::unordered_map<Vec3, uint32_t, VecHash> ids;
  ids.reserve(mesh.triangles.size());
  auto id_of = [&ids](const Vec3& v) {
    auto it = ids.emplace(v, static_cast<uint32_t>(ids.size())).first;
    return it->second;
  };
  // For each undirected edge (low id << 32 | high id): how many triangles run low->high and
  // high->low.
  std::unordered_map<uint64_t, std::pair<int, int>> edges;
  edges.reserve(mesh.triangles.size() * 2);
  for (const auto& t : mesh.triangles) {
    const uint32_t a[3] = {id_of(t[0]), id_of(t[1]), id_of(t[2])};
    if (a[0] == a[1] || a[1] == a[2] || a[0] == a[2]) {
      ++r.degenerate;
      continue;
    }
    if (height(t) < kZeroAreaHeightMm) ++r.zero_area;  // still part of the surface: count its edges
    for (int e = 0; e < 3; ++e) {
      uint32_t p = a[e], q = a[(e + 1) % 3];
      auto& count = edges[(static_cast<uint64_t>(std::min(p, q)) << 32) | std::max(p, q)];
      (p < q ? count.first : count.second)++;
    }
    // Signed volume of the tetrahedron (origin, a, b, c).
    const Vec3 &u = t[0], &v = t[1], &w = t[2];
    r.volume += (u[0] * (v[1] * w[2] - v[2] * w[1]) - u[1] * (v[0] * w[2] - v[2] * w[0]) +
                 u[2] * (v[0] * w[1] - v[1] * w[0])) /
                6.0;
  }
  r.vertices = ids.size();
  r.edges = edges.size();
  for (const auto& [edge, count] : edges) {
    const int total = count.first + count.second;
    if (total == 1)
      ++r.open_edges;
    else if (total > 2)
      ++r.overused_edges;
    else if (count.first != 1)
      ++r.misoriented_edges;
  }
  return r;
}

bool fits_bed(const Bounds& b, const Vec3& bed, double tol) {
  const Vec3 s = b.size();
  for (int c = 0; c < 3; ++c)
    if (s[c] > bed[c] + tol) return false;
  return std::fabs(b.min[2]) <= tol;
}

}  // namespace hardware
