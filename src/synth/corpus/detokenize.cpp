#include "synth/corpus/detokenize.h"

#include <cctype>
#include <cstring>
#include <sstream>
#include <vector>

namespace synth::corpus {
namespace {

bool attaches_left(const std::string& tok) {
  return tok.size() == 1 && std::strchr(",.;:!?)]}%", tok[0]) != nullptr;
}
bool attaches_right(const std::string& tok) {
  return tok.size() == 1 && std::strchr("([{$", tok[0]) != nullptr;
}
// What may follow an apostrophe in an English contraction ("don't", "he's", "we'll").
bool contraction_tail(const std::string& tok) {
  static const char* tails[] = {"t", "s", "re", "ve", "ll", "d", "m", "S", "T"};
  for (const char* t : tails)
    if (tok == t) return true;
  return false;
}
bool ends_with_letter(const std::string& s) {
  return !s.empty() && std::isalpha(static_cast<unsigned char>(s.back()));
}

}  // namespace

std::string detokenize(const std::string& text) {
  std::vector<std::string> tokens;
  std::istringstream in(text);
  for (std::string tok; in >> tok;) tokens.push_back(tok);
  std::string out;
  bool glue_next = false;  // no space before the next token
  bool quote_open = false;
  for (size_t i = 0; i < tokens.size(); ++i) {
    const std::string& tok = tokens[i];
    bool glue = glue_next || out.empty();
    glue_next = false;
    if (attaches_left(tok)) glue = true;
    if (attaches_right(tok)) glue_next = true;
    if (tok == "\"") {
      if (quote_open)
        glue = true;  // closing: onto the word before
      else
        glue_next = true;  // opening: onto the word after
      quote_open = !quote_open;
    }
    // "wasn ' t" and "n't" forms: the apostrophe and its tail join the word before.
    if (tok == "'" && ends_with_letter(out) && i + 1 < tokens.size() &&
        contraction_tail(tokens[i + 1])) {
      glue = true;
      glue_next = true;
    }
    if ((tok == "n't" || tok == "'s" || tok == "'re" || tok == "'ve" || tok == "'ll" ||
         tok == "'d" || tok == "'m") &&
        ends_with_letter(out))
      glue = true;
    if (!glue) out.push_back(' ');
    out += tok;
  }
  return out;
}

}  // namespace synth::corpus
