// penscript synth "text" | --file FILE [engine options: --engine --seed --style --bias
//                 --temperature --x-height] -o out.json|out.svg
// Writes text as handwriting ink with one engine (lines split at "\n", stacked one under another).
#include <iostream>
#include <sstream>

#include "command.h"
#include "engine_options.h"
#include "ink/ink_json.h"
#include "ink/ink_svg.h"
#include "output_files.h"
#include "synth/engine.h"
#ifdef __has_include
#if __has_include("synth/font/font_library.h")
#include "synth/font/font_library.h"
#define PENSCRIPT_SYNTH_LISTS_FONTS 1
#endif
#endif

namespace {

struct SynthArgs {
  std::string text, file;
  app::EngineArgs engine;
  std::string out;
  double line_pitch = 0;  // mm between baselines; 0 -> 4 x-heights
  bool list_fonts = false;
};

std::vector<std::string> split_lines(const std::string& text) {
  std::vector<std::string> lines;
  std::string cur;
  for (size_t i = 0; i < text.size(); ++i) {
    // A literal backslash-n from a shell argument also breaks the line; a file's CRLF is one break.
    if (text[i] == '\r' && i + 1 < text.size() && text[i + 1] == '\n') continue;
    if (text[i] == '\n' || (text[i] == '\\' && i + 1 < text.size() && text[i + 1] == 'n')) {
      lines.push_back(cur);
      cur.clear();
      if (text[i] == '\\') ++i;
    } else {
      cur += text[i];
    }
  }
  // A file's last line ends in a newline, which starts no line of its own.
  if (!cur.empty() || lines.empty()) lines.push_back(cur);
  return lines;
}

bool ends_with(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() &&
         s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

int run_synth(const SynthArgs& a) {
#ifdef PENSCRIPT_SYNTH_LISTS_FONTS
  if (a.list_fonts) {
    for (const std::string& n : synth::font::shipped_font_names()) std::cout << n << "\n";
    return 0;
  }
#endif
  if (a.out.empty())
    throw std::invalid_argument("give an output file with -o out.json or -o out.svg");
  if (!ends_with(a.out, ".json") && !ends_with(a.out, ".svg")) {
    throw std::invalid_argument("the output must end in .json or .svg: " + a.out);
  }
  const std::string text = app::read_text(a.text, a.file);
  if (text.find_first_not_of(" \r\n") == std::string::npos)
    throw std::invalid_argument("no text to write: give it, or --file FILE");
  const synth::Options opt = app::engine_options(a.engine);
  auto engine = synth::make_engine(app::engine_name(a.engine));
  std::vector<ink::Ink> lines = engine->write_lines(split_lines(text), opt);
  const double pitch = a.line_pitch > 0 ? a.line_pitch : 4 * opt.x_height_mm;
  ink::Ink page;
  page.text = text;
  for (size_t i = 0; i < lines.size(); ++i) {
    ink::translate(lines[i], 0, pitch * static_cast<double>(i));
    for (auto& s : lines[i].strokes) page.strokes.push_back(std::move(s));
  }
  if (ends_with(a.out, ".svg")) {
    ink::save_svg(ink::to_svg(page), a.out);
  } else {
    ink::save_json(page, a.out);
  }
  std::cerr << "wrote " << a.out << ": " << lines.size() << " line(s), " << page.strokes.size()
            << " strokes, " << ink::point_count(page) << " points\n";
  return 0;
}

app::CommandRegistration reg{
    {"synth", "write text as handwriting ink (JSON or SVG)", [](CLI::App& sub) {
       auto a = std::make_shared<SynthArgs>();
       sub.add_option("text", a->text, "the text; \\n starts a new line (or --file)");
       sub.add_option("--file,-f", a->file,
                      "read the text from a file, a line of ink per line ('-': standard input)");
       app::add_engine_options(sub, a->engine);
       sub.add_option("--line-pitch", a->line_pitch, "mm between lines (4 x-heights)");
       sub.add_option("-o,--output", a->out, "out.json or out.svg");
       sub.add_flag("--list-fonts", a->list_fonts, "print the shipped fonts");
       return [a] { return run_synth(*a); };
     }}};

}  // namespace
