// One line of text laid out in a writer's hand: glyphs placed with the writer's slant, width and
// spacing, each letter varied a little (so no two are identical), script letters joined where
// they meet on the baseline, and i-dots and t-bars made after the word, as people do.
// Millimetres, baseline at y = 0, y down, starting at x = 0. No timing yet (see motion.h).
#pragma once
#include <string>
#include <vector>

#include "glyph.h"
#include "rng.h"
#include "writer_style.h"

namespace synth::font {

struct LayoutOptions {
  double x_height_mm = 2.5;
  double variation = 1;  // scales the per-letter variation and baseline drift; 0 = none
};

// `text` must be printable ASCII (the engine checks); characters the writer's font lacks come
// from fallback_glyph().
std::vector<Polyline> layout_line(const std::string& text, const WriterStyle& writer,
                                  const LayoutOptions& options, Rng& rng);

// Neatness (Options::bias) to a variation scale: 1 at the default bias (kDefaultBias), twice as
// much 0.7 below it, at most 3, falling towards 0 as the bias grows.
double variation_from_bias(double bias);

}  // namespace synth::font
