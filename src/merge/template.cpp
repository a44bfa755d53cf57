#include "template.h"

#include <sstream>

namespace merge {

namespace {

std::string trim(const std::string& s) {
  const size_t a = s.find_first_not_of(" \t");
  if (a == std::string::npos) return "";
  return s.substr(a, s.find_last_not_of(" \t") - a + 1);
}

bool blank(const std::string& s) {
  return s.find_first_not_of(" \t") == std::string::npos;
}

std::string without_cr(const std::string& s) {
  std::string out;
  for (size_t i = 0; i < s.size(); ++i) {
    if (s[i] == '\r' && i + 1 < s.size() && s[i + 1] == '\n') continue;
    out += s[i];
  }
  return out;
}

}  // namespace

std::vector<std::string> Template::literal_lines() const {
  std::vector<std::string> lines(1);
  for (const TemplatePiece& p : pieces) {
    if (p.field) continue;
    for (char c : p.text) {
      if (c == '\n') {
        lines.emplace_back();
      } else {
        lines.back() += c;
      }
    }
  }
  return lines;
}

Template parse_template(const std::string& raw, const std::string& name) {
  const std::string source = without_cr(raw);
  Template t;
  std::vector<std::string> problems;
  size_t line = 1, column = 1;
  TemplatePiece literal;
  auto flush = [&] {
    if (!literal.text.empty()) t.pieces.push_back(literal);
    literal = TemplatePiece{};
    literal.line = line;
    literal.column = column;
  };
  auto advance = [&](char c) {
    if (c == '\n') {
      ++line;
      column = 1;
    } else if ((static_cast<unsigned char>(c) & 0xC0) != 0x80) {
      ++column;
    }
  };
  for (size_t i = 0; i < source.size();) {
    if (source.compare(i, 3, "\\{{") == 0) {
      if (literal.text.empty()) literal.line = line, literal.column = column;
      literal.text += "{{";
      for (int k = 0; k < 3; ++k) advance(source[i++]);
      continue;
    }
    if (source.compare(i, 2, "{{") != 0) {
      if (literal.text.empty()) literal.line = line, literal.column = column;
      literal.text += source[i];
      advance(source[i++]);
      continue;
    }
    flush();
    const size_t start_line = line, start_column = column;
    const size_t close = source.find("}}", i + 2);
    const size_t newline = source.find('\n', i + 2);
    std::ostringstream where;
    where << name << ": line " << start_line << ", column " << start_column << ": ";
    if (close == std::string::npos || newline < close) {
      problems.push_back(where.str() +
                         "a field opened with {{ is not closed with }} on its line "
                         "(a literal {{ is written \\{{)");
      for (int k = 0; k < 2; ++k) advance(source[i++]);
      continue;
    }
    TemplatePiece field;
    field.field = true;
    field.line = start_line;
    field.column = start_column;
    std::string inner = trim(source.substr(i + 2, close - i - 2));
    if (!inner.empty() && inner.back() == '?') {
      field.optional = true;
      inner = trim(inner.substr(0, inner.size() - 1));
    }
    if (inner.empty()) {
      problems.push_back(where.str() + "a field without a column name");
    } else if (inner.find("{{") != std::string::npos) {
      problems.push_back(where.str() + "a field inside a field");
    }
    field.text = inner;
    t.pieces.push_back(field);
    while (i < close + 2) advance(source[i++]);
    literal.line = line;
    literal.column = column;
  }
  flush();
  if (!problems.empty()) {
    std::string message = problems.front();
    if (problems.size() > 1) message += " (and " + std::to_string(problems.size() - 1) + " more)";
    throw TemplateError(message, problems);
  }
  return t;
}

std::string render(const Template& t,
                   const std::function<std::string(const TemplatePiece&)>& value) {
  std::string out, line;
  bool content = false, empty_optional = false;
  auto end_line = [&](bool newline) {
    // A line of nothing but empty optional fields is dropped with its line break.
    if (!content && empty_optional && blank(line)) {
      line.clear();
    } else {
      out += line;
      if (newline) out += '\n';
      line.clear();
    }
    content = empty_optional = false;
  };
  for (const TemplatePiece& p : t.pieces) {
    if (p.field) {
      const std::string v = without_cr(value(p));
      if (blank(v)) {
        empty_optional = empty_optional || p.optional;
        line += v;
      } else {
        line += v;
        content = true;
      }
      continue;
    }
    for (char c : p.text) {
      if (c == '\n') {
        end_line(true);
        continue;
      }
      line += c;
      if (c != ' ' && c != '\t') content = true;
    }
  }
  end_line(false);
  return out;
}

}  // namespace merge
