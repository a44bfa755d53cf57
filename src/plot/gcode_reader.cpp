#include "gcode_reader.h"

#include <array>
#include <cctype>
#include <charconv>
#include <cmath>
#include <fstream>
#include <iterator>
#include <optional>
#include <sstream>

#include "geometry.h"
#include "svg/flatten.h"

namespace plot {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kMaxCoordinateMm = 1e6;  // a kilometre: anything beyond is a broken file
constexpr size_t kMaxWarnings = 20;

struct Word {
  char letter;
  double value;
  std::string text;  // as written, for messages ("G18")
};

[[noreturn]] void fail(int line, const std::string& what) {
  throw GcodeError("line " + std::to_string(line) + ": " + what, line);
}

// A line's words, with comments, line numbers and checksums removed.
std::vector<Word> tokenize(const std::string& raw, int line) {
  std::string s;
  s.reserve(raw.size());
  for (size_t i = 0; i < raw.size(); ++i) {
    const char c = raw[i];
    if (c == ';') break;
    if (c == '(') {
      const size_t close = raw.find(')', i);
      if (close == std::string::npos) fail(line, "comment '(' is never closed");
      i = close;
      continue;
    }
    if (c == '*') break;  // checksum: "*57" to the end of the line (not verified)
    s += c;
  }
  std::vector<Word> words;
  size_t i = 0;
  auto skip_space = [&] {
    while (i < s.size() && (s[i] == ' ' || s[i] == '\t' || s[i] == '\r')) ++i;
  };
  for (skip_space(); i < s.size(); skip_space()) {
    const char c = s[i];
    if (c == '%' && words.empty()) return {};  // tape mark
    if (!std::isalpha(static_cast<unsigned char>(c))) {
      fail(line, std::string("expected a letter, found '") + c + "'");
    }
    const char letter = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
    ++i;
    skip_space();
    // A number as G-code writes it: sign, digits, one point; no exponents, no inf or nan.
    std::string number;
    if (i < s.size() && (s[i] == '+' || s[i] == '-')) number += s[i++];
    bool digits = false, point = false;
    while (i < s.size()) {
      if (std::isdigit(static_cast<unsigned char>(s[i]))) {
        digits = true;
      } else if (s[i] == '.' && !point) {
        point = true;
      } else {
        break;
      }
      number += s[i++];
    }
    if (!digits) fail(line, std::string("'") + letter + "' is not followed by a number");
    if (number[0] == '+') number.erase(0, 1);
    double value = 0;
    const auto result = std::from_chars(number.data(), number.data() + number.size(), value);
    if (result.ec != std::errc() || !std::isfinite(value)) {
      fail(line, std::string("bad number after '") + letter + "'");
    }
    words.push_back({letter, value, letter + number});
  }
  return words;
}

bool is_code(const Word& w, double code) {
  return std::abs(w.value - code) < 1e-9;
}

enum class PenSource { kZ, kServo, kMotion, kNone };

// Which pen dialect a file speaks: servo commands anywhere win, then Z words, then (optionally)
// the G0-travels, G1-draws convention. Decided up front, so that a servo file's stray Z0 does not
// put the pen down.
PenSource detect_pen_source(const std::vector<std::vector<Word>>& lines,
                            const GcodeOptions& options) {
  bool z = false;
  for (const auto& words : lines) {
    for (const Word& w : words) {
      if (w.letter == 'M' && (is_code(w, 3) || is_code(w, 5) || is_code(w, 300)))
        return PenSource::kServo;
      if (w.letter == 'Z') z = true;
    }
  }
  if (z) return PenSource::kZ;
  return options.motion_implies_pen_when_no_pen_commands ? PenSource::kMotion : PenSource::kNone;
}

class Reader {
 public:
  Reader(const GcodeOptions& options, PenSource source) : options_(options), source_(source) {}

