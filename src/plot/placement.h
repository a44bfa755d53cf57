// Where a drawing goes on the page: scaled, turned, then moved so that its bounding box's top-left
// corner is at `at` (or, with anchor kDocument, so that its own origin is); with `fit`, scaled
// instead to the largest size that fits a box of that size at `at`, centred in it.
#pragma once
#include <optional>
#include <stdexcept>
#include <string>

#include "geometry.h"
#include "ink/ink.h"

namespace plot {

struct Placement {
  enum class Anchor { kBounds, kDocument };
  Vec2 at{0, 0};              // page mm
  double scale = 1;           // ignored with fit
  double rotate_degrees = 0;  // positive turns x toward y (clockwise on the page, y down)
  std::optional<Vec2> fit;    // width and height of the box to fit into, mm
  Anchor anchor = Anchor::kBounds;
};

// Throws std::invalid_argument for a scale or fit size that is not positive and finite.
ink::Ink place(const ink::Ink& drawing, const Placement& placement);

// "12.5,30" -> {12.5, 30} (also "12.5x30" for sizes); throws std::invalid_argument.
Vec2 parse_pair(const std::string& text, const std::string& what);

}  // namespace plot
