#include "synth/rnn/dataset.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>

namespace synth::rnn {

Line prepare_line(const std::string& text, const std::vector<std::array<float, 3>>& points,
                  const PrepareOptions& options) {
  Line line;
  line.text = text;
  const double scale = 1.0 / options.x_height_mm;
  double last_x = 0, last_y = 0;  // the last kept point (x-heights)
  double prev_x = 0, prev_y = 0;  // the last emitted point
  bool stroke_start = true;
  for (size_t i = 0; i < points.size(); ++i) {
    const double x = points[i][0] * scale, y = points[i][1] * scale;
    const bool eos = points[i][2] > 0.5 || i + 1 == points.size();
    if (!std::isfinite(x) || !std::isfinite(y)) continue;
    const bool keep = stroke_start || eos || std::hypot(x - last_x, y - last_y) >= options.spacing;
    if (keep) {
      line.offsets.push_back({float(x - prev_x), float(y - prev_y), eos ? 1.0f : 0.0f});
      prev_x = last_x = x;
      prev_y = last_y = y;
    }
    stroke_start = eos;
  }
  return line;
}

bool usable(const Line& line, const PrepareOptions& options) {
  return !line.text.empty() && line.text.size() <= options.max_chars && line.offsets.size() >= 2 &&
         line.offsets.size() <= options.max_points &&
         std::all_of(line.text.begin(), line.text.end(), is_printable_ascii);
}

std::string collect_alphabet(const std::vector<Line>& lines) {
  bool seen[128] = {};
  for (const Line& l : lines)
    for (char c : l.text)
      if (is_printable_ascii(c)) seen[int(c)] = true;
  std::string alphabet;
  for (int c = ' '; c <= '~'; ++c)
    if (seen[c]) alphabet.push_back(char(c));
  return alphabet;
}

Normalisation offset_statistics(const std::vector<Line>& lines) {
  double n = 0, sum[2] = {0, 0}, sq[2] = {0, 0};
  for (const Line& l : lines)
    for (const auto& o : l.offsets)
      for (int d = 0; d < 2; ++d) {
        sum[d] += o[d];
        sq[d] += double(o[d]) * o[d];
        n += d == 0;
      }
  Normalisation norm;
  if (n < 2) return norm;
  for (int d = 0; d < 2; ++d) {
    const double mean = sum[d] / n;
    norm.mean[size_t(d)] = float(mean);
    norm.std[size_t(d)] = float(std::sqrt(std::max(sq[d] / n - mean * mean, 1e-8)));
  }
  return norm;
}

Example encode(const Line& line, const ModelInfo& info) {
  Example ex;
  ex.writer = line.writer;
  for (char c : line.text) {
    const size_t at = info.alphabet.find(c);
    if (at == std::string::npos)
      throw std::invalid_argument(std::string("character '") + c + "' is not in the alphabet");
    ex.chars.push_back(int(at));
  }
  ex.offsets.reserve(line.offsets.size());
  for (const auto& o : line.offsets)
    ex.offsets.push_back({(o[0] - info.norm.mean[0]) / info.norm.std[0],
                          (o[1] - info.norm.mean[1]) / info.norm.std[1], o[2]});
  return ex;
}

BatchOrder::BatchOrder(std::vector<size_t> lengths, size_t batch, uint64_t seed)
    : lengths_(std::move(lengths)), batch_(batch), seed_(seed) {
  if (batch_ == 0 || lengths_.size() < batch_)
    throw std::invalid_argument("need at least " + std::to_string(batch_) +
                                " training lines for one batch, have " +
                                std::to_string(lengths_.size()));
  batches_per_epoch_ = lengths_.size() / batch_;
}

std::vector<std::vector<size_t>> BatchOrder::epoch_batches(uint64_t epoch) const {
  // std::shuffle's result depends on the library; a hand-written Fisher-Yates over mt19937_64
  // keeps the order the same everywhere.
  std::mt19937_64 rng(seed_ * 0x9E3779B97F4A7C15ull + epoch + 1);
  auto shuffle = [&rng](auto& v) {
    for (size_t i = v.size(); i > 1; --i) std::swap(v[i - 1], v[rng() % i]);
  };
  std::vector<size_t> order(lengths_.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = i;
  shuffle(order);
  order.resize(batches_per_epoch_ * batch_);
  // Sort within chunks of 32 batches by length, so a batch holds lines of similar length.
  const size_t chunk = 32 * batch_;
  for (size_t at = 0; at < order.size(); at += chunk) {
    auto end = order.begin() + std::ptrdiff_t(std::min(order.size(), at + chunk));
    std::stable_sort(order.begin() + std::ptrdiff_t(at), end,
                     [this](size_t a, size_t b) { return lengths_[a] < lengths_[b]; });
  }
  std::vector<std::vector<size_t>> batches;
  for (size_t at = 0; at < order.size(); at += batch_)
    batches.emplace_back(order.begin() + std::ptrdiff_t(at),
                         order.begin() + std::ptrdiff_t(at + batch_));
  shuffle(batches);
  return batches;
}

std::vector<size_t> BatchOrder::batch(uint64_t epoch, size_t index) const {
  if (epoch != cached_epoch_) {
    cached_ = epoch_batches(epoch);
    cached_epoch_ = epoch;
  }
  return cached_.at(index);
}

}  // namespace synth::rnn