  // Returns false after M2/M30.
  bool line(const std::vector<Word>& words, int n) {
    line_ = n;
    std::array<std::optional<double>, 26> params{};
    std::vector<const Word*> g_codes, m_codes;
    for (const Word& w : words) {
      switch (w.letter) {
        case 'N':
          break;
        case 'G':
          g_codes.push_back(&w);
          break;
        case 'M':
          m_codes.push_back(&w);
          break;
        case 'X':
        case 'Y':
        case 'Z':
        case 'I':
        case 'J':
        case 'R':
        case 'F':
        case 'S':
        case 'P': {
          auto& slot = params[w.letter - 'A'];
          if (slot) fail(n, std::string("'") + w.letter + "' appears twice");
          slot = w.value;
          break;
        }
        default:
          unsupported(w.text);
      }
    }
    auto param = [&](char c) { return params[c - 'A']; };
    if (param('S')) spindle_ = param('S');

    bool set_position = false;
    for (const Word* g : g_codes) {
      const double v = g->value;
      if (is_code(*g, 0) || is_code(*g, 1) || is_code(*g, 2) || is_code(*g, 3)) {
        motion_ = static_cast<int>(v);
      } else if (is_code(*g, 4) || is_code(*g, 17) || is_code(*g, 94)) {
        // dwell, XY plane, feed per minute: nothing to draw
      } else if (is_code(*g, 20)) {
        unit_ = 25.4;
      } else if (is_code(*g, 21)) {
        unit_ = 1.0;
      } else if (is_code(*g, 90)) {
        relative_ = false;
      } else if (is_code(*g, 91)) {
        relative_ = true;
      } else if (is_code(*g, 90.1)) {
        absolute_centre_ = true;
      } else if (is_code(*g, 91.1)) {
        absolute_centre_ = false;
      } else if (is_code(*g, 92)) {
        set_position = true;
      } else if (is_code(*g, 18) || is_code(*g, 19)) {
        fail(n, g->text + ": only arcs in the XY plane (G17) are supported");
      } else {
        unsupported(g->text);
      }
    }
    for (const Word* m : m_codes) {
      if (is_code(*m, 2) || is_code(*m, 30)) {
        pen(false);
        return false;
      }
      if (is_code(*m, 3)) {
        // M3 S0 is pen up in the grbl servo builds; M3 before any S is pen down.
        if (source_ == PenSource::kServo) pen(spindle_.value_or(1) > 0);
      } else if (is_code(*m, 5)) {
        if (source_ == PenSource::kServo) pen(false);
      } else if (is_code(*m, 300)) {
        // Makeblock / 4xiDraw: S30 lowers the pen, S50 raises it; in between, nearer wins.
        if (!param('S')) fail(n, "M300 needs an S value (S30 pen down, S50 pen up)");
        if (source_ == PenSource::kServo) pen(*param('S') < 40);
      } else if (is_code(*m, 0) || is_code(*m, 1) || is_code(*m, 84) || is_code(*m, 18) ||
                 is_code(*m, 17)) {
        // pauses, motors on/off: nothing to draw
      } else {
        unsupported(m->text);
      }
    }

    const bool has_axes = param('X') || param('Y') || param('Z');
    if (set_position) {
      // G92: the current point is now called what the words say.
      if (param('X')) offset_[0] = position_[0] - *param('X') * unit_;
      if (param('Y')) offset_[1] = position_[1] - *param('Y') * unit_;
      if (param('Z')) offset_[2] = position_[2] - *param('Z') * unit_;
      return true;
    }
    const bool arc_words = param('I') || param('J') || param('R');
    if (!has_axes && !arc_words) return true;
    if (!has_axes && !(motion_ == 2 || motion_ == 3)) fail(n, "I, J or R without an arc (G2/G3)");

    std::array<double, 3> target = position_;
    for (int a = 0; a < 3; ++a) {
      const auto v = param("XYZ"[a]);
      if (!v) continue;
      target[a] = relative_ ? position_[a] + *v * unit_ : *v * unit_ + offset_[a];
      if (std::abs(target[a]) > kMaxCoordinateMm) fail(n, "coordinate out of range");
    }
    const bool z_given = param('Z').has_value();
    if (motion_ == 0 || motion_ == 1) {
      move(target, z_given, {});
    } else {
      arc(target, z_given, param('I'), param('J'), param('R'));
    }
    return true;
  }

