#include "drawing_file.h"

#include <algorithm>
#include <cctype>
#include <fstream>

namespace plot {

namespace {
std::string extension(const std::string& path) {
  const size_t dot = path.find_last_of('.'), slash = path.find_last_of('/');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return "";
  std::string e = path.substr(dot + 1);
  for (char& c : e) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return e;
}
}  // namespace

Drawing::Kind drawing_kind(const std::string& path, const std::string& content) {
  const std::string e = extension(path);
  if (e == "svg") return Drawing::Kind::kSvg;
  for (const char* g : {"gcode", "nc", "ngc", "gc", "g", "tap", "cnc"}) {
    if (e == g) return Drawing::Kind::kGcode;
  }
  // An XML document starts with '<' (after a byte-order mark and blanks); G-code never does.
  size_t i = content.compare(0, 3, "\xEF\xBB\xBF") == 0 ? 3 : 0;
  while (i < content.size() && std::isspace(static_cast<unsigned char>(content[i]))) ++i;
  return i < content.size() && content[i] == '<' ? Drawing::Kind::kSvg : Drawing::Kind::kGcode;
}

Drawing read_drawing(const std::string& content, Drawing::Kind kind,
                     const DrawingOptions& options) {
  Drawing d;
  d.kind = kind;
  if (kind == Drawing::Kind::kSvg) {
    svg::SvgReading r = svg::read_svg(content, options.svg);
    d.ink = std::move(r.ink);
    d.width_mm = r.width_mm;
    d.height_mm = r.height_mm;
    d.notes = std::move(r.notes);
  } else {
    GcodeReading r = read_gcode(content, options.gcode);
    d.ink = std::move(r.ink);
    d.notes = std::move(r.warnings);
  }
  return d;
}

Drawing load_drawing(const std::string& path, const DrawingOptions& options) {
  std::string head;
  {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw svg::SvgError("cannot read " + path, 0);
    head.resize(256);
    in.read(&head[0], static_cast<std::streamsize>(head.size()));
    head.resize(static_cast<size_t>(in.gcount()));
  }
  Drawing d;
  d.kind = drawing_kind(path, head);
  if (d.kind == Drawing::Kind::kSvg) {
    svg::SvgReading r = svg::load_svg(path, options.svg);
    d.ink = std::move(r.ink);
    d.width_mm = r.width_mm;
    d.height_mm = r.height_mm;
    d.notes = std::move(r.notes);
  } else {
    GcodeReading r = load_gcode(path, options.gcode);
    d.ink = std::move(r.ink);
    d.notes = std::move(r.warnings);
  }
  return d;
}

}  // namespace plot
