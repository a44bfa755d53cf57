// Reading SVG's number lists (path data, points, viewBox, transforms): numbers run together as SVG
// allows ("M1.5.5-2e1", "a1 1 0 00 1 1"), separated by optional whitespace and one comma.
#pragma once
#include <string>
#include <vector>

namespace svg {

class NumberScanner {
 public:
  explicit NumberScanner(const std::string& text) : s_(text) {}

  bool done() const { return i_ >= s_.size(); }
  char peek() const { return s_[i_]; }
  char next() { return s_[i_++]; }
  size_t position() const { return i_; }
  // Up to n characters from here, for error messages.
  std::string rest(size_t n) const { return s_.substr(i_, n); }

  void skip_space();
  void skip_separators();  // whitespace, at most one comma, whitespace
  // A number per the SVG grammar (sign, digits, point, exponent). False, consuming nothing, when
  // there is none here or it is not finite.
  bool number(double& out);
  // An arc flag: exactly one '0' or '1'.
  bool flag(bool& out);

 private:
  const std::string& s_;
  size_t i_ = 0;
};

// Every number in `text` (a points or viewBox list); false if anything else is in it.
bool parse_number_list(const std::string& text, std::vector<double>& out);

}  // namespace svg
