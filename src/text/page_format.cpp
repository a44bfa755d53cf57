#include "page_format.h"

#include <algorithm>
#include <cctype>
#include <sstream>
#include <stdexcept>

namespace text {

namespace {

constexpr double kInch = 25.4;

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
  return s;
}

std::string mm(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

PageFormat sheet(const std::string& name, const std::string& what, double w, double h,
                 double margin) {
  PageFormat f;
  f.name = name;
  f.description = what + ", " + mm(w) + " x " + mm(h) + " mm";
  f.width_mm = w;
  f.height_mm = h;
  f.text = {margin, margin, w - 2 * margin, h - 2 * margin};
  return f;
}

// The return address: top-left, left of the address block's column and above the reading zone.
Zone return_zone(double address_x, double top_clear) {
  return {10, 8, address_x - 15, top_clear - 10};
}

// An envelope's name, description and size; its zones are the postal service's.
PageFormat envelope(const std::string& name, const std::string& what, double w, double h) {
  PageFormat f;
  f.name = name;
  f.description = what + " envelope, " + mm(w) + " x " + mm(h) + " mm";
  f.width_mm = w;
  f.height_mm = h;
  f.envelope = true;
  return f;
}

// Deutsche Post's zones for DIN envelopes (DL, C5, C6): the address at least 15 mm from the left,
// right and bottom edges and 40 mm below the top; the bottom 15 mm is the coding strip for the
// sorting barcode; the stamp corner is 74 x 40 mm at the top right. The block starts right of
// centre (45 % of the width) and in the lower half, as on a hand-addressed envelope.
PageFormat din_envelope(const std::string& name, const std::string& what, double w, double h) {
  PageFormat f = envelope(name, what, w, h);
  const double x = std::max(0.45 * w, 15.0), y = std::max(40.0, h / 2);
  f.text = {x, y, w - 15 - x, h - 15 - y};
  f.return_address = return_zone(x, 40);
  f.keep_clear = {{w - 74, 0, 74, 40}, {0, h - 15, w, 15}};
  return f;
}

// USPS Publication 28: the address inside the OCR read area, 5/8 in to 2 3/4 in above the bottom
// edge with 1/2 in side margins; the barcode clear zone is the bottom 5/8 in of the right-most
// 4 3/4 in. The block starts right of centre and in the lower half; the stamp corner is kept clear
// as on the DIN envelopes.
PageFormat us_envelope(const std::string& name, const std::string& what, double w, double h) {
  PageFormat f = envelope(name, what, w, h);
  const double x = 0.45 * w, y = std::max(h - 2.75 * kInch, h / 2);
  f.text = {x, y, w - 0.5 * kInch - x, h - 0.625 * kInch - y};
  f.return_address = return_zone(x, 40);
  f.keep_clear = {{w - 74, 0, 74, 40},
                  {w - 4.75 * kInch, h - 0.625 * kInch, 4.75 * kInch, 0.625 * kInch}};
  return f;
}

std::vector<PageFormat> all_formats() {
  return {sheet("card-a6", "A6 card", 105, 148, 10),
          sheet("card-a7", "A7 card", 74, 105, 8),
          sheet("card-5x7", "5 x 7 in card", 5 * kInch, 7 * kInch, 10),
          din_envelope("envelope-dl", "DL", 220, 110),
          din_envelope("envelope-c5", "C5", 229, 162),
          din_envelope("envelope-c6", "C6", 162, 114),
          us_envelope("envelope-us10", "US #10", 9.5 * kInch, 4.125 * kInch),
          sheet("a5", "A5 letter", 148, 210, 12),
          sheet("a4", "A4 letter", 210, 297, 12),
          sheet("letter", "US Letter", 215.9, 279.4, 12)};
}

}  // namespace

std::vector<std::string> page_format_names() {
  std::vector<std::string> names;
  for (const PageFormat& f : all_formats()) names.push_back(f.name);
  return names;
}

PageFormat page_format(const std::string& name) {
  const std::string n = lower(name);
  for (const PageFormat& f : all_formats()) {
    if (f.name == n) return f;
  }
  std::string list;
  for (const std::string& f : page_format_names()) list += (list.empty() ? "" : ", ") + f;
  throw std::invalid_argument("unknown format '" + name + "' (" + list + ")");
}

PageOptions zone_page(const PageFormat& format, const Zone& zone) {
  PageOptions page;
  page.width_mm = format.width_mm;
  page.height_mm = format.height_mm;
  page.margin_left_mm = zone.x_mm;
  page.margin_top_mm = zone.y_mm;
  page.margin_right_mm = format.width_mm - zone.right_mm();
  page.margin_bottom_mm = format.height_mm - zone.bottom_mm();
  return page;
}

BedPlacement fit_on_bed(const PageFormat& format, double bed_width_mm, double bed_height_mm) {
  const double w = format.width_mm, h = format.height_mm;
  if (w <= bed_width_mm && h <= bed_height_mm) return BedPlacement::kAsIs;
  if (h <= bed_width_mm && w <= bed_height_mm) return BedPlacement::kRotated;
  throw std::invalid_argument("the " + format.description + " does not fit the machine's bed (" +
                              mm(bed_width_mm) + " x " + mm(bed_height_mm) +
                              " mm past its page offset) either way round");
}

ink::Ink onto_bed(ink::Ink ink, const PageFormat& format, BedPlacement placement) {
  if (placement == BedPlacement::kAsIs) return ink;
  // A quarter turn clockwise: the page's top-left corner goes to the bed's top-right.
  for (ink::Stroke& s : ink.strokes) {
    for (ink::Point& p : s) {
      const double x = p.x;
      p.x = format.height_mm - p.y;
      p.y = x;
    }
  }
  return ink;
}

}  // namespace text
