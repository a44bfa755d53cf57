#include "figure.h"

#include <sstream>

#include "ink/ink_svg.h"
#include "ocr.h"

namespace humanlike {
namespace {

// A label as SVG text: a source named "a&b" or "<x>" must not break the file.
std::string escaped(const std::string& s) {
  std::string out;
  for (char c : s)
    out += c == '&' ? "&amp;" : c == '<' ? "&lt;" : c == '>' ? "&gt;" : std::string(1, c);
  return out;
}

}  // namespace

void save_rows(const std::vector<ink::Ink>& rows, const std::vector<std::string>& labels,
               double x_height_mm, const std::string& path) {
  // Six x-heights apart: room for descenders, a label, and a script capital's 2.5 x-heights.
  const double pitch = 6 * x_height_mm;
  std::vector<ink::Ink> placed = rows;
  std::vector<ink::SvgLayer> layers;
  for (size_t i = 0; i < placed.size(); ++i) ink::translate(placed[i], 0, double(i + 1) * pitch);
  for (size_t i = 0; i < placed.size(); ++i)
    layers.push_back({&placed[i], i == 0 ? "#000000" : "#1a1a6e", 0.3, 1.0});
  ink::SvgOptions options;
  options.margin_mm = 1.6 * x_height_mm;
  std::string svg = ink::to_svg(layers, options);
  // The labels sit in the ink's own millimetre frame (the SVG's viewBox), above each line.
  std::ostringstream text;
  for (size_t i = 0; i < labels.size() && i < placed.size(); ++i)
    text << "<text x=\"0\" y=\"" << double(i + 1) * pitch - 3.0 * x_height_mm
         << "\" font-family=\"sans-serif\" font-size=\"" << 0.6 * x_height_mm
         << "\" fill=\"#a0301e\">" << escaped(labels[i]) << "</text>";
  const size_t end = svg.rfind("</svg>");
  if (end != std::string::npos) svg.insert(end, text.str());
  ink::save_svg(svg, path);
  legibility::run("rsvg-convert -b white -z 4 -o '" + path.substr(0, path.size() - 4) + ".png' '" +
                  path + "' 2>/dev/null");
}

}  // namespace humanlike
