// The UNIPEN keyword format, read as a state machine over one file and its includes.
#include "synth/corpus/unipen.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <set>
#include <sstream>

namespace synth::corpus::unipen {
namespace {

constexpr int kMaxIncludeDepth = 8;
constexpr double kMmPerInch = 25.4;

// Keywords that describe the recording and are not needed to read the ink. Anything not here and
// not handled below is refused: a typo in a keyword would otherwise silently change the ink.
const std::set<std::string>& descriptive_keywords() {
  static const std::set<std::string> k = {"VERSION",
                                          "COMMENT",
                                          "START_BOX",
                                          "START_SET",
                                          "STYLE",
                                          "HAND",
                                          "SEX",
                                          "DATE",
                                          "AGE",
                                          "WRITER_INFO",
                                          "H_LINE",
                                          "V_LINE",
                                          "COUNTRY",
                                          "SKILL",
                                          "PAD",
                                          "HIERARCHY",
                                          "DATA_SOURCE",
                                          "DATA_INFO",
                                          "DATA_ID",
                                          "DATA_CONTACT",
                                          "SETUP",
                                          "X_DIM",
                                          "Y_DIM",
                                          "ALPHABET",
                                          "ALPHABET_FREQ",
                                          "LEXICON",
                                          "LEXICON_SOURCE",
                                          "LEXICON_INFO",
                                          "LEXICON_ID",
                                          "LEXICON_CONTACT",
                                          "LEXICON_FREQ",
                                          "POINTS_PER_GRAM",
                                          "KEYWORD",
                                          "RESERVED",
                                          "EXCLUDE",
                                          "RECORDING_STYLE",
                                          "WRITER_ID_LIST",
                                          "TRAINING_SET",
                                          "TEST_SET",
                                          "DATE_INFO"};
  return k;
}

struct Parser {
  File& out;
  std::string include_root;
  Settings settings;
  std::string writer;
  double pending_dt = -1;
  Component* pen = nullptr;  // the block being read, if any

  [[noreturn]] static void fail(const std::string& where, const std::string& what) {
    throw CorpusError(where + ": " + what);
  }

  static double number(const std::string& s, const std::string& where, const std::string& key) {
    const char* b = s.c_str();
    while (std::isspace(static_cast<unsigned char>(*b))) ++b;
    char* end = nullptr;
    const double v = std::strtod(b, &end);
    while (end && std::isspace(static_cast<unsigned char>(*end))) ++end;
    if (end == b || !std::isfinite(v) || (end && *end))
      fail(where, "." + key + " needs a number, not \"" + s + "\"");
    return v;
  }

  // Resolutions and rates outside this are not a tablet's (and would overflow the millimetres).
  static bool positive(double v) { return v >= 1e-3 && v <= 1e7; }

  void sample(const std::string& line, const std::string& where) {
    std::array<double, 8> v{};
    size_t n = 0;
    const char* s = line.c_str();
    while (*s) {
      while (std::isspace(static_cast<unsigned char>(*s))) ++s;
      if (!*s) break;
      char* end = nullptr;
      const double d = std::strtod(s, &end);
      if (end == s || !std::isfinite(d) || std::fabs(d) > 1e9)
        fail(where, "a sample must be numbers, not \"" + line + "\"");
      if (n < v.size()) v[n] = d;
      ++n;
      s = end;
    }
    if (n == 0) return;
    if (n < 2) fail(where, "a sample needs x and y, not \"" + line + "\"");
    pen->xy.push_back({v[0], v[1]});
    const int tc = pen->settings.t_column;
    if (tc >= 0 && size_t(tc) < n && tc < int(v.size())) pen->t.push_back(v[size_t(tc)]);
  }

