#include "lines.h"

#include <algorithm>
#include <map>

#include "line_features.h"
#include "synth/font/rng.h"

namespace humanlike {

std::vector<Line> pick_lines(const std::vector<synth::corpus::Record>& records, size_t n,
                             size_t max_chars, double rate_hz, uint64_t seed,
                             const std::function<bool(const std::string&)>& writable) {
  std::map<int, std::vector<const synth::corpus::Record*>> by_writer;
  for (const auto& r : records)
    if (r.text.size() >= 6 && r.text.size() <= max_chars && writable(r.text))
      by_writer[r.writer].push_back(&r);
  synth::font::Rng rng(seed);
  for (auto& [writer, list] : by_writer)
    for (size_t i = list.size(); i > 1; --i) std::swap(list[i - 1], list[rng.index(i)]);
  std::vector<Line> out;
  for (size_t round = 0; out.size() < n; ++round) {
    bool any = false;
    for (const auto& [writer, list] : by_writer) {
      if (round >= list.size() || out.size() >= n) continue;
      any = true;
      Line line{synth::corpus::ink_from_record(*list[round]), writer};
      stamp_times(line.ink, rate_hz);
      out.push_back(std::move(line));
    }
    if (!any) break;
  }
  return out;
}

std::vector<Line> write_like(synth::Engine& engine, const std::vector<Line>& people,
                             synth::Options options, uint64_t seed) {
  std::map<int, std::vector<size_t>> by_writer;
  for (size_t i = 0; i < people.size(); ++i) by_writer[people[i].writer].push_back(i);
  std::vector<Line> out(people.size());
  for (const auto& [writer, indices] : by_writer) {
    std::vector<std::string> texts;
    for (size_t i : indices) texts.push_back(people[i].ink.text);
    options.seed = seed + uint64_t(writer);
    options.writer_seed = options.seed;
    std::vector<ink::Ink> ink = engine.write_lines(texts, options);
    for (size_t j = 0; j < indices.size(); ++j) {
      ink[j].text = texts[j];
      out[indices[j]] = {std::move(ink[j]), writer};
    }
  }
  return out;
}

}  // namespace humanlike
