// A strict reader of CSV files as RFC 4180 writes them: comma-separated fields, quoted fields that
// may hold commas, doubled quotes and line breaks, rows ended by CRLF or LF, a header row naming
// the columns. A UTF-8 byte-order mark is skipped and empty lines are ignored. Anything else (a
// quote inside an unquoted field, text after a closing quote, a quote never closed, a row with the
// wrong number of fields, bytes that are not UTF-8) is refused with the line and column where it
// is, because a guessed field would write the wrong name on someone's envelope.
#pragma once
#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

namespace merge {

struct CsvError : std::runtime_error {
  CsvError(const std::string& message, size_t at_line, size_t at_column)
      : std::runtime_error(message), line(at_line), column(at_column) {}
  size_t line, column;  // 1-based; column counts characters; 0 when the error is the whole file
};

struct CsvLimits {
  size_t max_bytes = 8u << 20;  // a mail merge of thousands of letters is well under a megabyte
  size_t max_rows = 10000;      // data rows, the header not counted
  size_t max_columns = 100;
};

struct CsvRow {
  size_t line = 0;  // the file line the row starts on (a quoted line break makes a row span lines)
  std::vector<std::string> fields;  // one per column, exactly as written (quotes removed)
};

struct CsvTable {
  std::vector<std::string> columns;  // the header's names, without surrounding spaces
  std::vector<CsvRow> rows;
  // The index of a column by name, or -1.
  int column(const std::string& name) const;
};

// Throws CsvError. `name` goes in front of every message ("guests.csv: line 4, column 9: ...").
CsvTable parse_csv(const std::string& bytes, const std::string& name = "the data",
                   const CsvLimits& limits = {});
// Refuses a file over limits.max_bytes before reading it.
CsvTable read_csv_file(const std::string& path, const CsvLimits& limits = {});

}  // namespace merge
