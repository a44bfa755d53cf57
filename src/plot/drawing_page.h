// A page of handwriting and drawings: text blocks written by a handwriting engine (behind the
// TextWriter interface) and placed drawings, merged in order into one page ink::Ink (page mm, the
// origin at the page's top-left, y down), which the machine transform takes like any handwriting.
#pragma once
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "drawing_file.h"
#include "ink/ink.h"
#include "path_order.h"
#include "placement.h"
#include "synth/default_bias.h"

namespace plot {

struct TextBlock {
  std::string text;  // lines separated by '\n'
  Vec2 at{20, 30};   // where the first line's baseline starts, page mm
  double x_height_mm = 2.5;
  double line_spacing_mm = 0;  // baseline to baseline; 0: 3.2 x the x-height
  double rotate_degrees = 0;   // about `at`
  std::string engine;          // "" : the build's default engine
  std::string style;
  uint64_t seed = 1;
  double bias = synth::kDefaultBias;
};

// Writes a text block: its ink with the first baseline at y = 0, starting at x = 0, in mm.
class TextWriter {
 public:
  virtual ~TextWriter() = default;
  virtual ink::Ink write(const TextBlock& block) = 0;
};

// penscript's own writer (pipeline/block_writer.h) asks synth::make_engine for the block's
// engine and puts its lines one under the other, as written (no wrapping); this library does not
// depend on any engine.

enum class Order { kNone, kGreedy, kTwoOpt };
Order order_from_string(const std::string& name);  // none|greedy|2opt; throws std::invalid_argument

struct PlacedDrawing {
  std::string source;  // the file, for messages
  Drawing drawing;
  Placement placement;
  Order order = Order::kGreedy;
};

struct PageItem {
  enum class Kind { kText, kDrawing };
  Kind kind = Kind::kDrawing;
  TextBlock text;
  PlacedDrawing drawing;
};

struct Page {
  double width_mm = 148, height_mm = 210;  // A5, the paper's machine
  std::vector<PageItem> items;             // drawn in this order
};

struct Composition {
  ink::Ink ink;  // page mm
  std::vector<std::string> notes;
  double pen_up_before_mm = 0,
         pen_up_after_mm = 0;  // the drawings' travel, before and after ordering
};

// Throws what the writer or a placement throws. `writer` may be null when the page has no text.
Composition compose(const Page& page, TextWriter* writer);

}  // namespace plot
