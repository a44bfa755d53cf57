#include "synth/corpus/unipen_corpus.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "synth/corpus/unipen_sheet.h"

namespace synth::corpus::unipen {
namespace fs = std::filesystem;
namespace {

// A line of text reads 0.15-0.8 in raw width over height per character (0.2-0.5 typical); ink
// of another line, or of many, falls far outside.
bool plausible_ratio(double r) {
  return r > 0.15 && r < 0.8;
}

// How well a numbering fits a file, best first: every range inside the file; then how many of
// its longer lines get ink of a line's shape; then how much of the file's pen-down ink its text
// segments cover (a numbering that counts empty pen-up blocks the site does not count reaches
// only part of the file, and still cuts line-shaped pieces from it).
struct Fit {
  bool inside = true;
  size_t plausible = 0;
  double coverage = 0;
  bool operator>(const Fit& o) const {
    if (inside != o.inside) return inside;
    if (plausible != o.plausible) return plausible > o.plausible;
    return coverage > o.coverage + 1e-9;
  }
};

Fit numbering_fit(const File& file, Numbering n) {
  Fit fit;
  std::set<const Component*> covered;
  for (const Segment& s : file.segments) {
    if (s.hierarchy != "TEXT") continue;
    try {
      const auto strokes = segment_strokes(file, s, n);
      if (s.text.size() >= 12 && plausible_ratio(raw_width_ratio(strokes, s.text.size())))
        ++fit.plausible;
    } catch (const CorpusError&) {
      fit.inside = false;
    }
  }
  // Coverage, by component: which pen-down blocks the ranges reach under this numbering.
  const std::vector<size_t> index = component_index(file, n);
  size_t pen_down = 0;
  for (const Component& c : file.components)
    if (c.pen_down && !c.xy.empty()) ++pen_down;
  for (const Segment& s : file.segments)
    if (s.hierarchy == "TEXT")
      for (const auto& [first, last] : s.ranges)
        for (size_t c = first.component; c <= last.component && c < index.size(); ++c) {
          const Component& comp = file.components[index[c]];
          if (comp.pen_down && !comp.xy.empty()) covered.insert(&comp);
        }
  fit.coverage = pen_down ? double(covered.size()) / double(pen_down) : 0;
  return fit;
}

struct FileLines {
  File file;
  Numbering numbering = Numbering::AllBlocks;
};

std::vector<std::string> segment_files(const fs::path& site_dir) {
  std::vector<std::string> out;
  for (const auto& e : fs::recursive_directory_iterator(site_dir))
    if (e.is_regular_file() && e.path().extension() == ".dat") out.push_back(e.path().string());
  std::sort(out.begin(), out.end());
  return out;
}

uint64_t fnv1a(const std::string& s, uint64_t seed) {
  uint64_t h = 1469598103934665603ull ^ (seed * 0x9E3779B97F4A7C15ull);
  for (unsigned char c : s) {
    h ^= c;
    h *= 1099511628211ull;
  }
  h ^= h >> 29;
  h *= 0xBF58476D1CE4E5B9ull;
  h ^= h >> 32;
  return h;
}

std::string file_stem(const std::string& path) {
  return fs::path(path).stem().string();
}

// "ROOT/data/8/x.dat:5" as "data/8/x.dat:5": the sheet names files within the release.
std::string relative_to(const std::string& where, const std::string& root) {
  std::string prefix = root;
  if (!prefix.empty() && prefix.back() != '/') prefix.push_back('/');
  return where.rfind(prefix, 0) == 0 ? where.substr(prefix.size()) : where;
}

}  // namespace

int writer_split(const std::string& writer, uint64_t seed, double valid_fraction,
                 double test_fraction) {
  const double u = double(fnv1a(writer, seed) >> 11) / double(1ull << 53);
  if (u < test_fraction) return 2;
  if (u < test_fraction + valid_fraction) return 1;
  return 0;
}

CorpusReport build_corpus(const CorpusOptions& o,
                          const std::function<void(const std::string&)>& progress) {
  const fs::path root(o.root);
  const fs::path include = root / "include";
  if (!fs::is_directory(root / "data") || !fs::is_directory(include))
    throw CorpusError(o.root + ": not a UNIPEN release (no data/ and include/ folders in it)");
  std::vector<fs::path> site_dirs;
  for (const auto& cat : fs::directory_iterator(root / "data"))
    if (cat.is_directory())
      for (const auto& site : fs::directory_iterator(cat.path()))
        if (site.is_directory() && (o.sites.empty() || std::count(o.sites.begin(), o.sites.end(),
                                                                  site.path().filename().string())))
          site_dirs.push_back(site.path());
  std::sort(site_dirs.begin(), site_dirs.end());
  if (site_dirs.empty()) throw CorpusError(o.root + ": no sites under data/");

  fs::create_directories(o.out_dir);
  const char* names[3] = {"train.jsonl", "valid.jsonl", "test.jsonl"};
  std::ofstream outs[3];
  for (int i = 0; i < 3; ++i) {
    outs[i].open(fs::path(o.out_dir) / names[i], std::ios::trunc | std::ios::binary);
    if (!outs[i]) throw CorpusError(o.out_dir + ": cannot write " + names[i]);
  }

  CorpusReport report;
  std::map<std::string, int> writer_ids;  // "site/writer" -> id, in order of first appearance
  std::set<int> split_writers[3];
  size_t split_lines[3] = {0, 0, 0};
  std::vector<std::string> writer_names;

  for (const fs::path& site_dir : site_dirs) {
    SiteReport site;
    site.site = site_dir.filename().string();
    if (progress) progress(site.site);
    std::vector<FileLines> files;
    for (const std::string& path : segment_files(site_dir)) {
      ++site.files;
      try {
        FileLines fl{read_file(path, include.string()), Numbering::AllBlocks};
        Fit best = numbering_fit(fl.file, Numbering::AllBlocks);
        for (Numbering n : {Numbering::NonEmptyBlocks, Numbering::PenDownOnly})
          if (Fit fit = numbering_fit(fl.file, n); fit > best) {
            best = fit;
            fl.numbering = n;
          }
        ++site.files_by_numbering[size_t(fl.numbering)];
        files.push_back(std::move(fl));
      } catch (const CorpusError& e) {
        ++site.broken_files;
        report.errors.push_back(e.what());
      }
    }
    // The site's y axis, by vote over its lines.
    long votes = 0;
    for (const FileLines& fl : files)
      for (const Segment& s : fl.file.segments)
        if (s.hierarchy == "TEXT" && s.text.size() >= 12) try {
            votes += vote_y_down(segment_strokes(fl.file, s, fl.numbering));
          } catch (const CorpusError&) {
          }
    site.y_up = votes < 0;

    std::set<std::string> site_writers;
    SheetBuilder sheet(site.site);
    for (const FileLines& fl : files) {
      for (const Segment& s : fl.file.segments) {
        if (s.hierarchy != "TEXT") continue;
        ++site.segments;
        std::vector<Component> strokes;
        try {
          strokes = segment_strokes(fl.file, s, fl.numbering);
        } catch (const CorpusError& e) {
          report.errors.push_back(e.what());
          ++site.lines[size_t(Drop::NoInk)];
          continue;
        }
        CleanLine line = clean_line(strokes, s.text, s.quality, site.y_up, o.line);
        ++site.lines[size_t(line.drop)];
        sheet.add(line, relative_to(s.where, o.root));
        if (line.drop != Drop::Kept) continue;
        std::string writer = strokes.front().writer;
        if (writer.empty()) writer = file_stem(fl.file.path);
        const std::string key = site.site + "/" + writer;
        site_writers.insert(key);
        auto [it, added] = writer_ids.emplace(key, int(writer_ids.size()));
        if (added) writer_names.push_back(key);
        line.record.writer = it->second;
        const int split = writer_split(key, o.seed, o.valid_fraction, o.test_fraction);
        split_writers[split].insert(it->second);
        ++split_lines[split];
        report.points += line.record.points.size();
        outs[split] << to_json_line(line.record) << '\n';
      }
    }
    site.writers = site_writers.size();
    if (!o.sheet_dir.empty()) {
      fs::create_directories(o.sheet_dir);
      sheet.save((fs::path(o.sheet_dir) / (site.site + ".svg")).string());
    }
    report.sites.push_back(site);
  }
  for (auto& out : outs) {
    out.flush();
    if (!out) throw CorpusError(o.out_dir + ": write failed");
  }

  Meta& m = report.meta;
  m.seed = o.seed;
  m.train_lines = split_lines[0];
  m.valid_lines = split_lines[1];
  m.test_lines = split_lines[2];
  m.writers = writer_names.size();
  m.valid_writers.assign(split_writers[1].begin(), split_writers[1].end());
  m.test_writers.assign(split_writers[2].begin(), split_writers[2].end());
  m.x_height_mm = o.line.x_height_mm;
  m.rate_hz = o.line.rate_hz;
  m.writer_names = writer_names;
  m.source =
      "UNIPEN train_r01_v07 (International Unipen Foundation), CC BY 4.0, "
      "doi:10.5281/zenodo.1195803; cleaned, normalised and resampled by penscript corpus --unipen";
  std::ofstream(fs::path(o.out_dir) / "meta.json") << meta_to_json(m);
  std::ofstream(fs::path(o.out_dir) / "cleaning.json") << report.json();
  return report;
}

std::string CorpusReport::json() const {
  nlohmann::json doc = nlohmann::json::array();
  for (const SiteReport& s : sites) {
    nlohmann::json lines = nlohmann::json::object();
    for (int d = 0; d < kDropReasons; ++d) lines[drop_name(Drop(d))] = s.lines[size_t(d)];
    doc.push_back({{"site", s.site},
                   {"files", s.files},
                   {"broken_files", s.broken_files},
                   {"text_segments", s.segments},
                   {"writers", s.writers},
                   {"y_up", s.y_up},
                   {"files_by_numbering",
                    {{numbering_name(Numbering::AllBlocks), s.files_by_numbering[0]},
                     {numbering_name(Numbering::NonEmptyBlocks), s.files_by_numbering[1]},
                     {numbering_name(Numbering::PenDownOnly), s.files_by_numbering[2]}}},
                   {"lines", lines}});
  }
  return nlohmann::json{{"sites", doc}, {"errors", errors}}.dump(2) + "\n";
}

std::string CorpusReport::table() const {
  std::ostringstream t;
  t << "site  files  lines   kept  dropped (by reason)\n";
  for (const SiteReport& s : sites) {
    char row[96];
    std::snprintf(row, sizeof row, "%-5s %5zu %6zu %6zu  ", s.site.c_str(), s.files, s.segments,
                  s.kept());
    t << row;
    bool first = true;
    for (int d = 1; d < kDropReasons; ++d)
      if (s.lines[size_t(d)]) {
        t << (first ? "" : ", ") << drop_name(Drop(d)) << " " << s.lines[size_t(d)];
        first = false;
      }
    if (s.broken_files) t << (first ? "" : ", ") << "broken files " << s.broken_files;
    t << (s.y_up ? "; y up" : "") << "\n";
  }
  return t.str();
}

}  // namespace synth::corpus::unipen
