#include "report.h"

#include <iomanip>
#include <ostream>
#include <sstream>

#include "line_features.h"

namespace humanlike {
namespace {

std::string fixed(double v, int digits) {
  std::ostringstream o;
  o << std::fixed << std::setprecision(digits) << v;
  return o.str();
}

// "median (q1-q3)", or "-" when no line has the feature.
std::string quartile_cell(const nlohmann::json& q) {
  if (q.is_null()) return "-";
  return fixed(q[1], 2) + " (" + fixed(q[0], 2) + "-" + fixed(q[2], 2) + ")";
}

}  // namespace

void print_tables(std::ostream& out, const nlohmann::json& report,
                  const std::vector<std::string>& sources) {
  const nlohmann::json& like = report.at("humanlike");
  out << "\nHuman-likeness: " << report.at("lines") << " " << report.value("split", "test")
      << " lines and each source's lines of "
      << "the same texts (bias " << report.at("bias") << "); median (quartiles) per line\n\n";
  out << "| feature | people |";
  for (const std::string& s : sources) out << " " << s << " |";
  out << "\n|---|---:|";
  for (size_t i = 0; i < sources.size(); ++i) out << "---:|";
  out << "\n";
  for (const char* name : kFeatureNames) {
    out << "| " << name << " | " << quartile_cell(like.at("people").at("quartiles").at(name))
        << " |";
    for (const std::string& s : sources)
      out << " " << quartile_cell(like.at(s).at("quartiles").at(name)) << " |";
    out << "\n";
  }
  out << "| **told from people** (0.5 = never) | halves of the writers: "
      << fixed(like.at("people").at("halves_by_writer").at("accuracy"), 2)
      << " (by line: " << fixed(like.at("people").at("halves_by_line").at("accuracy"), 2) << ") |";
  for (const std::string& s : sources)
    out << " **" << fixed(like.at(s).at("told_apart").at("accuracy"), 2) << "** |";
  out << "\n";

  const nlohmann::json& leg = report.at("legibility");
  out << "\nLegibility (Tesseract CER on the evaluation sentences), runaway lines, speed (one "
         "thread)\n\n| source | bias | CER | runaway | ms per character (wall / CPU) |\n"
         "|---|---:|---:|---:|---:|\n";
  for (const std::string& s : sources)
    for (const auto& [bias, e] : leg.at(s).items()) {
      out << "| " << s << " | " << bias << " | "
          << (e.contains("cer_percent") ? fixed(e["cer_percent"], 1) + " %" : "-") << " | "
          << (e.contains("runaway") ? std::to_string(e["runaway"].get<int>()) + " of " +
                                          std::to_string(e["runaway_of"].get<int>())
                                    : "-")
          << " | " << fixed(e["ms_per_char_wall"], 2) << " / " << fixed(e["ms_per_char_cpu"], 2)
          << " |\n";
    }
  if (leg.contains("people"))
    out << "| people (test writers' own lines, " << leg["people"]["lines"] << ") | | "
        << fixed(leg["people"]["cer_percent"], 1) << " % | | |\n";
}

}  // namespace humanlike
