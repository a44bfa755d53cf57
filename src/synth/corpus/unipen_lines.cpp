#include "synth/corpus/unipen_lines.h"

#include <algorithm>
#include <cctype>
#include <cmath>

#include "ink/resample.h"
#include "synth/corpus/detokenize.h"
#include "synth/corpus/percentile.h"

namespace synth::corpus::unipen {
namespace {

// A pause between strokes when the site records none (no `.DT`, no time stamps): about what the
// sites that do record it show between letters.
constexpr double kDefaultPenUpSeconds = 0.15;
// A word gap can be several x-heights wide; a stray point lies beyond this many vertical gaps.
constexpr double kStrayHorizontalFactor = 4;
constexpr double kMaxTabletRate = 1000;  // points per second

bool printable(const std::string& s) {
  return !s.empty() && std::all_of(s.begin(), s.end(), [](char c) { return c >= ' ' && c <= '~'; });
}

// Tablet units to millimetres. A site that gives one resolution has square points; one that
// gives none keeps its units (normalisation sets the scale anyway).
std::array<double, 2> mm_per_unit(const Settings& s) {
  double x = s.x_points_per_mm > 0 ? 1 / s.x_points_per_mm : 0;
  double y = s.y_points_per_mm > 0 ? 1 / s.y_points_per_mm : 0;
  if (x == 0) x = y;
  if (y == 0) y = x;
  if (x == 0) x = y = 1;
  return {x, y};
}

// How far apart two strokes are, in units of the gap that makes a stroke stray: people leave wide
// gaps between words, so a horizontal gap counts for less than a vertical one.
double box_gap(const ink::Box& a, const ink::Box& b, double stray_vertical) {
  const double dx = std::max({0.0, a.min_x - b.max_x, b.min_x - a.max_x});
  const double dy = std::max({0.0, a.min_y - b.max_y, b.min_y - a.max_y});
  return std::max(dx / (kStrayHorizontalFactor * stray_vertical), dy / stray_vertical);
}

// The timed ink of the strokes in tablet millimetres, or a reason it has no timing.
Drop timed_ink(const std::vector<Component>& strokes, bool y_up, const LineOptions& o,
               ink::Ink& ink) {
  double clock = 0;
  for (size_t k = 0; k < strokes.size(); ++k) {
    const Component& c = strokes[k];
    if (c.xy.empty()) continue;
    const auto unit = mm_per_unit(c.settings);
    // Time stamps (ms) are believed when they rise at a tablet's rate; some sites' T column holds
    // other numbers, and then the site's stated rate is used.
    bool stamped = c.t.size() == c.xy.size() && c.xy.size() > 1 &&
                   std::is_sorted(c.t.begin(), c.t.end()) && c.t.back() > c.t.front();
    const double stamped_rate =
        stamped ? 1000.0 * double(c.xy.size() - 1) / (c.t.back() - c.t.front()) : 0;
    if (stamped && c.settings.points_per_second > 0 &&
        (stamped_rate < o.min_rate_hz || stamped_rate > kMaxTabletRate))
      stamped = false;
    if (!stamped && c.settings.points_per_second <= 0) return Drop::NoRate;
    const double rate = stamped ? stamped_rate : c.settings.points_per_second;
    if (rate < o.min_rate_hz) return Drop::TooSparse;
    if (!ink.strokes.empty())
      clock += c.dt_before_ms >= 0 ? c.dt_before_ms / 1000.0 : kDefaultPenUpSeconds;
    ink::Stroke s;
    for (size_t i = 0; i < c.xy.size(); ++i) {
      const double t = stamped ? clock + (c.t[i] - c.t.front()) / 1000.0 : clock + double(i) / rate;
      s.push_back({c.xy[i][0] * unit[0], (y_up ? -1 : 1) * c.xy[i][1] * unit[1], t});
    }
    clock = s.back().t;
    ink.strokes.push_back(std::move(s));
  }
  return ink.strokes.empty() ? Drop::NoInk : Drop::Kept;
}

// Whether the pen went back to the left margin and down, as at the start of a new line: a stroke
// that starts more than half the ink's width left of where the writing had reached, and lies below
// most of the ink before it. (Dots and crossings written at the end go back too, but not down.)
bool has_line_return(const ink::Ink& ink) {
  const ink::Box all = ink::bounds(ink);
  double reached = -1e300;
  std::vector<double> ys;
  for (const ink::Stroke& s : ink.strokes) {
    if (!ys.empty() && s.front().x < reached - 0.5 * all.width()) {
      double centre = 0;
      for (const auto& p : s) centre += p.y;
      centre /= double(s.size());
      if (centre > percentile(ys, 0.9)) return true;
    }
    for (const auto& p : s) {
      reached = std::max(reached, p.x);
      ys.push_back(p.y);
    }
  }
  return false;
}

}  // namespace

const char* drop_name(Drop d) {
  switch (d) {
    case Drop::Kept:
      return "kept";
    case Drop::LabelBad:
      return "label BAD";
    case Drop::NotPrintable:
      return "not printable ASCII";
    case Drop::TooShort:
      return "too short";
    case Drop::NoInk:
      return "no ink";
    case Drop::NoRate:
      return "no sampling rate";
    case Drop::NoPenLifts:
      return "no pen lifts";
    case Drop::TooSparse:
      return "sampling too sparse";
    case Drop::StrayPoints:
      return "stray points";
    case Drop::NotOneLine:
      return "not one line";
    case Drop::TooWide:
      return "ink too wide for the text";
    case Drop::TooNarrow:
      return "ink too narrow for the text";
  }
  return "?";
}

int vote_y_down(const std::vector<Component>& strokes) {
  std::vector<double> ys;
  for (const Component& c : strokes)
    for (const auto& p : c.xy) ys.push_back(p[1]);
  if (ys.size() < 20) return 0;
  const double mid = percentile(ys, 0.5);
  const double towards_smaller = mid - percentile(ys, 0.03);
  const double towards_larger = percentile(ys, 0.97) - mid;
  if (towards_smaller > 1.15 * towards_larger) return +1;  // ascenders at smaller y: y grows down
  if (towards_larger > 1.15 * towards_smaller) return -1;
  return 0;
}

double raw_width_ratio(const std::vector<Component>& strokes, size_t chars) {
  ink::Ink raw;  // in millimetres, as the tablet has y
  for (const Component& c : strokes) {
    const auto unit = mm_per_unit(c.settings);
    ink::Stroke s;
    for (const auto& p : c.xy) s.push_back({p[0] * unit[0], p[1] * unit[1], 0});
    raw.strokes.push_back(std::move(s));
  }
  const ink::Box b = ink::bounds(raw);
  if (chars == 0 || !(b.height() > 0)) return 0;
  return b.width() / b.height() / double(chars);
}

CleanLine clean_line(const std::vector<Component>& strokes, const std::string& label,
                     const std::string& quality, bool y_up, const LineOptions& o) {
  CleanLine out;
  out.text = detokenize(label);
  auto drop = [&](Drop d) {
    out.drop = d;
    return out;
  };
  if (quality == "BAD") return drop(Drop::LabelBad);
  if (!printable(out.text)) return drop(Drop::NotPrintable);
  if (out.text.size() < o.min_chars) return drop(Drop::TooShort);
  out.ink.text = out.text;
  if (Drop d = timed_ink(strokes, y_up, o, out.ink); d != Drop::Kept) return drop(d);
  // People lift the pen at least between words; a whole line in one stroke is a tablet that
  // recorded the pen in the air as ink (site atu: one block per page, the lifts drawn as lines).
  // It also drops the rare word really written in one stroke (10 of site hpp's and hpb's).
  if (out.ink.strokes.size() == 1) return drop(Drop::NoPenLifts);

  // Several lines fool the scale estimate below (it takes them for one tall line): find them first.
  if (has_line_return(out.ink)) return drop(Drop::NotOneLine);
  normalize_text_line(out.ink, out.text, o.x_height_mm);
  const double xh = o.x_height_mm;
  std::vector<ink::Box> boxes;
  for (const auto& s : out.ink.strokes)
    boxes.push_back(ink::bounds(ink::Ink{"", {s}}));  // the box of that one stroke
  for (size_t i = 0; i < boxes.size() && boxes.size() > 1; ++i) {
    double nearest = 1e300;
    for (size_t j = 0; j < boxes.size(); ++j)
      if (j != i)
        nearest = std::min(nearest, box_gap(boxes[i], boxes[j], o.stray_gap_x_heights * xh));
    if (nearest > 1) return drop(Drop::StrayPoints);
  }
  std::vector<double> ys;
  for (const auto& s : out.ink.strokes)
    for (const auto& p : s) ys.push_back(p.y);
  if (percentile(ys, 0.98) - percentile(ys, 0.02) > o.max_height_x_heights * xh)
    return drop(Drop::NotOneLine);
  const ink::Box all = ink::bounds(out.ink);
  out.width_per_char = all.width() / xh / double(out.text.size());
  if (out.width_per_char < o.min_width_per_char) return drop(Drop::TooNarrow);
  if (out.width_per_char > o.max_width_per_char) return drop(Drop::TooWide);

  for (auto& s : out.ink.strokes) s = ink::resample_in_time(s, o.rate_hz);
  out.record = record_from_ink(out.ink);
  out.record.text = out.text;
  return out;
}

}  // namespace synth::corpus::unipen
