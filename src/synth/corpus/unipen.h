// UNIPEN online handwriting files (Guyon et al., "UNIPEN project of on-line data exchange and
// recognizer benchmarks", ICPR 1994): a keyword format in which `.PEN_DOWN` / `.PEN_UP` blocks of
// samples are numbered components and `.SEGMENT` lines label ranges of them with text.
//
// This reads one segment file (a `.dat` under `data/`) with everything it `.INCLUDE`s, in order, as
// the format's state machine: a keyword such as `.X_POINTS_PER_INCH` holds for the components
// after it. Nothing here judges the ink; unipen_lines.h turns segments into clean lines.
#pragma once
#include <array>
#include <cstddef>
#include <string>
#include <vector>

#include "synth/corpus/corpus.h"

namespace synth::corpus::unipen {

// The recording settings in force when a component was read.
struct Settings {
  double x_points_per_mm = 0, y_points_per_mm = 0;  // 0: the site did not say
  double points_per_second = 0;                     // 0: the site did not say
  int t_column = -1;                                // the `T` column of `.COORD`, -1 if none
};

struct Component {
  bool pen_down = true;
  std::vector<std::array<double, 2>> xy;  // raw tablet units, as recorded
  std::vector<double> t;                  // the T column (ms) where `.COORD` has one, else empty
  double dt_before_ms = -1;               // `.DT` just before it (the pause), -1 if none
  Settings settings;
  std::string writer;  // `.WRITER_ID` in force
};

// One end of a `.SEGMENT` range: a component, and optionally a point within it.
struct Bound {
  size_t component = 0;
  long point = -1;  // -1: the whole component
};

struct Segment {
  std::string hierarchy;  // TEXT, WORD, ...
  std::vector<std::array<Bound, 2>> ranges;
  std::string quality;  // GOOD, OK, BAD, ? (as written)
  std::string text;     // as labelled (still tokenised: "wasn ' t")
  std::string where;    // "file:line" of the `.SEGMENT`, for messages
};

struct File {
  std::string path;
  std::vector<Component> components;  // every `.PEN_DOWN` and `.PEN_UP` block, in order
  std::vector<Segment> segments;
};

// How a site counts components in `.SEGMENT` ranges: every `.PEN_DOWN` and `.PEN_UP` block, only
// the blocks that hold samples (site lex: an empty `.PEN_UP` is no component), or only the
// `.PEN_DOWN` ones. The format does not say; sites differ (docs/corpus.md).
enum class Numbering { AllBlocks, NonEmptyBlocks, PenDownOnly };
const char* numbering_name(Numbering n);
// Component number k under `numbering` is file.components[component_index(file, numbering)[k]].
std::vector<size_t> component_index(const File& file, Numbering numbering);

// Reads `path` and its includes; `.INCLUDE name` is looked up under `include_root`. Throws
// CorpusError "<file>:<line>: <what>" for an unknown keyword, a sample that is not numbers, a
// malformed `.SEGMENT`, a missing include, or includes nested too deep.
File read_file(const std::string& path, const std::string& include_root);
// The same from text already in memory (includes still come from disk); for tests and fuzzing.
File parse(const std::string& text, const std::string& name, const std::string& include_root);

// The pen-down ink a segment covers under `numbering`: one stroke per `.PEN_DOWN` component in
// its ranges, cut to the points a range names. Pen-up components are left out (their samples are
// the pen in the air). Throws CorpusError "<file>:<line>: ..." for a range outside the file.
std::vector<Component> segment_strokes(const File& file, const Segment& segment,
                                       Numbering numbering);

}  // namespace synth::corpus::unipen
