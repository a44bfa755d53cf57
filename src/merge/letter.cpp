#include "letter.h"

#include <algorithm>
#include <iomanip>
#include <set>
#include <sstream>

#include "merge/merge.h"
#include "text/layout.h"

namespace merge {

namespace {

constexpr double kReturnAddressScale = 0.8;
constexpr double kMaxShrink = 0.9;

std::string one_decimal(double v) {
  std::ostringstream s;
  s << std::fixed << std::setprecision(1) << v;
  return s.str();
}

ink::Ink write_in_zone(const std::string& text, const text::PageFormat& format,
                       const text::Zone& zone, const char* what, synth::Engine& engine,
                       const synth::Options& options) {
  text::LayoutOptions lo;
  lo.page = text::zone_page(format, zone);
  const text::Layout layout = text::lay_out(text, engine, options, lo);
  if (layout.pages.size() != 1) {
    const double pitch = text::line_pitch_mm(lo.page, options.x_height_mm);
    throw FitError(std::string("the ") + what + " needs " + std::to_string(layout.lines) +
                   " lines, more than its " + std::to_string(static_cast<int>(zone.height_mm)) +
                   " mm tall zone on the " + format.description + " holds at " +
                   one_decimal(pitch) + " mm a line (shorten it or write smaller with --size)");
  }
  // The layout places baselines by typical proportions; a hand with taller capitals or deeper
  // descenders reaches past them. The postal zones are hard limits, so the block moves inside its
  // zone, and one up to 10 % too large is written that much smaller; a larger one is refused.
  ink::Ink ink = layout.pages[0].ink;
  ink::Box b = ink::bounds(ink);
  if (b.empty) return ink;
  const double factor = std::min({1.0, zone.width_mm / b.width(), zone.height_mm / b.height()});
  if (factor < kMaxShrink) {
    throw FitError(std::string("the ") + what + " is " + one_decimal(b.width()) + " x " +
                   one_decimal(b.height()) + " mm written, more than its " +
                   one_decimal(zone.width_mm) + " x " + one_decimal(zone.height_mm) +
                   " mm zone on the " + format.description +
                   " (shorten it or write smaller with --size)");
  }
  if (factor < 1) {
    ink::translate(ink, -b.min_x, -b.min_y);
    ink::scale(ink, factor);
    ink::translate(ink, b.min_x, b.min_y);
    b = ink::bounds(ink);
  }
  const auto inward = [](double low, double high, double zone_lo, double zone_hi) {
    return low < zone_lo ? zone_lo - low : high > zone_hi ? zone_hi - high : 0.0;
  };
  ink::translate(ink, inward(b.min_x, b.max_x, zone.x_mm, zone.right_mm()),
                 inward(b.min_y, b.max_y, zone.y_mm, zone.bottom_mm()));
  return ink;
}

}  // namespace

Letter write_letter(const Document& d, synth::Engine& engine) {
  Letter letter;
  letter.format = text::page_format(d.format);
  const text::PageFormat& f = letter.format;
  letter.ink = write_in_zone(d.text, f, f.text, f.envelope ? "address" : "text", engine, d.options);
  if (d.return_address.find_first_not_of(" \t\r\n") != std::string::npos) {
    if (!f.envelope)
      throw FitError("a return address goes on an envelope, not on a " + f.description);
    synth::Options small = d.options;
    small.x_height_mm *= kReturnAddressScale;
    ink::Ink back =
        write_in_zone(d.return_address, f, f.return_address, "return address", engine, small);
    for (ink::Stroke& s : back.strokes) letter.ink.strokes.push_back(std::move(s));
    letter.ink.text = d.return_address + "\n\n" + letter.ink.text;
  }
  return letter;
}

std::vector<Letter> write_letters(const std::vector<Document>& documents, synth::Engine& engine,
                                  double bed_width_mm, double bed_height_mm, size_t max_problems) {
  std::vector<std::string> problems;
  size_t total = 0;
  auto add = [&](const std::string& p) {
    if (problems.size() < max_problems) problems.push_back(p);
    ++total;
  };
  std::set<std::string> formats;
  for (const Document& d : documents) {
    if (!formats.insert(d.format).second) continue;
    try {
      text::fit_on_bed(text::page_format(d.format), bed_width_mm, bed_height_mm);
    } catch (const std::invalid_argument& e) {
      add(e.what());
    }
  }
  std::vector<Letter> letters;
  for (const Document& d : documents) {
    try {
      letters.push_back(write_letter(d, engine));
    } catch (const std::exception& e) {
      add(d.title + " (line " + std::to_string(d.line) + "): " + e.what());
    }
  }
  if (total > 0) throw MergeError(problems, total);
  return letters;
}

}  // namespace merge
