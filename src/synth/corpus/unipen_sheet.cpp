#include "synth/corpus/unipen_sheet.h"

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <sstream>

namespace synth::corpus::unipen {
namespace {

constexpr double kWidth = 200;     // mm of ink per row at most
constexpr double kRowHeight = 16;  // mm per row, caption included

std::string escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '<')
      out += "&lt;";
    else if (c == '>')
      out += "&gt;";
    else if (c == '&')
      out += "&amp;";
    else if (c == '"')
      out += "&quot;";
    else
      out.push_back(c);
  }
  return out;
}

}  // namespace

void SheetBuilder::add(const CleanLine& line, const std::string& where) {
  if (line.ink.strokes.empty()) return;  // dropped before it had ink: nothing to show
  if (line.drop == Drop::Kept) {
    if (kept_.size() < kept_rows_) kept_.push_back({line.ink, "kept: " + line.text, true});
    return;
  }
  size_t& n = dropped_per_reason_[int(line.drop)];
  if (n >= per_reason_) return;
  ++n;
  dropped_.push_back(
      {line.ink, std::string(drop_name(line.drop)) + " (" + where + "): " + line.text, false});
}

std::string SheetBuilder::svg() const {
  std::vector<const Row*> rows;
  for (const Row& r : kept_) rows.push_back(&r);
  for (const Row& r : dropped_) rows.push_back(&r);
  const double height = 12 + kRowHeight * double(std::max<size_t>(rows.size(), 1));
  std::ostringstream s;
  s << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << kWidth + 10 << "mm\" height=\""
    << height << "mm\" viewBox=\"0 0 " << kWidth + 10 << " " << height << "\">\n"
    << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n"
    << "<text x=\"5\" y=\"7\" font-family=\"sans-serif\" font-size=\"4\">UNIPEN site "
    << escape(site_) << ": " << kept_.size() << " kept lines, " << dropped_.size()
    << " dropped (first of each reason)</text>\n";
  double y = 12;
  for (const Row* r : rows) {
    const ink::Box b = ink::bounds(r->ink);
    // Rows are at the corpus's scale unless the ink is wider than the sheet (or much taller
    // than a line, as a dropped paragraph is).
    double k = 1;
    if (b.width() > kWidth) k = kWidth / b.width();
    if (b.height() * k > kRowHeight - 5) k = std::min(k, (kRowHeight - 5) / b.height());
    s << "<text x=\"5\" y=\"" << y + 3 << "\" font-family=\"sans-serif\" font-size=\"2.6\" fill=\""
      << (r->kept ? "#333" : "#b00") << "\">" << escape(r->caption.substr(0, 150)) << "</text>\n";
    s << "<g fill=\"none\" stroke=\"" << (r->kept ? "black" : "#c00")
      << "\" stroke-width=\"0.25\" stroke-linecap=\"round\" stroke-linejoin=\"round\">\n";
    const double ox = 5 - b.min_x * k, oy = y + 4.5 - b.min_y * k;
    for (const ink::Stroke& st : r->ink.strokes) {
      s << "<polyline points=\"";
      for (const ink::Point& p : st) {
        char buf[48];
        std::snprintf(buf, sizeof buf, "%.2f,%.2f ", ox + p.x * k, oy + p.y * k);
        s << buf;
      }
      if (st.size() == 1) s << ox + st[0].x * k + 0.2 << "," << oy + st[0].y * k;
      s << "\"/>\n";
    }
    s << "</g>\n";
    y += kRowHeight;
  }
  s << "</svg>\n";
  return s.str();
}

void SheetBuilder::save(const std::string& path) const {
  std::ofstream out(path, std::ios::trunc);
  out << svg();
  if (!out) throw CorpusError(path + ": cannot write the contact sheet");
}

}  // namespace synth::corpus::unipen
