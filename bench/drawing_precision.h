// The precision test of a drawing (issue 12's test card): an SVG or G-code file placed as
// `penscript plot FILE` places it (where it is, on an A5 page, strokes ordered), run on the virtual
// machine and measured exactly as the handwriting is (precision.h: deviation with the profile's
// backlash, with compensation, without backlash), with the pen-up travel before and after ordering.
#pragma once
#include <nlohmann/json.hpp>
#include <string>

#include "machine/profile.h"
#include "plot/drawing_page.h"

namespace bench {

struct DrawingPrecisionOptions {
  std::string file;  // .svg or G-code
  plot::Order order = plot::Order::kGreedy;
};

// Throws what the reader throws for a bad file, and std::runtime_error when the drawing has no
// strokes or does not fit the machine's travel.
nlohmann::json run_drawing_precision(const machine::Profile& profile,
                                     const DrawingPrecisionOptions& options);

}  // namespace bench