  void segment(const std::string& args, const std::string& where) {
    Segment seg;
    seg.where = where;
    std::istringstream in(args);
    std::string ranges;
    if (!(in >> seg.hierarchy >> ranges)) fail(where, ".SEGMENT needs a level and a range");
    for (size_t at = 0; at <= ranges.size();) {
      size_t comma = ranges.find(',', at);
      if (comma == std::string::npos) comma = ranges.size();
      seg.ranges.push_back(parse_range(ranges.substr(at, comma - at), where));
      at = comma + 1;
    }
    // The rest: an optional quality word, then an optional quoted label.
    std::string rest;
    std::getline(in, rest);
    size_t i = rest.find_first_not_of(" \t");
    if (i != std::string::npos && rest[i] != '"') {
      size_t e = rest.find_first_of(" \t\"", i);
      seg.quality = rest.substr(i, e == std::string::npos ? std::string::npos : e - i);
      i = e == std::string::npos ? e : rest.find_first_not_of(" \t", e);
    }
    if (i != std::string::npos) {
      if (rest[i] != '"') fail(where, ".SEGMENT's label must be in double quotes");
      bool closed = false;
      for (++i; i < rest.size(); ++i) {
        if (rest[i] == '\\' && i + 1 < rest.size()) {
          seg.text.push_back(rest[++i]);
        } else if (rest[i] == '"') {
          closed = true;
          break;
        } else {
          seg.text.push_back(rest[i]);
        }
      }
      if (!closed) fail(where, ".SEGMENT's label has no closing quote");
    }
    out.segments.push_back(std::move(seg));
  }

  static Bound parse_bound(const std::string& s, const std::string& where) {
    Bound b;
    const size_t colon = s.find(':');
    auto whole = [&](const std::string& part) {
      if (part.empty() || part.size() > 9 ||
          !std::all_of(part.begin(), part.end(), [](char c) { return c >= '0' && c <= '9'; }))
        fail(where, "a .SEGMENT range needs component numbers, not \"" + s + "\"");
      return std::stol(part);
    };
    b.component = size_t(whole(s.substr(0, colon)));
    if (colon != std::string::npos) b.point = whole(s.substr(colon + 1));
    return b;
  }

  static std::array<Bound, 2> parse_range(const std::string& s, const std::string& where) {
    const size_t dash = s.find('-');
    const Bound first = parse_bound(s.substr(0, dash), where);
    const Bound last = dash == std::string::npos ? first : parse_bound(s.substr(dash + 1), where);
    if (last.component < first.component)
      fail(where, "the .SEGMENT range \"" + s + "\" runs backwards");
    return {first, last};
  }

  void keyword(const std::string& key, const std::string& args, const std::string& where,
               int depth) {
    pen = nullptr;
    if (key == "PEN_DOWN" || key == "PEN_UP") {
      Component c;
      c.pen_down = key == "PEN_DOWN";
      c.settings = settings;
      c.writer = writer;
      c.dt_before_ms = pending_dt;
      pending_dt = -1;
      out.components.push_back(std::move(c));
      pen = &out.components.back();
    } else if (key == "DT") {
      pending_dt = number(args, where, key);
      if (pending_dt < 0) fail(where, ".DT must not be negative");
    } else if (key == "SEGMENT") {
      segment(args, where);
    } else if (key == "INCLUDE") {
      std::string name = args;
      name.erase(0, name.find_first_not_of(" \t"));
      name.erase(name.find_last_not_of(" \t") + 1);
      if (name.empty()) fail(where, ".INCLUDE needs a file name");
      if (depth >= kMaxIncludeDepth) fail(where, ".INCLUDE nested too deep");
      if (name.find("..") != std::string::npos || name[0] == '/')
        fail(where, ".INCLUDE " + name + " leaves the include folder");
      const std::string path = include_root + "/" + name;
      std::ifstream in(path, std::ios::binary);
      if (!in) fail(where, ".INCLUDE " + name + ": no such file under " + include_root);
      std::ostringstream buf;
      buf << in.rdbuf();
      run(buf.str(), path, depth + 1);
    } else if (key == "X_POINTS_PER_INCH" || key == "Y_POINTS_PER_INCH" ||
               key == "X_POINTS_PER_MM" || key == "Y_POINTS_PER_MM") {
      double v = number(args, where, key);
      if (!positive(v)) fail(where, "." + key + " must be a positive resolution");
      if (key.find("INCH") != std::string::npos) v /= kMmPerInch;
      (key[0] == 'X' ? settings.x_points_per_mm : settings.y_points_per_mm) = v;
    } else if (key == "POINTS_PER_SECOND") {
      const double v = number(args, where, key);
      if (!positive(v)) fail(where, ".POINTS_PER_SECOND must be a positive rate");
      settings.points_per_second = v;
    } else if (key == "COORD") {
      std::istringstream in(args);
      std::string col;
      int i = 0;
      settings.t_column = -1;
      bool x = false, y = false;
      while (in >> col) {
        if (col == "T") settings.t_column = i;
        x = x || (col == "X" && i == 0);
        y = y || (col == "Y" && i == 1);
        ++i;
      }
      if (!x || !y) fail(where, ".COORD must begin with X Y, not \"" + args + "\"");
    } else if (key == "WRITER_ID") {
      std::istringstream in(args);
      writer.clear();
      in >> writer;
    } else if (!descriptive_keywords().count(key)) {
      fail(where, "unknown keyword ." + key);
    }
  }

