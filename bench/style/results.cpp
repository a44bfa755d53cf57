#include "results.h"

#include <algorithm>
#include <cctype>
#include <iomanip>
#include <sstream>

#include "ocr.h"

namespace style_bench {
namespace {

std::string fixed(double v, int digits) {
  std::ostringstream s;
  s << std::fixed << std::setprecision(digits) << v;
  return s.str();
}

std::string cer(size_t edits, size_t chars) {
  return chars ? fixed(100.0 * double(edits) / double(chars), 1) + " %" : "-";
}

}  // namespace

Results::Results(const Union& spread, bool ocr, std::string out_dir, std::ostream& out)
    : spread_(spread), ocr_(ocr), dir_(std::move(out_dir)), out_(out) {}

void Results::print_header() const {
  out_ << "| writer | lines | condition | distance (9) | distance (5) | CER | adapt s | adapt cpu "
          "s | note |\n"
          "|---|---:|---|---:|---:|---:|---:|---:|---|\n";
}

Measured Results::ocr(int writer, const std::string& condition, size_t n,
                      const std::vector<ink::Ink>& lines) const {
  Measured m;
  if (!ocr_) return m;
  legibility::CerTally tally;
  std::string tag = "w" + std::to_string(writer) + "-" + std::to_string(n) + "-" + condition;
  std::replace_if(
      tag.begin(), tag.end(), [](char ch) { return !std::isalnum(ch) && ch != '-'; }, '_');
  for (size_t i = 0; i < lines.size(); ++i)
    tally.add(lines[i].text, legibility::ocr(lines[i], kXh, dir_, tag + std::to_string(i)));
  m.edits = tally.edits;
  m.chars = tally.chars;
  return m;
}

Measured Results::add(int writer, const std::string& condition, size_t n,
                      const std::vector<ink::Ink>& lines, const Union& reference, Timing adapt,
                      const std::string& note) {
  Measured m = ocr(writer, condition, n, lines);
  const Union mean = mean_union(lines, kXh);
  m.distance = union_distance(mean, reference, spread_);
  m.distance5 = union_distance(mean, reference, spread_, kTodaysFeatures);
  record(writer, condition, n, m, adapt, note);
  return m;
}

void Results::add_own(int writer, const std::vector<ink::Ink>& pool,
                      const std::vector<ink::Ink>& eval, const Union& reference) {
  Measured m = ocr(writer, "own", 0, eval);
  const Union mean = mean_union(pool, kXh);
  m.distance = union_distance(mean, reference, spread_);
  m.distance5 = union_distance(mean, reference, spread_, kTodaysFeatures);
  record(writer, "the writer's own lines", 0, m, {},
         "distance: its " + std::to_string(pool.size()) + " other lines; CER: the reference");
}

void Results::record(int writer, const std::string& condition, size_t n, const Measured& m,
                     Timing adapt, const std::string& note, bool print) {
  if (n == 0) unsampled_[{writer, condition}] = m;
  const auto key = std::make_pair(n, condition);
  if (std::find(order_.begin(), order_.end(), condition) == order_.end())
    order_.push_back(condition);
  Cell& c = cells_[key];
  c.distance += m.distance;
  c.distance5 += m.distance5;
  c.edits += m.edits;
  c.chars += m.chars;
  ++c.n;
  if (adapt.wall >= 0) c.wall += adapt.wall, c.cpu += adapt.cpu, ++c.adapted;
  if (!print) return;
  out_ << "| " << writer << " | " << (n ? std::to_string(n) : "-") << " | " << condition << " | "
       << fixed(m.distance, 2) << " | " << fixed(m.distance5, 2) << " | "
       << (ocr_ ? cer(m.edits, m.chars) : "-") << " | "
       << (adapt.wall >= 0 ? fixed(adapt.wall, 0) + " | " + fixed(adapt.cpu, 0) : "- | -") << " | "
       << note << " |" << std::endl;
}

void Results::also_at(int writer, size_t n) {
  if (n == 0) return;
  for (const auto& [key, m] : unsampled_)
    if (key.first == writer) record(writer, key.second, n, m, {}, "", false);
}

void Results::print_summary() const {
  out_ << "\n| lines | condition | writers | distance (9) | distance (5) | CER | adapt s | adapt "
          "cpu s |\n"
          "|---:|---|---:|---:|---:|---:|---:|---:|\n";
  std::vector<size_t> sizes;
  for (const auto& [key, c] : cells_)
    if (std::find(sizes.begin(), sizes.end(), key.first) == sizes.end()) sizes.push_back(key.first);
  // The cells without samples only when no size was measured: each size holds them already.
  const auto unsampled = std::find(sizes.begin(), sizes.end(), size_t(0));
  if (sizes.size() > 1 && unsampled != sizes.end()) sizes.erase(unsampled);
  for (size_t n : sizes)
    for (const std::string& condition : order_) {
      auto it = cells_.find({n, condition});
      if (it == cells_.end()) continue;
      const Cell& c = it->second;
      out_ << "| " << (n ? std::to_string(n) : "-") << " | " << condition << " | " << c.n << " | "
           << fixed(c.distance / double(c.n), 2) << " | " << fixed(c.distance5 / double(c.n), 2)
           << " | " << (ocr_ ? cer(c.edits, c.chars) : "-") << " | "
           << (c.adapted ? fixed(c.wall / double(c.adapted), 0) + " | " +
                               fixed(c.cpu / double(c.adapted), 0)
                         : "- | -")
           << " |\n";
    }
}

}  // namespace style_bench
