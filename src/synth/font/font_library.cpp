#include "font_library.h"

#include <dirent.h>

#include <algorithm>
#include <cctype>
#include <mutex>
#include <sstream>
#include <stdexcept>

#include "jhf_font.h"
#include "paths/data_dir.h"
#include "svg_font.h"

namespace synth::font {
namespace {

std::vector<std::string> files_with_suffix(const std::string& dir, const std::string& suffix) {
  std::vector<std::string> out;
  DIR* d = opendir(dir.c_str());
  if (!d) return out;
  while (dirent* e = readdir(d)) {
    std::string name = e->d_name;
    if (name.size() > suffix.size() &&
        name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0) {
      out.push_back(dir + "/" + name);
    }
  }
  closedir(d);
  std::sort(out.begin(), out.end());
  return out;
}

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

}  // namespace

std::vector<std::shared_ptr<const Font>> load_font_dir(const std::string& dir) {
  std::vector<std::shared_ptr<const Font>> fonts;
  for (const std::string& f : files_with_suffix(dir + "/hershey", ".jhf")) {
    Font font = load_jhf_font(f);
    normalize(font);
    fonts.push_back(std::make_shared<Font>(std::move(font)));
  }
  for (const std::string& f : files_with_suffix(dir + "/svg", ".svg")) {
    Font font = load_svg_font(f);
    normalize(font);
    fonts.push_back(std::make_shared<Font>(std::move(font)));
  }
  if (fonts.empty()) throw FontError(dir + ": no fonts (expected hershey/*.jhf or svg/*.svg)");
  std::sort(fonts.begin(), fonts.end(), [](auto& a, auto& b) { return a->name < b->name; });
  return fonts;
}

const std::vector<std::shared_ptr<const Font>>& shipped_fonts() {
  static std::once_flag once;
  static std::vector<std::shared_ptr<const Font>> fonts;
  std::call_once(once, [] { fonts = load_font_dir(paths::data_dir() + "/data/fonts"); });
  return fonts;
}

std::vector<std::string> shipped_font_names() {
  std::vector<std::string> names;
  for (auto& f : shipped_fonts()) names.push_back(f->name);
  return names;
}

std::shared_ptr<const Font> find_font(const std::string& name) {
  for (auto& f : shipped_fonts()) {
    if (lower(f->name) == lower(name)) return f;
  }
  std::string msg = "unknown font '" + name + "'; the shipped fonts are:";
  for (auto& f : shipped_fonts()) msg += " " + f->name;
  throw std::invalid_argument(msg);
}

std::vector<std::string> split_font_list(const std::string& list) {
  std::vector<std::string> out;
  std::stringstream in(list);
  std::string item;
  while (std::getline(in, item, ',')) {
    if (!item.empty()) out.push_back(item);
  }
  return out;
}

const Glyph* fallback_glyph(char32_t c) {
  const Glyph* any = nullptr;
  for (auto& f : shipped_fonts()) {
    const Glyph* g = f->find(c);
    if (!g) continue;
    if (f->name == "HersheyFutural") return g;
    if (!any) any = g;
  }
  return any;
}

}  // namespace synth::font
