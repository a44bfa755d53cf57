// A stand-in engine for the merge tests: writes printable ASCII (one stroke a character, 0.8
// x-heights apart) and nothing else, so a test can choose which characters are refused.
#pragma once
#include <string>
#include <vector>

#include "synth/engine.h"

namespace merge_test {

class AsciiEngine : public synth::Engine {
 public:
  std::string name() const override { return "ascii"; }
  std::string unsupported(const std::string& text) const override {
    std::string bad;
    for (char c : text) {
      if ((c < ' ' || c > '~') && bad.find(c) == std::string::npos) bad.push_back(c);
    }
    return bad;
  }
  std::vector<ink::Ink> write_lines(const std::vector<std::string>& lines,
                                    const synth::Options& options) override {
    std::vector<ink::Ink> out;
    for (const std::string& line : lines) {
      ink::Ink ink;
      ink.text = line;
      const double adv = 0.8 * options.x_height_mm;
      for (size_t i = 0; i < line.size(); ++i) {
        if (line[i] != ' ')
          ink.strokes.push_back({{i * adv, 0, 0}, {i * adv + 0.5 * adv, -options.x_height_mm, 0}});
      }
      out.push_back(ink);
    }
    return out;
  }
};

}  // namespace merge_test
