#include "csv.h"

#include <filesystem>
#include <fstream>
#include <sstream>

namespace merge {

namespace {

// The length of the UTF-8 sequence at `i`, or 0 when it is not well-formed UTF-8 (overlong forms,
// surrogates and code points past U+10FFFF included).
size_t utf8_sequence(const std::string& s, size_t i) {
  const auto b = [&](size_t k) { return static_cast<unsigned char>(s[k]); };
  const unsigned char c = b(i);
  if (c < 0x80) return 1;
  size_t n = 0;
  unsigned char lo = 0x80, hi = 0xBF;
  if (c >= 0xC2 && c <= 0xDF) {
    n = 2;
  } else if (c >= 0xE0 && c <= 0xEF) {
    n = 3;
    if (c == 0xE0) lo = 0xA0;
    if (c == 0xED) hi = 0x9F;
  } else if (c >= 0xF0 && c <= 0xF4) {
    n = 4;
    if (c == 0xF0) lo = 0x90;
    if (c == 0xF4) hi = 0x8F;
  } else {
    return 0;
  }
  if (i + n > s.size()) return 0;
  if (b(i + 1) < lo || b(i + 1) > hi) return 0;
  for (size_t k = 2; k < n; ++k) {
    if (b(i + k) < 0x80 || b(i + k) > 0xBF) return 0;
  }
  return n;
}

std::string trim(const std::string& s) {
  const size_t a = s.find_first_not_of(" \t");
  if (a == std::string::npos) return "";
  return s.substr(a, s.find_last_not_of(" \t") - a + 1);
}

class Reader {
 public:
  Reader(const std::string& bytes, const std::string& name, const CsvLimits& limits)
      : s_(bytes), name_(name), limits_(limits) {}

  CsvTable read() {
    if (s_.size() > limits_.max_bytes) {
      fail(0, 0,
           "is " + std::to_string(s_.size()) + " bytes; a merge reads at most " +
               std::to_string(limits_.max_bytes));
    }
    if (s_.compare(0, 3, "\xEF\xBB\xBF") == 0) i_ = 3;
    CsvTable table;
    CsvRow row;
    bool header = true;
    while (next(row)) {
      if (header) {
        read_header(row, table);
        header = false;
        continue;
      }
      if (row.fields.size() != table.columns.size()) {
        fail(row.line, 0,
             std::to_string(row.fields.size()) + " field" + (row.fields.size() == 1 ? "" : "s") +
                 ", but the header has " + std::to_string(table.columns.size()) +
                 " (a field holding a comma needs quotes)");
      }
      if (table.rows.size() == limits_.max_rows) {
        fail(row.line, 0,
             "more than " + std::to_string(limits_.max_rows) + " rows; split the merge");
      }
      table.rows.push_back(std::move(row));
    }
    if (header) fail(0, 0, "is empty: it needs a header row naming the columns");
    return table;
  }

 private:
  [[noreturn]] void fail(size_t line, size_t column, const std::string& what) const {
    std::ostringstream m;
    m << name_;
    if (line > 0) m << ": line " << line;
    if (column > 0) m << ", column " << column;
    m << (line > 0 ? ": " : " ") << what;
    throw CsvError(m.str(), line, column);
  }

  bool at_end() const { return i_ >= s_.size(); }
  char peek() const { return s_[i_]; }

  // Consumes one character (a whole UTF-8 sequence), keeping the line and column.
  void take(std::string& out) {
    const unsigned char c = static_cast<unsigned char>(s_[i_]);
    if (c == 0) fail(line_, column_, "a NUL byte: this is not a text file");
    const size_t n = utf8_sequence(s_, i_);
    if (n == 0) fail(line_, column_, "bytes that are not UTF-8 (save the file as UTF-8 CSV)");
    out.append(s_, i_, n);
    i_ += n;
    ++column_;
    if (c == '\n') {
      ++line_;
      column_ = 1;
    }
  }

  // At a line break (CRLF or LF): consumes it and says so.
  bool line_break() {
    if (peek() == '\n' || (peek() == '\r' && i_ + 1 < s_.size() && s_[i_ + 1] == '\n')) {
      i_ += peek() == '\r' ? 2 : 1;
      ++line_;
      column_ = 1;
      return true;
    }
    if (peek() == '\r') fail(line_, column_, "a carriage return without a line feed");
    return false;
  }

  // The next row into `row`; false at the end of the input. Empty lines are skipped.
  bool next(CsvRow& row) {
    while (!at_end() && line_break()) {
    }
    if (at_end()) return false;
    row.line = line_;
    row.fields.clear();
    for (;;) {
      if (row.fields.size() == limits_.max_columns) {
        fail(line_, column_, "more than " + std::to_string(limits_.max_columns) + " fields");
      }
      row.fields.push_back(field());
      if (at_end() || line_break()) return true;
      if (peek() != ',') fail(line_, column_, "expected a comma or the end of the row");
      ++i_;
      ++column_;
    }
  }

  std::string field() {
    std::string out;
    if (at_end() || peek() != '"') {
      while (!at_end() && peek() != ',' && peek() != '\n' && peek() != '\r') {
        if (peek() == '"') {
          fail(line_, column_,
               "a quote inside an unquoted field (quote the whole field and double the quote: "
               "\"5\"\" tall\")");
        }
        take(out);
      }
      return out;
    }
    const size_t open_line = line_, open_column = column_;
    ++i_;
    ++column_;
    for (;;) {
      if (at_end()) {
        fail(open_line, open_column,
             "a quote that is never closed (a quote inside a quoted "
             "field is written twice: \"\")");
      }
      if (peek() == '"') {
        if (i_ + 1 < s_.size() && s_[i_ + 1] == '"') {
          out += '"';
          i_ += 2;
          column_ += 2;
          continue;
        }
        ++i_;
        ++column_;
        if (!at_end() && peek() != ',' && peek() != '\n' && peek() != '\r') {
          fail(line_, column_, "text after the closing quote of a field");
        }
        return out;
      }
      take(out);
    }
  }

  void read_header(const CsvRow& row, CsvTable& table) const {
    for (size_t k = 0; k < row.fields.size(); ++k) {
      const std::string name = trim(row.fields[k]);
      if (name.empty()) {
        fail(
            row.line, 0,
            "the header's field " + std::to_string(k + 1) + " is empty: every column needs a name");
      }
      for (const std::string& seen : table.columns) {
        if (seen == name) fail(row.line, 0, "the header names column '" + name + "' twice");
      }
      table.columns.push_back(name);
    }
  }

  const std::string& s_;
  const std::string& name_;
  const CsvLimits& limits_;
  size_t i_ = 0, line_ = 1, column_ = 1;
};

}  // namespace

int CsvTable::column(const std::string& name) const {
  for (size_t k = 0; k < columns.size(); ++k) {
    if (columns[k] == name) return static_cast<int>(k);
  }
  return -1;
}

CsvTable parse_csv(const std::string& bytes, const std::string& name, const CsvLimits& limits) {
  return Reader(bytes, name, limits).read();
}

CsvTable read_csv_file(const std::string& path, const CsvLimits& limits) {
  std::error_code ec;
  const auto size = std::filesystem::file_size(path, ec);
  if (ec) throw CsvError(path + ": cannot read it (" + ec.message() + ")", 0, 0);
  if (size > limits.max_bytes) {
    throw CsvError(path + " is " + std::to_string(size) + " bytes; a merge reads at most " +
                       std::to_string(limits.max_bytes),
                   0, 0);
  }
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  if (!in) throw CsvError(path + ": cannot read it", 0, 0);
  return parse_csv(text.str(), path, limits);
}

}  // namespace merge
