#include "ocr.h"

#include <array>
#include <cstdio>
#include <fstream>
#include <iomanip>
#include <sstream>

#include "cer.h"
#include "sentences.h"

namespace legibility {

std::string run(const std::string& command) {
  std::string out;
  FILE* p = popen(command.c_str(), "r");
  if (!p) return out;
  std::array<char, 4096> buf;
  size_t n;
  while ((n = fread(buf.data(), 1, buf.size(), p)) > 0) out.append(buf.data(), n);
  pclose(p);
  return out;
}

std::string render_svg(const ink::Ink& ink, double x_height_mm) {
  const double s = kLinePx / (kLineInXh * x_height_mm);
  const ink::Box b = ink::bounds(ink);
  const double margin = 20;
  std::ostringstream o;
  o << std::fixed << std::setprecision(2);
  o << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << b.width() * s + 2 * margin
    << "\" height=\"" << b.height() * s + 2 * margin << "\">"
    << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>"
    << "<g fill=\"none\" stroke=\"black\" stroke-width=\"" << kStrokePx
    << "\" stroke-linecap=\"round\" stroke-linejoin=\"round\">";
  for (const auto& st : ink.strokes) {
    o << "<polyline points=\"";
    for (const auto& p : st)
      o << (p.x - b.min_x) * s + margin << "," << (p.y - b.min_y) * s + margin << " ";
    if (st.size() == 1)
      o << (st[0].x - b.min_x) * s + margin + 0.5 << "," << (st[0].y - b.min_y) * s + margin;
    o << "\"/>";
  }
  o << "</g></svg>";
  return o.str();
}

std::string ocr(const ink::Ink& ink, double x_height_mm, const std::string& dir,
                const std::string& name) {
  const std::string svg = dir + "/" + name + ".svg", png = dir + "/" + name + ".png";
  std::ofstream(svg) << render_svg(ink, x_height_mm);
  run("rsvg-convert -b white -o '" + png + "' '" + svg + "' 2>/dev/null");
  return run("tesseract '" + png + "' stdout --psm 13 2>/dev/null");
}

void CerTally::add(const std::string& reference, const std::string& read) {
  const std::string ref = cer::normalize_whitespace(reference);
  edits += cer::levenshtein(ref, cer::normalize_whitespace(read));
  chars += ref.size();
}

double CerTally::percent() const {
  return chars ? 100.0 * static_cast<double>(edits) / static_cast<double>(chars) : 0.0;
}

}  // namespace legibility
