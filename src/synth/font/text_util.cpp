#include "text_util.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "glyph.h"

namespace synth::font {

std::string read_text_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw FontError(path + ": cannot read the font file");
  std::ostringstream buf;
  buf << in.rdbuf();
  return buf.str();
}

std::string file_stem(const std::string& path) {
  size_t slash = path.find_last_of('/');
  std::string base = slash == std::string::npos ? path : path.substr(slash + 1);
  size_t dot = base.find_last_of('.');
  return dot == std::string::npos || dot == 0 ? base : base.substr(0, dot);
}

size_t element_end(const std::string& text, size_t pos) {
  char quote = 0;
  for (size_t i = pos; i < text.size(); ++i) {
    char c = text[i];
    if (quote) {
      if (c == quote) quote = 0;
    } else if (c == '"' || c == '\'') {
      quote = c;
    } else if (c == '>') {
      return i;
    }
  }
  return std::string::npos;
}

std::string element_at(const std::string& text, size_t pos, const std::string& file) {
  const size_t end = element_end(text, pos);
  if (end == std::string::npos) {
    throw FontError(file + ": an element at offset " + std::to_string(pos) + " never closes");
  }
  return text.substr(pos, end - pos + 1);
}

bool attribute(const std::string& element, const std::string& name, std::string& value) {
  size_t pos = 0;
  while ((pos = element.find(name, pos)) != std::string::npos) {
    // A whole attribute name: preceded by whitespace, followed by optional spaces and '='.
    bool starts = pos > 0 && std::isspace(static_cast<unsigned char>(element[pos - 1]));
    size_t i = pos + name.size();
    while (i < element.size() && std::isspace(static_cast<unsigned char>(element[i]))) ++i;
    if (starts && i < element.size() && element[i] == '=') {
      ++i;
      while (i < element.size() && std::isspace(static_cast<unsigned char>(element[i]))) ++i;
      if (i < element.size() && (element[i] == '"' || element[i] == '\'')) {
        char q = element[i];
        size_t end = element.find(q, i + 1);
        if (end == std::string::npos) return false;
        value = element.substr(i + 1, end - i - 1);
        return true;
      }
    }
    pos += name.size();
  }
  return false;
}

std::string decode_entities(const std::string& s) {
  std::string out;
  out.reserve(s.size());
  for (size_t i = 0; i < s.size(); ++i) {
    if (s[i] != '&') {
      out += s[i];
      continue;
    }
    size_t semi = s.find(';', i);
    if (semi == std::string::npos || semi - i > 10) {
      out += s[i];
      continue;
    }
    std::string ent = s.substr(i + 1, semi - i - 1);
    std::string rep;
    if (ent == "amp")
      rep = "&";
    else if (ent == "lt")
      rep = "<";
    else if (ent == "gt")
      rep = ">";
    else if (ent == "quot")
      rep = "\"";
    else if (ent == "apos")
      rep = "'";
    else if (ent.size() > 1 && ent[0] == '#') {
      bool hex = ent[1] == 'x' || ent[1] == 'X';
      const char* digits = ent.c_str() + (hex ? 2 : 1);
      char* end = nullptr;
      long v = std::strtol(digits, &end, hex ? 16 : 10);
      if (end != digits && *end == 0 && v > 0 && v <= 0x10FFFF)
        rep = utf8_encode(static_cast<char32_t>(v));
    }
    if (rep.empty()) {
      out += s[i];
      continue;
    }
    out += rep;
    i = semi;
  }
  return out;
}

std::u32string utf8_decode(const std::string& s) {
  std::u32string out;
  for (size_t i = 0; i < s.size();) {
    unsigned char c = static_cast<unsigned char>(s[i]);
    int len = c < 0x80 ? 1 : (c >> 5) == 6 ? 2 : (c >> 4) == 14 ? 3 : (c >> 3) == 30 ? 4 : 0;
    if (len == 0 || i + len > s.size()) {
      out.push_back(0xFFFD);
      ++i;
      continue;
    }
    char32_t cp = len == 1 ? c : len == 2 ? (c & 0x1F) : len == 3 ? (c & 0x0F) : (c & 0x07);
    bool ok = true;
    for (int k = 1; k < len; ++k) {
      unsigned char cc = static_cast<unsigned char>(s[i + k]);
      if ((cc >> 6) != 2) ok = false;
      cp = (cp << 6) | (cc & 0x3F);
    }
    out.push_back(ok ? cp : 0xFFFD);
    i += ok ? len : 1;
  }
  return out;
}

std::string utf8_encode(char32_t c) {
  std::string out;
  if (c < 0x80) {
    out += static_cast<char>(c);
  } else if (c < 0x800) {
    out += static_cast<char>(0xC0 | (c >> 6));
    out += static_cast<char>(0x80 | (c & 0x3F));
  } else if (c < 0x10000) {
    out += static_cast<char>(0xE0 | (c >> 12));
    out += static_cast<char>(0x80 | ((c >> 6) & 0x3F));
    out += static_cast<char>(0x80 | (c & 0x3F));
  } else {
    out += static_cast<char>(0xF0 | (c >> 18));
    out += static_cast<char>(0x80 | ((c >> 12) & 0x3F));
    out += static_cast<char>(0x80 | ((c >> 6) & 0x3F));
    out += static_cast<char>(0x80 | (c & 0x3F));
  }
  return out;
}

std::string display_char(char32_t c) {
  if (c >= 0x21 && c <= 0x7E) return std::string(1, static_cast<char>(c));
  char buf[16];
  std::snprintf(buf, sizeof buf, "U+%04X", static_cast<unsigned>(c));
  return buf;
}

double parse_number(const std::string& s, const std::string& what) {
  const char* start = s.c_str();
  char* end = nullptr;
  double v = std::strtod(start, &end);
  while (end && *end && std::isspace(static_cast<unsigned char>(*end))) ++end;
  if (end == start || (end && *end) || !std::isfinite(v))
    throw FontError(what + ": not a number: '" + s + "'");
  return v;
}

}  // namespace synth::font
