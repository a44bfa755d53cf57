#include "svg_numbers.h"

#include <cctype>
#include <charconv>
#include <cmath>

namespace svg {

namespace {
bool is_space(char c) {
  return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f';
}
bool is_digit(char c) {
  return c >= '0' && c <= '9';
}
}  // namespace

void NumberScanner::skip_space() {
  while (!done() && is_space(peek())) ++i_;
}

void NumberScanner::skip_separators() {
  skip_space();
  if (!done() && peek() == ',') {
    ++i_;
    skip_space();
  }
}

bool NumberScanner::number(double& out) {
  size_t j = i_;
  if (j < s_.size() && (s_[j] == '+' || s_[j] == '-')) ++j;
  const size_t mantissa = j;
  while (j < s_.size() && is_digit(s_[j])) ++j;
  bool digits = j > mantissa;
  if (j < s_.size() && s_[j] == '.') {
    ++j;
    const size_t fraction = j;
    while (j < s_.size() && is_digit(s_[j])) ++j;
    digits = digits || j > fraction;
  }
  if (!digits) return false;
  if (j < s_.size() && (s_[j] == 'e' || s_[j] == 'E')) {
    size_t k = j + 1;
    if (k < s_.size() && (s_[k] == '+' || s_[k] == '-')) ++k;
    const size_t exponent = k;
    while (k < s_.size() && is_digit(s_[k])) ++k;
    if (k > exponent) j = k;  // "1em" is 1 then "em": the 'e' is not an exponent
  }
  // from_chars does not take a leading '+'.
  const size_t from = s_[i_] == '+' ? i_ + 1 : i_;
  double v = 0;
  const auto r = std::from_chars(s_.data() + from, s_.data() + j, v);
  if (r.ec != std::errc() || r.ptr != s_.data() + j || !std::isfinite(v)) return false;
  out = v;
  i_ = j;
  return true;
}

bool NumberScanner::flag(bool& out) {
  if (done() || (peek() != '0' && peek() != '1')) return false;
  out = next() == '1';
  return true;
}

bool parse_number_list(const std::string& text, std::vector<double>& out) {
  NumberScanner in(text);
  in.skip_space();
  while (!in.done()) {
    double v;
    if (!in.number(v)) return false;
    out.push_back(v);
    in.skip_separators();
  }
  return true;
}

}  // namespace svg
