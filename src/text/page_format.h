// Named page formats for cards, envelopes and letters, each with the area the text goes in, as the
// layout's page settings (text/page.h), so the existing text -> ink path writes them unchanged.
// Envelopes are landscape, with the recipient's address block where postal sorting machines read
// it and an optional return address top-left (docs/merge.md says where each number comes from).
#pragma once
#include <string>
#include <vector>

#include "ink/ink.h"
#include "text/page.h"

namespace text {

// A rectangle on the page, in mm from its top-left corner, y down.
struct Zone {
  double x_mm = 0, y_mm = 0, width_mm = 0, height_mm = 0;
  double right_mm() const { return x_mm + width_mm; }
  double bottom_mm() const { return y_mm + height_mm; }
  bool empty() const { return width_mm <= 0 || height_mm <= 0; }
};

struct PageFormat {
  std::string name;         // "card-a6", "envelope-dl", ...
  std::string description;  // "A6 card, 105 x 148 mm"
  double width_mm = 0, height_mm = 0;
  bool envelope = false;
  Zone text;                     // a card's or letter's writing area; an envelope's address block
  Zone return_address;           // envelopes: top-left; empty otherwise
  std::vector<Zone> keep_clear;  // envelopes: the stamp corner and the barcode strip at the bottom
};

// The formats by name (any case): card-a6, card-a7, card-5x7, envelope-dl, envelope-c5,
// envelope-c6, envelope-us10, a5, a4, letter. Throws std::invalid_argument listing the names.
PageFormat page_format(const std::string& name);
std::vector<std::string> page_format_names();

// The layout's page settings that put text inside `zone` of `format` (its margins are the zone's
// distances from the edges), left aligned, with the default line pitch.
PageOptions zone_page(const PageFormat& format, const Zone& zone);

// How a format lies on the machine's bed (the writable area past the page offset): as it is, or a
// quarter turn clockwise (its left edge along the top of the bed) when only that fits. Throws
// std::invalid_argument naming both sizes when neither fits.
enum class BedPlacement { kAsIs, kRotated };
BedPlacement fit_on_bed(const PageFormat& format, double bed_width_mm, double bed_height_mm);

// Ink in the format's page mm, moved to where it lies on the bed (page mm of the bed).
ink::Ink onto_bed(ink::Ink ink, const PageFormat& format, BedPlacement placement);

}  // namespace text