  GcodeReading finish(size_t lines) {
    pen(false);
    GcodeReading r;
    r.ink = std::move(ink_);
    if (options_.flip_y) {
      for (ink::Stroke& s : r.ink.strokes) {
        for (ink::Point& p : s) p.y = -p.y;
      }
    }
    if (source_ == PenSource::kNone && r.ink.strokes.empty()) {
      warnings_.push_back("no pen commands (Z, M3/M5, M300) in the file: nothing is drawn");
    }
    if (skipped_ > kMaxWarnings) {
      warnings_.push_back("... and " + std::to_string(skipped_ - kMaxWarnings) + " more skipped");
    }
    r.warnings = std::move(warnings_);
    r.lines = lines;
    return r;
  }

 private:
  void unsupported(const std::string& code) {
    if (!options_.lenient) fail(line_, "unsupported " + code + " (--lenient skips unknown codes)");
    if (++skipped_ <= kMaxWarnings) {
      warnings_.push_back("line " + std::to_string(line_) + ": skipped unsupported " + code);
    }
  }

  bool z_is_down(double z) const {
    return options_.z_rule == GcodeOptions::ZRule::kDownAtOrBelow ? z <= options_.pen_down_z + 1e-9
                                                                  : z >= options_.pen_down_z - 1e-9;
  }

  void pen(bool down) {
    if (down == down_) return;
    down_ = down;
    if (down) {
      ink_.strokes.emplace_back();
      add_point(position_[0], position_[1]);
    }
  }

  void add_point(double x, double y) {
    if (++points_ > options_.max_points) {
      fail(line_, "more than " + std::to_string(options_.max_points) + " points: file too large");
    }
    ink_.strokes.back().push_back({x, y, 0});
  }

  // The pen state a move ends with; a move is drawn only if the pen is down at both ends, so a
  // ramp down or up (X, Y and Z together) is travel.
  bool pen_after(bool z_given, double z) const {
    if (source_ == PenSource::kZ && z_given) return z_is_down(z);
    if (source_ == PenSource::kMotion) return motion_ != 0;
    return down_;
  }

  void move(const std::array<double, 3>& target, bool z_given, const std::vector<Vec2>& path) {
    if (source_ == PenSource::kMotion) pen(motion_ != 0);  // G1 draws from where it starts
    const bool after = pen_after(z_given, target[2]);
    const bool drawn = down_ && after;
    if (!drawn) pen(false);
    if (drawn) {
      for (const Vec2& p : path) add_point(p.x, p.y);
      add_point(target[0], target[1]);
    }
    position_ = target;
    pen(after);
  }

  void arc(const std::array<double, 3>& target, bool z_given, std::optional<double> i,
           std::optional<double> j, std::optional<double> r) {
    const Vec2 start{position_[0], position_[1]}, end{target[0], target[1]};
    const bool clockwise = motion_ == 2;
    Vec2 centre;
    double radius;
    if (r) {
      if (i || j) fail(line_, "an arc has either R or I/J, not both");
      radius = *r * unit_;
      const double dx = end.x - start.x, dy = end.y - start.y, d = std::hypot(dx, dy);
      if (d < 1e-9) fail(line_, "an R arc cannot be a full circle (use I/J)");
      if (d > 2 * std::abs(radius) + 1e-6)
        fail(line_, "the arc's R is smaller than half its chord");
      // The centre is on the chord's bisector; R < 0 asks for the arc over 180 degrees.
      const double h = std::sqrt(std::max(0.0, radius * radius - d * d / 4));
      double side = clockwise ? -1 : 1;
      if (radius < 0) side = -side;
      centre = {(start.x + end.x) / 2 - side * h * dy / d,
                (start.y + end.y) / 2 + side * h * dx / d};
      radius = std::abs(radius);
    } else {
      if (!i && !j) fail(line_, "G2/G3 needs I/J (the centre) or R (the radius)");
      if (absolute_centre_) {  // G90.1: I and J are coordinates; a missing one is the start's
        centre = {i ? *i * unit_ + offset_[0] : start.x, j ? *j * unit_ + offset_[1] : start.y};
      } else {
        centre = {start.x + i.value_or(0) * unit_, start.y + j.value_or(0) * unit_};
      }
      radius = std::hypot(start.x - centre.x, start.y - centre.y);
      const double end_radius = std::hypot(end.x - centre.x, end.y - centre.y);
      // grbl's tolerance: the end point may be off the circle by 0.5 mm and 0.1 %.
      const double delta = std::abs(end_radius - radius);
      if (delta > 0.5 && delta > 0.001 * radius) {
        fail(line_, "the arc's end point is not on its circle (radii differ by " +
                        std::to_string(delta) + " mm)");
      }
      if (radius < 1e-9) fail(line_, "the arc has zero radius");
    }
    const double a0 = std::atan2(start.y - centre.y, start.x - centre.x);
    const double a1 = std::atan2(end.y - centre.y, end.x - centre.x);
    double sweep = a1 - a0;
    if (clockwise) {
      if (sweep >= -1e-12) sweep -= 2 * kPi;
    } else {
      if (sweep <= 1e-12) sweep += 2 * kPi;
    }
    // Same start and end angle: the sweep is a full turn (the I/J form's full circle).
    std::vector<Vec2> path;
    svg::flatten_circular_arc(centre, radius, a0, sweep, options_.arc_tolerance_mm, path);
    path.pop_back();  // the last point is the target, exactly
    move(target, z_given, path);
  }