  void run(const std::string& text, const std::string& name, int depth) {
    std::istringstream in(text);
    std::string line;
    size_t number = 0;
    while (std::getline(in, line)) {
      ++number;
      if (!line.empty() && line.back() == '\r') line.pop_back();
      const size_t first = line.find_first_not_of(" \t");
      if (first == std::string::npos) continue;
      const std::string where = name + ":" + std::to_string(number);
      if (line[first] == '.' && first + 1 < line.size() &&
          std::isupper(static_cast<unsigned char>(line[first + 1]))) {
        size_t end = first + 1;
        while (end < line.size() &&
               (std::isupper(static_cast<unsigned char>(line[end])) ||
                std::isdigit(static_cast<unsigned char>(line[end])) || line[end] == '_'))
          ++end;
        keyword(line.substr(first + 1, end - first - 1), line.substr(end), where, depth);
      } else if (pen) {
        sample(line, where);
      }
      // Otherwise a continuation of a descriptive keyword's text.
    }
    pen = nullptr;
  }
};

}  // namespace

const char* numbering_name(Numbering n) {
  switch (n) {
    case Numbering::AllBlocks:
      return "every block";
    case Numbering::NonEmptyBlocks:
      return "blocks with samples";
    case Numbering::PenDownOnly:
      return ".PEN_DOWN blocks";
  }
  return "?";
}

File parse(const std::string& text, const std::string& name, const std::string& include_root) {
  File file;
  file.path = name;
  Parser parser{file, include_root, {}, {}, -1, nullptr};
  parser.run(text, name, 0);
  return file;
}

File read_file(const std::string& path, const std::string& include_root) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw CorpusError(path + ": cannot read");
  std::ostringstream buf;
  buf << in.rdbuf();
  return parse(buf.str(), path, include_root);
}

std::vector<size_t> component_index(const File& file, Numbering numbering) {
  std::vector<size_t> index;
  for (size_t i = 0; i < file.components.size(); ++i) {
    const Component& c = file.components[i];
    if (numbering == Numbering::AllBlocks ||
        (numbering == Numbering::NonEmptyBlocks && !c.xy.empty()) ||
        (numbering == Numbering::PenDownOnly && c.pen_down))
      index.push_back(i);
  }
  return index;
}

std::vector<Component> segment_strokes(const File& file, const Segment& segment,
                                       Numbering numbering) {
  const std::vector<size_t> index = component_index(file, numbering);
  const size_t count = index.size();
  std::vector<Component> strokes;
  for (const auto& [first, last] : segment.ranges) {
    if (last.component >= count)
      throw CorpusError(segment.where + ": the range reaches component " +
                        std::to_string(last.component) + " of a file with " +
                        std::to_string(count));
    for (size_t c = first.component; c <= last.component; ++c) {
      const Component& comp = file.components[index[c]];
      if (!comp.pen_down) continue;
      size_t from = 0, to = comp.xy.size();  // [from, to)
      if (c == first.component && first.point >= 0) from = size_t(first.point);
      if (c == last.component && last.point >= 0) to = std::min(to, size_t(last.point) + 1);
      if (from >= to) continue;
      Component part = comp;
      part.xy.assign(comp.xy.begin() + long(from), comp.xy.begin() + long(to));
      if (!comp.t.empty() && comp.t.size() == comp.xy.size())
        part.t.assign(comp.t.begin() + long(from), comp.t.begin() + long(to));
      else
        part.t.clear();
      strokes.push_back(std::move(part));
    }
  }
  return strokes;
}

}  // namespace synth::corpus::unipen
