#include "eval_set.h"

#include <cctype>
#include <fstream>
#include <stdexcept>

namespace humanlike {

std::vector<std::string> read_sentences(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot read the evaluation sentences");
  std::vector<std::string> out;
  for (std::string line; std::getline(in, line);)
    if (line.find_first_not_of(" \t\r") != std::string::npos) out.push_back(line);
  return out;
}

std::string normalised(const std::string& text) {
  std::string out;
  bool gap = false;
  for (unsigned char c : text) {
    if (std::isalnum(c)) {
      if (gap && !out.empty()) out += ' ';
      out += char(std::tolower(c));
      gap = false;
    } else {
      gap = true;
    }
  }
  return out;
}

std::vector<std::string> seen_in(const std::vector<std::string>& sentences,
                                 const std::vector<std::string>& texts, size_t min_chars) {
  std::vector<std::string> norm_texts;
  for (const std::string& t : texts) norm_texts.push_back(normalised(t));
  std::vector<std::string> seen;
  for (const std::string& s : sentences) {
    const std::string n = normalised(s);
    for (const std::string& t : norm_texts)
      if (t.find(n) != std::string::npos ||
          (t.size() >= min_chars && n.find(t) != std::string::npos)) {
        seen.push_back(s);
        break;
      }
  }
  return seen;
}

}  // namespace humanlike
