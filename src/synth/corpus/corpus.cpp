#include "corpus.h"

#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <sstream>

#include "ink/ink_json.h"

namespace synth::corpus {

using nlohmann::json;

namespace {

// x, y to 3 decimals as the format promises, written without the cost of a JSON library.
void append_number(std::string& out, float v) {
  char buf[32];
  double r = std::round(static_cast<double>(v) * 1000.0) / 1000.0;
  if (r == 0) r = 0;  // no "-0"
  int n = std::snprintf(buf, sizeof buf, "%.3f", r);
  // Trim trailing zeros: "1.500" -> "1.5", "2.000" -> "2".
  while (n > 0 && buf[n - 1] == '0') --n;
  if (n > 0 && buf[n - 1] == '.') --n;
  out.append(buf, static_cast<size_t>(n));
}

}  // namespace

std::string to_json_line(const Record& r) {
  std::string out;
  out.reserve(64 + r.text.size() + r.points.size() * 16);
  out += "{\"text\":";
  out += json(r.text).dump(-1, ' ', false, json::error_handler_t::replace);
  out += ",\"writer\":";
  out += std::to_string(r.writer);
  out += ",\"font\":";
  out += json(r.font).dump(-1, ' ', false, json::error_handler_t::replace);
  out += ",\"points\":[";
  for (size_t i = 0; i < r.points.size(); ++i) {
    if (i) out += ',';
    out += '[';
    append_number(out, r.points[i][0]);
    out += ',';
    append_number(out, r.points[i][1]);
    out += r.points[i][2] > 0.5f ? ",1]" : ",0]";
  }
  out += "]}";
  return out;
}

Record parse_json_line(const std::string& line) {
  json doc = json::parse(line, nullptr, /*allow_exceptions=*/false);
  if (doc.is_discarded()) throw CorpusError("not valid JSON");
  if (!doc.is_object()) throw CorpusError("a record must be a JSON object");
  Record r;
  if (!doc.contains("text") || !doc["text"].is_string())
    throw CorpusError("\"text\" must be a string");
  r.text = doc["text"].get<std::string>();
  if (doc.contains("writer")) {
    if (!doc["writer"].is_number_integer()) throw CorpusError("\"writer\" must be an integer");
    r.writer = doc["writer"].get<int>();
  }
  if (doc.contains("font")) {
    if (!doc["font"].is_string()) throw CorpusError("\"font\" must be a string");
    r.font = doc["font"].get<std::string>();
  }
  if (!doc.contains("points") || !doc["points"].is_array()) {
    throw CorpusError("\"points\" must be an array of [x, y, eos]");
  }
  const json& pts = doc["points"];
  r.points.reserve(pts.size());
  for (size_t i = 0; i < pts.size(); ++i) {
    const json& p = pts[i];
    if (!p.is_array() || p.size() != 3) {
      throw CorpusError("point " + std::to_string(i) + " must be [x, y, eos]");
    }
    for (const json& v : p) {
      if (!v.is_number())
        throw CorpusError("point " + std::to_string(i) + " has a value that is not a number");
    }
    double x = p[0].get<double>(), y = p[1].get<double>(), e = p[2].get<double>();
    if (!std::isfinite(x) || !std::isfinite(y) || std::fabs(x) > 1e6 || std::fabs(y) > 1e6) {
      throw CorpusError("point " + std::to_string(i) + " is out of range");
    }
    if (e != 0 && e != 1) throw CorpusError("point " + std::to_string(i) + ": eos must be 0 or 1");
    r.points.push_back({static_cast<float>(x), static_cast<float>(y), static_cast<float>(e)});
  }
  if (!r.points.empty() && r.points.back()[2] != 1.0f) {
    throw CorpusError("the last point must end a stroke (eos = 1)");
  }
  return r;
}

CorpusReader::CorpusReader(const std::string& path) : path_(path), in_(path, std::ios::binary) {
  if (!in_) throw CorpusError(path + ": cannot read the corpus file");
}

bool CorpusReader::next(Record& out) {
  std::string line;
  while (std::getline(in_, line)) {
    ++line_;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.find_first_not_of(" \t") == std::string::npos) continue;
    try {
      out = parse_json_line(line);
    } catch (const CorpusError& e) {
      throw CorpusError(path_ + ":" + std::to_string(line_) + ": " + e.what());
    }
    return true;
  }
  if (in_.bad()) throw CorpusError(path_ + ": read error after line " + std::to_string(line_));
  return false;
}

