#include "ink_json.h"

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

namespace ink {

using nlohmann::json;

std::string to_json(const Ink& ink, bool with_time) {
  json strokes = json::array();
  for (const Stroke& s : ink.strokes) {
    json points = json::array();
    for (const Point& p : s) {
      // Three decimals: a micrometre is far below the machine's step (~3 um) and keeps files small.
      auto r = [](double v) { return std::round(v * 1000.0) / 1000.0; };
      if (with_time) {
        points.push_back({r(p.x), r(p.y), std::round(p.t * 10000.0) / 10000.0});
      } else {
        points.push_back({r(p.x), r(p.y)});
      }
    }
    strokes.push_back(std::move(points));
  }
  json doc = {{"units", "mm"}};
  if (!ink.text.empty()) doc["text"] = ink.text;
  doc["strokes"] = std::move(strokes);
  return doc.dump();
}

Ink from_json(const std::string& text) {
  json doc = json::parse(text, nullptr, /*allow_exceptions=*/false);
  if (doc.is_discarded()) throw FormatError("ink: not valid JSON");
  if (!doc.is_object()) throw FormatError("ink: the top level must be an object");
  if (doc.contains("units") && doc["units"] != "mm") {
    throw FormatError("ink: units must be \"mm\"");
  }
  Ink ink;
  if (doc.contains("text")) {
    if (!doc["text"].is_string()) throw FormatError("ink: \"text\" must be a string");
    ink.text = doc["text"].get<std::string>();
  }
  if (!doc.contains("strokes") || !doc["strokes"].is_array()) {
    throw FormatError("ink: \"strokes\" must be an array of strokes");
  }
  const json& strokes = doc["strokes"];
  for (size_t si = 0; si < strokes.size(); ++si) {
    const json& s = strokes[si];
    if (!s.is_array()) throw FormatError("ink: stroke " + std::to_string(si) + " is not an array");
    Stroke stroke;
    stroke.reserve(s.size());
    for (size_t pi = 0; pi < s.size(); ++pi) {
      const json& p = s[pi];
      const std::string where = "stroke " + std::to_string(si) + " point " + std::to_string(pi);
      if (!p.is_array() || p.size() < 2 || p.size() > 3) {
        throw FormatError("ink: " + where + " must be [x, y] or [x, y, t]");
      }
      for (const json& v : p) {
        if (!v.is_number())
          throw FormatError("ink: " + where + " has a value that is not a number");
      }
      Point pt{p[0].get<double>(), p[1].get<double>(), p.size() == 3 ? p[2].get<double>() : 0.0};
      if (!std::isfinite(pt.x) || !std::isfinite(pt.y) || !std::isfinite(pt.t)) {
        throw FormatError("ink: " + where + " is not finite");
      }
      stroke.push_back(pt);
    }
    ink.strokes.push_back(std::move(stroke));
  }
  return ink;
}

Ink load_json(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw FormatError("ink: cannot read " + path);
  std::ostringstream buf;
  buf << in.rdbuf();
  try {
    return from_json(buf.str());
  } catch (const FormatError& e) {
    throw FormatError(path + ": " + e.what());
  }
}

void save_json(const Ink& ink, const std::string& path, bool with_time) {
  std::ofstream out(path, std::ios::binary);
  if (!out) throw std::runtime_error("cannot write " + path);
  out << to_json(ink, with_time) << "\n";
  if (!out) throw std::runtime_error("failed writing " + path);
}

}  // namespace ink
