// Training data for the network: corpus lines turned into normalised pen offsets and character
// indices, and a deterministic batch order (a function of the seed and the epoch only, so a resumed
// run sees exactly the batches an uninterrupted one would).
#pragma once
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "synth/rnn/network_shape.h"

namespace synth::rnn {

struct PrepareOptions {
  double x_height_mm = 2.5;  // the corpus's x-height: offsets are measured in x-heights
  double spacing = 0.12;     // drop points closer than this (x-heights) to the last kept one
  size_t max_points = 800;   // lines with more points after resampling are left out
  size_t max_chars = 80;
};

// A line as offsets in x-heights: [dx, dy, eos], the first offset from (0, 0) on the baseline.
struct Line {
  std::string text;
  std::vector<std::array<float, 3>> offsets;
  int writer = -1;  // the corpus's writer id (corpus::Record::writer); -1 unknown
};

// Points [x_mm, y_mm, eos] (eos = 1 on the last point of a stroke) to a resampled Line. Stroke
// starts and ends are always kept, so pen lifts survive the resampling.
Line prepare_line(const std::string& text, const std::vector<std::array<float, 3>>& points,
                  const PrepareOptions& options);

// Whether a prepared line is usable for training (not empty, not too long, printable ASCII).
bool usable(const Line& line, const PrepareOptions& options);

// The characters of the lines, sorted (the network's alphabet).
std::string collect_alphabet(const std::vector<Line>& lines);
Normalisation offset_statistics(const std::vector<Line>& lines);

// A line ready for the network: characters as indices, offsets normalised (eos stays 0/1).
struct Example {
  std::vector<int> chars;
  std::vector<std::array<float, 3>> offsets;
  int writer = -1;  // Line::writer: which training writer's style vector it reads
};
// Throws std::invalid_argument naming a character missing from the alphabet.
Example encode(const Line& line, const ModelInfo& info);

// Batches of example indices. Each epoch shuffles with (seed, epoch), groups lines of similar
// length (less padding), and shuffles the batches. Every batch has exactly `batch` lines.
class BatchOrder {
 public:
  BatchOrder(std::vector<size_t> lengths, size_t batch, uint64_t seed);
  size_t batches_per_epoch() const { return batches_per_epoch_; }
  std::vector<size_t> batch(uint64_t epoch, size_t index) const;

 private:
  std::vector<std::vector<size_t>> epoch_batches(uint64_t epoch) const;
  std::vector<size_t> lengths_;
  size_t batch_;
  uint64_t seed_;
  size_t batches_per_epoch_;
  mutable uint64_t cached_epoch_ = UINT64_MAX;
  mutable std::vector<std::vector<size_t>> cached_;
};

}  // namespace synth::rnn