std::vector<Record> read_corpus(const std::string& path) {
  CorpusReader reader(path);
  std::vector<Record> records;
  Record r;
  while (reader.next(r)) records.push_back(std::move(r));
  return records;
}

std::string meta_to_json(const Meta& m) {
  json doc = {
      {"format", "penscript-corpus-1"},
      {"seed", m.seed},
      {"train_lines", m.train_lines},
      {"valid_lines", m.valid_lines},
      {"writers", m.writers},
      {"valid_writers", m.valid_writers},
      {"fonts", m.fonts},
      {"holdout_font", m.holdout_font},
      {"x_height_mm", m.x_height_mm},
      {"points", "[x_mm, y_mm, eos]; baseline y = 0, y down; eos = 1 ends a pen-down stroke"}};
  if (!m.source.empty()) {
    doc["source"] = m.source;
    doc["writer_names"] = m.writer_names;
    doc["test_writers"] = m.test_writers;
    doc["test_lines"] = m.test_lines;
  }
  if (m.rate_hz > 0) doc["rate_hz"] = m.rate_hz;
  return doc.dump(2, ' ', false, json::error_handler_t::replace) + "\n";
}

Meta read_meta(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw CorpusError(path + ": cannot read");
  std::ostringstream buf;
  buf << in.rdbuf();
  json doc = json::parse(buf.str(), nullptr, false);
  if (doc.is_discarded() || !doc.is_object()) throw CorpusError(path + ": not a JSON object");
  Meta m;
  try {
    m.seed = doc.at("seed").get<uint64_t>();
    m.train_lines = doc.at("train_lines").get<size_t>();
    m.valid_lines = doc.at("valid_lines").get<size_t>();
    m.writers = doc.at("writers").get<size_t>();
    m.valid_writers = doc.at("valid_writers").get<std::vector<int>>();
    m.fonts = doc.at("fonts").get<std::vector<std::string>>();
    m.holdout_font = doc.value("holdout_font", std::string());
    m.x_height_mm = doc.value("x_height_mm", 0.0);
    m.source = doc.value("source", std::string());
    m.writer_names = doc.value("writer_names", std::vector<std::string>());
    m.test_writers = doc.value("test_writers", std::vector<int>());
    m.test_lines = doc.value("test_lines", size_t(0));
    m.rate_hz = doc.value("rate_hz", 0.0);
  } catch (const json::exception& e) {
    throw CorpusError(path + ": " + e.what());
  }
  return m;
}

Record record_from_ink(const ink::Ink& ink, int writer, const std::string& font) {
  Record r;
  r.text = ink.text;
  r.writer = writer;
  r.font = font;
  for (const ink::Stroke& s : ink.strokes) {
    for (size_t i = 0; i < s.size(); ++i) {
      r.points.push_back({static_cast<float>(s[i].x), static_cast<float>(s[i].y),
                          i + 1 == s.size() ? 1.0f : 0.0f});
    }
  }
  return r;
}

ink::Ink ink_from_record(const Record& r) {
  ink::Ink ink;
  ink.text = r.text;
  ink::Stroke cur;
  for (const auto& p : r.points) {
    cur.push_back({p[0], p[1], 0.0});
    if (p[2] > 0.5f) {
      ink.strokes.push_back(std::move(cur));
      cur.clear();
    }
  }
  if (!cur.empty()) ink.strokes.push_back(std::move(cur));
  return ink;
}

Record read_ink_json(const std::string& path, int writer) {
  try {
    return record_from_ink(ink::load_json(path), writer, "");
  } catch (const ink::FormatError& e) {
    throw CorpusError(path + ": " + e.what());
  }
}

std::vector<std::array<float, 3>> to_offsets(const Record& r) {
  std::vector<std::array<float, 3>> out;
  out.reserve(r.points.size());
  float px = 0, py = 0;
  for (const auto& p : r.points) {
    out.push_back({p[0] - px, p[1] - py, p[2]});
    px = p[0];
    py = p[1];
  }
  return out;
}

}  // namespace synth::corpus
