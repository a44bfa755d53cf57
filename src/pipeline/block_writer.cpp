#include "pipeline/block_writer.h"

#include <sstream>
#include <vector>

namespace pipeline {

ink::Ink EngineTextWriter::write(const plot::TextBlock& block) {
  const std::string name = block.engine.empty() ? synth::default_engine_name() : block.engine;
  auto it = engines_.find(name);
  if (it == engines_.end()) it = engines_.emplace(name, synth::make_engine(name)).first;
  // Blank lines keep their place but are not sent to the engine.
  std::vector<std::string> lines;
  std::vector<size_t> rows;
  std::istringstream in(block.text);
  std::string line;
  for (size_t row = 0; std::getline(in, line); ++row) {
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    lines.push_back(line);
    rows.push_back(row);
  }
  ink::Ink out;
  out.text = block.text;
  if (lines.empty()) return out;
  synth::Options o;
  o.x_height_mm = block.x_height_mm;
  o.bias = block.bias;
  o.seed = block.seed;
  o.style = block.style;
  const std::vector<ink::Ink> written = it->second->write_lines(lines, o);
  const double spacing =
      block.line_spacing_mm > 0 ? block.line_spacing_mm : 3.2 * block.x_height_mm;
  for (size_t i = 0; i < written.size() && i < rows.size(); ++i) {
    ink::Ink l = written[i];
    ink::translate(l, 0, spacing * static_cast<double>(rows[i]));
    for (ink::Stroke& st : l.strokes) out.strokes.push_back(std::move(st));
  }
  return out;
}

}  // namespace pipeline
