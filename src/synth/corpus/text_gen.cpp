#include "text_gen.h"

#include <cctype>
#include <fstream>
#include <iterator>

#include "corpus.h"

namespace synth::corpus {
namespace {

const char* const kPangrams[] = {
    "The quick brown fox jumps over the lazy dog.", "Pack my box with five dozen liquor jugs!",
    "Sphinx of black quartz, judge my vow.",        "How vexingly quick daft zebras jump?",
    "Jackdaws love my big sphinx of quartz.",       "The five boxing wizards jump quickly.",
    "Waltz, bad nymph, for quick jigs vex.",        "Glib jocks quiz nymph to vex dwarf.",
    "Bright vixens jump; dozy fowl quack.",         "Quick zephyrs blow, vexing daft Jim.",
};
const char* const kMonths[] = {"January",   "February", "March",    "April",
                               "May",       "June",     "July",     "August",
                               "September", "October",  "November", "December"};
const char* const kDays[] = {"Monday", "Tuesday",  "Wednesday", "Thursday",
                             "Friday", "Saturday", "Sunday"};
const char* const kStreets[] = {"Street", "St.",  "Avenue", "Ave.", "Road",
                                "Rd.",    "Lane", "Drive",  "Way",  "Blvd."};
const char* const kEnds[] = {".", ".", ".", ".", "!", "?", ";", ":", "...", "?!"};
const std::string kPunctuation = "!\"#$%&'()*+,-./:;<=>?@[\\]^_`{|}~";

std::string capitalize(std::string w) {
  if (!w.empty()) w[0] = static_cast<char>(std::toupper(static_cast<unsigned char>(w[0])));
  return w;
}
std::string upper(std::string w) {
  for (char& c : w) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return w;
}
std::string num(font::Rng& r, int lo, int hi) {
  return std::to_string(lo + static_cast<int>(r.index(hi - lo + 1)));
}
std::string two_digits(int v) {
  return (v < 10 ? "0" : "") + std::to_string(v);
}

}  // namespace

std::vector<std::string> load_words(const std::string& path) {
  std::ifstream in(path);
  if (!in)
    throw CorpusError(path + ": cannot read the word list (install wamerican, or pass --words)");
  std::vector<std::string> words;
  std::string w;
  while (std::getline(in, w)) {
    if (!w.empty() && w.back() == '\r') w.pop_back();
    bool ok = !w.empty() && w.size() <= 20;
    for (char c : w) {
      if (c <= 0x20 || c > 0x7E) ok = false;
    }
    if (ok) words.push_back(w);
  }
  if (words.size() < 100) throw CorpusError(path + ": fewer than 100 usable words");
  return words;
}

std::vector<std::string> TextGenerator::fixed_texts() {
  return {std::begin(kPangrams), std::end(kPangrams)};
}

TextGenerator::TextGenerator(std::vector<std::string> words) : words_(std::move(words)) {
  if (words_.empty()) throw CorpusError("text generator: no words");
}

std::string TextGenerator::word(font::Rng& r) const {
  // Long words are rare in real writing: redraw a long one once.
  std::string w = words_[r.index(words_.size())];
  if (w.size() > 9) w = words_[r.index(words_.size())];
  return w;
}

std::string TextGenerator::sentence(font::Rng& r, size_t target) const {
  std::string s = capitalize(word(r));
  while (s.size() < target) {
    double u = r.uniform();
    if (u < 0.08)
      s += ",";
    else if (u < 0.10)
      s += " -";
    s += " ";
    double v = r.uniform();
    if (v < 0.06)
      s += num(r, 0, 999);
    else if (v < 0.10)
      s += "\"" + word(r) + "\"";
    else if (v < 0.13)
      s += "(" + word(r) + ")";
    else if (v < 0.20)
      s += capitalize(word(r));
    else
      s += word(r);
  }
  return s + kEnds[r.index(10)];
}

std::string TextGenerator::date(font::Rng& r) const {
  int d = 1 + static_cast<int>(r.index(28)), m = 1 + static_cast<int>(r.index(12));
  std::string y = num(r, 1900, 2039);
  switch (r.index(5)) {
    case 0:
      return std::to_string(d) + " " + kMonths[m - 1] + " " + y;
    case 1:
      return y + "-" + two_digits(m) + "-" + two_digits(d);
    case 2:
      return two_digits(m) + "/" + two_digits(d) + "/" + y.substr(2);
    case 3:
      return std::string(kDays[r.index(7)]) + ", " + kMonths[m - 1] + " " + std::to_string(d) +
             ", " + y;
    default:
      return "on " + std::to_string(d) + "." + std::to_string(m) + "." + y + " at " +
             num(r, 1, 12) + ":" + two_digits(static_cast<int>(r.index(60))) +
             (r.uniform() < 0.5 ? " am" : " pm");
  }
}

std::string TextGenerator::address(font::Rng& r) const {
  std::string a = num(r, 1, 9999);
  if (r.uniform() < 0.2) a += static_cast<char>('A' + r.index(6));
  a += " " + capitalize(word(r)) + " " + kStreets[r.index(10)];
  if (r.uniform() < 0.4) a += ", Apt " + num(r, 1, 99);
  if (r.uniform() < 0.4) a += " #" + num(r, 1, 40);
  a += ", " + capitalize(word(r));
  if (r.uniform() < 0.5) {
    a += ", " + std::string(1, static_cast<char>('A' + r.index(26))) +
         static_cast<char>('A' + r.index(26)) + " " + num(r, 10000, 99999);
  }
  return a;
}

std::string TextGenerator::numbers(font::Rng& r) const {
  switch (r.index(6)) {
    case 0:
      return "$" + num(r, 1, 999) + "." + two_digits(static_cast<int>(r.index(100))) + " for " +
             num(r, 2, 12) + " " + word(r);
    case 1:
      return num(r, 0, 99) + " + " + num(r, 0, 99) + " = " + num(r, 0, 198) + ", " + num(r, 2, 9) +
             " * " + num(r, 2, 9) + " < " + num(r, 50, 99);
    case 2:
      return "(" + num(r, 200, 999) + ") " + num(r, 200, 999) + "-" + num(r, 1000, 9999);
    case 3:
      return num(r, 5, 95) + "% off " + capitalize(word(r)) + " & " + word(r) + "!";
    case 4:
      return "No. " + num(r, 1, 500) + ": " + num(r, 1, 9) + "/" + num(r, 2, 10) + " cup " +
             word(r) + " ~" + num(r, 1, 60) + " min";
    default:
      return "Call " + num(r, 1000000, 9999999) + " at " + num(r, 1, 12) + ":" +
             two_digits(static_cast<int>(r.index(60)));
  }
}

std::string TextGenerator::symbols(font::Rng& r) const {
  switch (r.index(5)) {
    case 0:
      return word(r) + "@" + word(r) + ".com";
    case 1:
      return "~/" + word(r) + "/" + word(r) + "_" + num(r, 1, 99) + ".txt | " + word(r);
    case 2:
      return "if (a[" + num(r, 0, 9) + "] > b) { x = y ^ 2; } // `" + word(r) + "`";
    case 3:
      return "\"" + capitalize(word(r)) + "\" - '" + word(r) + "' <" + word(r) + "> \\ " +
             num(r, 1, 9);
    default: {
      // A run of every kind of mark, in a random order, between words.
      std::string s = capitalize(word(r));
      for (int i = 0; i < 6; ++i)
        s += std::string(" ") + kPunctuation[r.index(kPunctuation.size())] + word(r);
      return s;
    }
  }
}

std::string TextGenerator::capitals(font::Rng& r, size_t target) const {
  std::string s;
  bool all_caps = r.uniform() < 0.5;
  while (s.size() < target) {
    if (!s.empty()) s += " ";
    s += all_caps ? upper(word(r)) : capitalize(word(r));
  }
  return s;
}

std::string TextGenerator::line(font::Rng& r, size_t target) const {
  if (target < 1) target = 1;
  std::string s;
  double u = r.uniform();
  if (u < 0.55)
    s = sentence(r, target);
  else if (u < 0.62)
    s = kPangrams[r.index(10)];
  else if (u < 0.70)
    s = date(r);
  else if (u < 0.77)
    s = address(r);
  else if (u < 0.85)
    s = numbers(r);
  else if (u < 0.93)
    s = symbols(r);
  else
    s = capitals(r, target);
  // Keep a line within about 1.5 times its target, cut at a space.
  size_t limit = target + target / 2 + 4;
  if (s.size() > limit) {
    size_t cut = s.rfind(' ', limit);
    s = s.substr(0, cut == std::string::npos || cut == 0 ? limit : cut);
  }
  while (!s.empty() && s.back() == ' ') s.pop_back();
  while (!s.empty() && s.front() == ' ') s.erase(0, 1);
  if (s.empty()) s = word(r);
  return s;
}

}  // namespace synth::corpus
