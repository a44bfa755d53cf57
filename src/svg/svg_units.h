// SVG lengths and viewports: "210mm", "8.5in", "12pt", "300" (px), and the viewBox with its
// preserveAspectRatio, which together map the drawing's user units onto millimetres.
#pragma once
#include <stdexcept>
#include <string>

#include "affine.h"

namespace svg {

constexpr double kMmPerPx = 25.4 / 96;  // CSS pixels: 96 per inch

struct Length {
  double value = 0;
  std::string unit;  // "", "px", "mm", "cm", "in", "pt", "pc", "em", "ex", "%"
};

// False for anything that is not a number followed by one of the units above.
bool parse_length(const std::string& text, Length& out);
// In CSS pixels (SVG user units when there is no viewBox). `percent_of` is what 100% is.
double to_px(const Length& length, double percent_of);
// An absolute length (not %) in millimetres.
bool to_mm(const Length& length, double& mm);

struct ViewBox {
  double x = 0, y = 0, width = 0, height = 0;
};

struct ViewportError : std::invalid_argument {
  using std::invalid_argument::invalid_argument;
};

// Throws ViewportError for a viewBox that is not four numbers with positive width and height.
ViewBox parse_view_box(const std::string& text);

// The map from viewBox coordinates onto a viewport of width x height at the origin, following
// preserveAspectRatio ("xMidYMid meet" when empty, "none", "xMinYMax slice", ...). Throws
// ViewportError for a value it does not know.
Affine viewport_transform(const ViewBox& box, const std::string& preserve_aspect_ratio,
                          double width, double height);

}  // namespace svg
