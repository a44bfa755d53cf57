// The training corpus: lines of text with their ink, as JSON Lines (docs/corpus.md), and readers
// for real online-handwriting formats (IAM-OnDB line-stroke XML, the project's ink JSON) into the
// same Record, so a network trains on any of them through one type.
//
// A record's points are [x, y, eos]: x, y in millimetres (baseline at y = 0, y down, the line
// starting near x = 0), eos = 1 on the last point of each pen-down stroke, else 0.
#pragma once
#include <array>
#include <cstddef>
#include <cstdint>
#include <fstream>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "ink/ink.h"

namespace synth::corpus {

// Thrown for a broken corpus, meta or handwriting file; the message names the file (and line, or
// stroke and point) and says what is wrong.
struct CorpusError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct Record {
  std::string text;
  int writer = -1;   // synthetic writer id (or a real writer's number); -1 when unknown
  std::string font;  // the font the writer was drawn from; "" for real handwriting
  std::vector<std::array<float, 3>> points;  // [x_mm, y_mm, eos]
};

// One record as a single JSON line (no trailing newline), 3 decimals for x and y.
std::string to_json_line(const Record& record);
// Parses one JSON line; throws CorpusError (the message says what is wrong; callers add the line).
Record parse_json_line(const std::string& line);

// Every record of a .jsonl file. Throws CorpusError "<path>:<line>: <what>" on a broken record,
// or when the file cannot be read. Blank lines are skipped.
std::vector<Record> read_corpus(const std::string& path);

// The same, one record at a time, for corpora larger than memory.
class CorpusReader {
 public:
  explicit CorpusReader(const std::string& path);  // throws CorpusError if it cannot be read
  // Reads the next record into `out`; false at the end of the file. Throws CorpusError with the
  // line number on a broken record.
  bool next(Record& out);
  size_t line_number() const { return line_; }

 private:
  std::string path_;
  std::ifstream in_;
  size_t line_ = 0;
};

// DIR/meta.json, written beside train.jsonl and valid.jsonl.
struct Meta {
  uint64_t seed = 0;
  size_t train_lines = 0, valid_lines = 0;
  size_t writers = 0;              // writers in total
  std::vector<int> valid_writers;  // the writers held out for validation
  std::vector<std::string> fonts;  // the fonts used in train
  std::string holdout_font;        // a font only in valid ("" when none)
  double x_height_mm = 0;          // nominal x-height the lines were written at
  // Real handwriting (penscript corpus --unipen); empty / 0 for the synthetic corpus.
  std::string source;                     // where the lines came from, with its credit
  std::vector<std::string> writer_names;  // writer id -> the source's name ("site/writer")
  std::vector<int> test_writers;          // held out for evaluation: never trained or tuned on
  size_t test_lines = 0;
  double rate_hz = 0;  // points per second of pen-down time (0: not resampled in time)
};
std::string meta_to_json(const Meta& meta);
Meta read_meta(const std::string& path);  // throws CorpusError

// Conversions between a record and ink (t is lost going to a record, and 0 coming back).
Record record_from_ink(const ink::Ink& ink, int writer = -1, const std::string& font = "");
ink::Ink ink_from_record(const Record& record);

// The project's ink JSON file (src/ink/ink_json.h) as a record; throws CorpusError.
Record read_ink_json(const std::string& path, int writer = -1);

// IAM-OnDB line-stroke XML (<WhiteboardCaptureSession><StrokeSet><Stroke><Point x= y= time=/>...).
// The raw whiteboard units are kept in the ink (x right, y down, t in seconds from the first
// point); see normalize_line() to bring it to millimetres. The ink's text is the one
// <Transcription><TextLine text="..."> when the file has it (line-stroke files do not; a whole
// form with several is refused). Parsed by Expat with limits; throws CorpusError naming the file
// and the line, stroke or point.
ink::Ink parse_iam_ondb_xml(const std::string& xml_text, const std::string& name = "<xml>");
ink::Ink read_iam_ondb_xml(const std::string& path);

// Brings a line of real handwriting in arbitrary units to the corpus's frame: the start at x = 0,
// the estimated baseline (a robust low percentile of the stroke minima, y down) at y = 0, scaled so
// that the estimated x-height (the median height of the writing's core band) is `x_height_mm`.
void normalize_line(ink::Ink& ink, double x_height_mm);

// Capital (and digit) height over x-height in people's writing. On the UNIPEN training lines the
// top 3 % of the ink of mostly lower-case lines (ascenders, capitals) stands at 1.85 x-heights,
// that of lines of capitals, normalised as if their capitals were small letters, at 1.27: 1.46.
constexpr double kCapitalsInXHeights = 1.5;
// Whether a line's text is mostly capitals and digits (fewer than a quarter of its letters and
// digits lower case): its core band is then the capitals' height.
bool mostly_capitals(const std::string& text);
// normalize_line() for a line whose text is known: a line of mostly capitals is enlarged by
// kCapitalsInXHeights, so that its capitals stand as tall as capitals beside small letters
// instead of at the x-height. Every reader of real handwriting with its text uses this one.
void normalize_text_line(ink::Ink& ink, const std::string& text, double x_height_mm);

// Graves-style offsets for a network: [dx, dy, eos] with the first point's offset from (0, 0).
std::vector<std::array<float, 3>> to_offsets(const Record& record);

}  // namespace synth::corpus
