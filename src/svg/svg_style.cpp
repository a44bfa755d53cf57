#include "svg_style.h"

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <sstream>

namespace svg {

namespace {

std::string trim(const std::string& s) {
  size_t a = 0, b = s.size();
  while (a < b && std::isspace(static_cast<unsigned char>(s[a]))) ++a;
  while (b > a && std::isspace(static_cast<unsigned char>(s[b - 1]))) --b;
  return s.substr(a, b - a);
}

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

std::string strip_comments(const std::string& css) {
  std::string out;
  for (size_t i = 0; i < css.size(); ++i) {
    if (css.compare(i, 2, "/*") == 0) {
      const size_t end = css.find("*/", i + 2);
      if (end == std::string::npos) break;
      i = end + 1;
      continue;
    }
    out += css[i];
  }
  return out;
}

bool is_name_char(char c) {
  return std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' || c == ':';
}

std::vector<std::string> classes_of(const XmlElement& e) {
  std::vector<std::string> out;
  if (const std::string* c = e.attribute("class")) {
    std::istringstream in(*c);
    std::string word;
    while (in >> word) out.push_back(word);
  }
  return out;
}

// A number at the start of a value ("0", "0px", "0.0"), for the zero tests.
bool is_zero(const std::string& value) {
  const char* s = value.c_str();
  char* end = nullptr;
  const double v = std::strtod(s, &end);
  return end != s && v == 0;
}

}  // namespace

std::vector<std::pair<std::string, std::string>> parse_declarations(const std::string& text) {
  std::vector<std::pair<std::string, std::string>> out;
  std::istringstream in(strip_comments(text));
  std::string item;
  while (std::getline(in, item, ';')) {
    const size_t colon = item.find(':');
    if (colon == std::string::npos) continue;
    std::string name = lower(trim(item.substr(0, colon)));
    std::string value = trim(item.substr(colon + 1));
    const size_t important = lower(value).find("!important");
    if (important != std::string::npos) value = trim(value.substr(0, important));
    if (!name.empty()) out.emplace_back(name, value);
  }
  return out;
}

void StyleSheet::add(const std::string& text) {
  const std::string css = strip_comments(text);
  size_t i = 0;
  while (i < css.size()) {
    const size_t open = css.find('{', i);
    if (open == std::string::npos) break;
    const std::string selectors = trim(css.substr(i, open - i));
    // Find the matching close brace (at-rules like @media nest one level).
    size_t depth = 1, j = open + 1;
    for (; j < css.size() && depth > 0; ++j) {
      if (css[j] == '{') ++depth;
      if (css[j] == '}') --depth;
    }
    const size_t close = depth == 0 ? j - 1 : css.size();  // an unclosed block runs to the end
    const std::string body = css.substr(open + 1, close - open - 1);
    i = j;
    if (!selectors.empty() && selectors[0] == '@') {
      ++unsupported_;
      continue;
    }
    const auto declarations = parse_declarations(body);
    std::istringstream list(selectors);
    std::string selector;
    while (std::getline(list, selector, ',')) {
      selector = trim(selector);
      Rule rule;
      rule.declarations = declarations;
      bool ok = !selector.empty();
      size_t k = 0;
      if (k < selector.size() && selector[k] == '*') ++k;
      auto name_at = [&](size_t from) {
        size_t e = from;
        while (e < selector.size() && is_name_char(selector[e])) ++e;
        return e;
      };
      if (k < selector.size() && is_name_char(selector[k])) {
        const size_t e = name_at(k);
        rule.tag = selector.substr(k, e - k);
        rule.specificity += 1;
        k = e;
      }
      while (ok && k < selector.size()) {
        const char kind = selector[k];
        const size_t e = name_at(k + 1);
        if ((kind != '.' && kind != '#') || e == k + 1) {
          ok = false;
          break;
        }
        if (kind == '.') {
          rule.classes.push_back(selector.substr(k + 1, e - k - 1));
          rule.specificity += 10;
        } else {
          rule.id = selector.substr(k + 1, e - k - 1);
          rule.specificity += 100;
        }
        k = e;
      }
      if (!ok) {
        ++unsupported_;
        continue;
      }
      rule.order = rules_.size();
      rules_.push_back(std::move(rule));
    }
  }
  std::stable_sort(rules_.begin(), rules_.end(), [](const Rule& a, const Rule& b) {
    return a.specificity != b.specificity ? a.specificity < b.specificity : a.order < b.order;
  });
}

std::vector<std::pair<std::string, std::string>> StyleSheet::matching(const XmlElement& e) const {
  std::vector<std::pair<std::string, std::string>> out;
  if (rules_.empty()) return out;
  const std::vector<std::string> classes = classes_of(e);
  const std::string* id = e.attribute("id");
  for (const Rule& r : rules_) {
    if (!r.tag.empty() && r.tag != e.name) continue;
    if (!r.id.empty() && (!id || *id != r.id)) continue;
    bool all = true;
    for (const std::string& c : r.classes) {
      if (std::find(classes.begin(), classes.end(), c) == classes.end()) all = false;
    }
    if (!all) continue;
    out.insert(out.end(), r.declarations.begin(), r.declarations.end());
  }
  return out;
}

Style compute_style(const XmlElement& element, const Style& parent, const StyleSheet& sheet) {
  Style s = parent;
  s.display = true;
  s.transparent = false;
  auto apply = [&](const std::string& name, const std::string& raw) {
    const std::string value = lower(trim(raw));
    if (value == "inherit") return;  // already the parent's (for the inherited ones)
    if (name == "stroke") {
      s.stroke = value != "none" && !value.empty();
    } else if (name == "fill") {
      s.fill = value != "none" && !value.empty();
    } else if (name == "stroke-width") {
      s.stroke_width_zero = is_zero(value);
    } else if (name == "stroke-opacity") {
      s.stroke_transparent = is_zero(value);
    } else if (name == "visibility") {
      s.visible = value == "visible";
    } else if (name == "display") {
      s.display = value != "none";
    } else if (name == "opacity") {
      s.transparent = is_zero(value);
    }
  };
  for (const char* name :
       {"stroke", "fill", "stroke-width", "stroke-opacity", "visibility", "display", "opacity"}) {
    if (const std::string* v = element.attribute(name)) apply(name, *v);
  }
  for (const auto& [name, value] : sheet.matching(element)) apply(name, value);
  if (const std::string* style = element.attribute("style")) {
    for (const auto& [name, value] : parse_declarations(*style)) apply(name, value);
  }
  return s;
}

}  // namespace svg
