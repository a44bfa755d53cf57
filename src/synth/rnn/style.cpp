#include "synth/rnn/style.h"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <stdexcept>

#include "ink/ink_json.h"
#include "paths/data_dir.h"
#include "synth/corpus/corpus.h"

namespace synth::rnn {

namespace fs = std::filesystem;

std::string styles_dir() {
  return paths::data_dir() + "/models/styles";
}

std::vector<std::string> style_names() {
  std::vector<std::string> names;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(styles_dir(), ec))
    if (entry.path().extension() == ".json" || entry.path().extension() == ".psstyle")
      names.push_back(entry.path().stem().string());
  std::sort(names.begin(), names.end());
  names.erase(std::unique(names.begin(), names.end()), names.end());
  return names;
}

std::string find_style_file(const std::string& style) {
  if (style.empty() || style == "none") return "";
  if (fs::path(style).extension() == ".psstyle") return style;  // missing: load names the path
  if (style.find('/') != std::string::npos) return "";
  const std::string named = styles_dir() + "/" + style + ".psstyle";
  return fs::exists(named) ? named : "";
}

std::string default_style_path(const std::string& model_path) {
  fs::path path(model_path);
  if (path.extension() == ".psrnn") path.replace_extension();
  path += ".style.json";
  return fs::exists(path) ? path.string() : "";
}

void check_style_name(const std::string& name) {
  const bool ok =
      !name.empty() && name.size() <= 64 && std::all_of(name.begin(), name.end(), [](char c) {
        return std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_';
      });
  if (!ok || name == "none" || name == "default")
    throw std::invalid_argument(
        "a style name is 1-64 letters, digits, '-' or '_' (not 'none' or "
        "'default'): '" +
        name + "'");
}

std::string style_file_path(const std::string& name) {
  check_style_name(name);
  return styles_dir() + "/" + name + ".psstyle";
}

Priming priming_from_ink(const ink::Ink& source, const ModelInfo& info,
                         const Resampling& resampling) {
  ink::Ink ink = source;
  corpus::normalize_text_line(ink, source.text, 1.0);  // offsets are in x-heights
  const NetworkPoints np = network_points(ink, resampling);
  PrepareOptions prep;
  prep.x_height_mm = 1.0;
  prep.spacing = np.spacing;
  Priming p;
  p.line = prepare_line(source.text, np.points, prep);
  const std::string unknown = unknown_characters(info.alphabet, source.text);
  if (!unknown.empty())
    throw std::invalid_argument("the style's text has characters the network does not know: " +
                                unknown);
  if (p.line.offsets.size() > 2000)
    throw std::invalid_argument("the style sample is too long (keep it to one short line)");
  return p;
}

Priming load_style(const std::string& style, const ModelInfo& info, const Resampling& resampling,
                   const std::string& default_style) {
  if (style == "none") return {};
  std::string path = style.empty() ? default_style : style;
  if (path.empty()) return {};
  if (!fs::exists(path)) {
    const std::string shipped = styles_dir() + "/" + style + ".json";
    if (!fs::exists(shipped)) {
      std::string names;
      for (const std::string& n : style_names()) names += " " + n;
      throw std::invalid_argument(
          "unknown style '" + style +
          "': give an ink JSON file or one of:" + (names.empty() ? " (none shipped)" : names));
    }
    path = shipped;
  }
  ink::Ink ink;  // read as ink, not as a corpus record, to keep its time stamps
  try {
    ink = ink::load_json(path);
  } catch (const ink::FormatError& e) {
    throw std::runtime_error(path + ": " + e.what());
  }
  if (ink.text.empty())
    throw std::invalid_argument("the style file " + path +
                                " has no \"text\": the network must know what it says");
  return priming_from_ink(ink, info, resampling);
}

}  // namespace synth::rnn
