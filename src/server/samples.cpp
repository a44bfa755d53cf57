#include "samples.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <sstream>
#include <utility>

#include "ink/ink_json.h"
#include "json_limits.h"
#include "synth/corpus/corpus.h"

namespace server {

using nlohmann::json;

namespace {

// Characters, not bytes: UTF-8 continuation bytes do not count.
size_t utf8_length(const std::string& s) {
  size_t n = 0;
  for (unsigned char c : s) n += (c & 0xC0) != 0x80;
  return n;
}

std::string fixed(double v, int decimals) {
  std::ostringstream o;
  o.setf(std::ios::fixed);
  o.precision(decimals);
  o << v;
  return o.str();
}

ink::Ink ink_from_json_value(const json& value, const std::string& where) {
  try {
    return ink::from_json(value.dump());
  } catch (const ink::FormatError& e) {
    throw SampleError(where + ": " + e.what());
  }
}

}  // namespace

void check_style_name(const std::string& name) {
  if (name.empty()) throw SampleError("give the style a name");
  if (name.size() > 40) throw SampleError("a style's name has at most 40 characters");
  for (unsigned char c : name) {
    if (!std::isalnum(c) && c != '-' && c != '_') {
      throw SampleError("the style name '" + name +
                        "' may hold only letters, digits, '-' and '_' (no spaces)");
    }
  }
  if (!std::isalnum(static_cast<unsigned char>(name[0])))
    throw SampleError("the style name '" + name + "' must start with a letter or digit");
}

void check_sample(const ink::Ink& ink, const SampleRules& rules) {
  const std::string& text = ink.text;
  if (text.find_first_not_of(" \t") == std::string::npos)
    throw SampleError("the sample has no text: say what the line says");
  for (unsigned char c : text) {
    if (c == '\n' || c == '\r')
      throw SampleError("a sample is one line: its text has a line break");
    if (c < 0x20 || c == 0x7f) throw SampleError("the sample's text has a control character");
  }
  const size_t chars = utf8_length(text);
  if (chars > rules.max_text_chars) {
    throw SampleError("the text has " + std::to_string(chars) +
                      " characters; a sample is one line of at most " +
                      std::to_string(rules.max_text_chars));
  }
  for (const ink::Stroke& stroke : ink.strokes) {
    for (const ink::Point& p : stroke) {
      if (!(std::fabs(p.x) <= rules.max_abs_mm && std::fabs(p.y) <= rules.max_abs_mm)) {
        char where[128];
        std::snprintf(where, sizeof where,
                      "a point at (%g, %g) mm is off any page; a line's points are within %g mm "
                      "of the origin",
                      p.x, p.y, rules.max_abs_mm);
        throw SampleError(where);
      }
      if (!(std::fabs(p.t) <= rules.max_abs_s))
        throw SampleError("a point's time is not a time within the line");
    }
  }
  const size_t points = ink::point_count(ink);
  if (points == 0) throw SampleError("the canvas is empty: write the line, then save it");
  size_t letters = 0;
  for (unsigned char c : text) letters += c != ' ' && c != '\t' && (c & 0xC0) != 0x80;
  const size_t need = std::max(rules.min_points,
                               static_cast<size_t>(std::ceil(rules.min_points_per_char * letters)));
  if (points < need) {
    throw SampleError("too few points: " + std::to_string(points) + " for \"" + text + "\" (" +
                      std::to_string(letters) + " characters need at least " +
                      std::to_string(need) + "): write the whole line");
  }
  if (points > rules.max_points) {
    throw SampleError("too many points: " + std::to_string(points) + " (at most " +
                      std::to_string(rules.max_points) + " in one line)");
  }
  const ink::Box box = ink::bounds(ink);
  if (box.width() <= 0 && box.height() <= 0)
    throw SampleError("the ink is a single dot: write the line, then save it");
  // Each character's width in heights of the line's ink (see SampleRules).
  const double per_char =
      box.height() > 0 ? box.width() / (box.height() * static_cast<double>(chars)) : INFINITY;
  if (per_char < rules.min_width_per_char) {
    throw SampleError("the writing is too narrow for its text: " + std::to_string(chars) +
                      " characters in " + fixed(box.width() / box.height(), 1) +
                      " line heights; write all of \"" + text + "\"");
  }
  if (per_char > rules.max_width_per_char) {
    throw SampleError(
        "the writing is too wide and flat for its text: " + std::to_string(chars) +
        " characters in " +
        (box.height() > 0 ? fixed(box.width() / box.height(), 1) : "infinitely many") +
        " line heights; write \"" + text + "\" at a natural size");
  }
}

std::vector<ink::Ink> read_sample_file(const std::string& file_name, const std::string& content,
                                       const std::string& text) {
  const size_t first = content.find_first_not_of(" \t\r\n\xEF\xBB\xBF");
  if (first == std::string::npos) throw SampleError(file_name + ": the file is empty");
  if (content[first] == '<') {
    ink::Ink ink;
    try {
      ink = synth::corpus::parse_iam_ondb_xml(content, file_name);
    } catch (const synth::corpus::CorpusError& e) {
      throw SampleError(e.what());
    }
    if (!text.empty()) ink.text = text;  // the person's text wins over the file's own
    if (ink.text.empty()) {
      throw SampleError(
          file_name +
          ": an IAM-OnDB stroke file does not hold its text; give the text of the line");
    }
    synth::corpus::normalize_text_line(ink, ink.text, 2.5);
    return {ink};
  }
  json doc;
  try {
    doc = parse_untrusted_json(content);
  } catch (const JsonTooDeep& e) {
    throw SampleError(file_name + ": " + e.what());
  }
  if (doc.is_discarded())
    throw SampleError(file_name + ": neither ink JSON nor IAM-OnDB XML (not valid JSON)");
  std::vector<ink::Ink> lines;
  const json* list = nullptr;
  if (doc.is_array()) list = &doc;
  if (doc.is_object() && doc.contains("samples")) {
    if (!doc["samples"].is_array()) throw SampleError(file_name + ": \"samples\" must be a list");
    list = &doc["samples"];
  }
  if (list) {
    for (size_t i = 0; i < list->size(); ++i)
      lines.push_back(
          ink_from_json_value((*list)[i], file_name + ": line " + std::to_string(i + 1)));
    if (lines.empty()) throw SampleError(file_name + ": the list of samples is empty");
    return lines;
  }
  ink::Ink ink = ink_from_json_value(doc, file_name);
  if (!text.empty()) ink.text = text;
  if (ink.text.empty())
    throw SampleError(file_name + ": the ink has no \"text\"; give the text of the line");
  return {ink};
}

std::string export_samples(const std::string& style, const std::vector<ink::Ink>& lines) {
  json samples = json::array();
  for (const ink::Ink& ink : lines) samples.push_back(json::parse(ink::to_json(ink)));
  return json{{"style", style}, {"format", "penscript-samples"}, {"samples", samples}}.dump();
}

}  // namespace server