  const GcodeOptions& options_;
  PenSource source_;
  ink::Ink ink_;
  std::vector<std::string> warnings_;
  size_t skipped_ = 0;
  size_t points_ = 0;
  int line_ = 0;
  int motion_ = 0;  // grbl starts in G0
  double unit_ = 1.0;
  bool relative_ = false;
  bool absolute_centre_ = false;
  std::optional<double> spindle_;
  bool down_ = false;
  std::array<double, 3> position_{0, 0, 0};
  std::array<double, 3> offset_{0, 0, 0};  // G92
};

}  // namespace

GcodeReading read_gcode(const std::string& text, const GcodeOptions& options) {
  if (text.size() > options.max_bytes) {
    throw GcodeError("G-code is " + std::to_string(text.size()) + " bytes; the limit is " +
                         std::to_string(options.max_bytes),
                     0);
  }
  if (!(options.arc_tolerance_mm > 0)) throw GcodeError("the arc tolerance must be positive", 0);
  if (text.find('\0') != std::string::npos)
    throw GcodeError("not a text file (it has NUL bytes)", 0);
  std::vector<std::vector<Word>> lines;
  std::istringstream in(text);
  std::string raw;
  int n = 0;
  // Up to M2/M30: what follows the end of the program is not read (and may be anything).
  auto ends = [](const std::vector<Word>& words) {
    for (const Word& w : words) {
      if (w.letter == 'M' && (is_code(w, 2) || is_code(w, 30))) return true;
    }
    return false;
  };
  while (std::getline(in, raw)) {
    lines.push_back(tokenize(raw, ++n));
    if (ends(lines.back())) break;
  }

  Reader reader(options, detect_pen_source(lines, options));
  size_t read = 0;
  for (size_t k = 0; k < lines.size(); ++k) {
    ++read;
    if (!reader.line(lines[k], static_cast<int>(k + 1))) break;
  }
  return reader.finish(read);
}

GcodeReading load_gcode(const std::string& path, const GcodeOptions& options) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw GcodeError("cannot read " + path, 0);
  in.seekg(0, std::ios::end);
  const auto size = in.tellg();
  if (size < 0) throw GcodeError("cannot read " + path, 0);
  if (static_cast<size_t>(size) > options.max_bytes) {
    throw GcodeError(path + " is " + std::to_string(static_cast<size_t>(size)) +
                         " bytes; the limit is " + std::to_string(options.max_bytes),
                     0);
  }
  in.seekg(0);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  try {
    return read_gcode(text, options);
  } catch (const GcodeError& e) {
    throw GcodeError(path + ": " + e.what(), e.line);
  }
}

}  // namespace plot
