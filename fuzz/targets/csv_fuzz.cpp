// merge::parse_csv on any bytes: a table or merge::CsvError. A table read must be what a merge
// relies on: every row with exactly one field per column, column names not empty and each once.
#include <set>

#include "fuzz_input.h"
#include "merge/csv.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  fuzz::expect_only<merge::CsvError>([&] {
    merge::CsvLimits limits;
    limits.max_rows = 1000;
    const merge::CsvTable t = merge::parse_csv(fuzz::as_string(data, size), "fuzz", limits);
    std::set<std::string> names(t.columns.begin(), t.columns.end());
    if (t.columns.empty() || names.size() != t.columns.size() || names.count("")) std::abort();
    size_t line = 0;
    for (const merge::CsvRow& row : t.rows) {
      if (row.fields.size() != t.columns.size() || row.line <= line) std::abort();
      line = row.line;
    }
  });
  return 0;
}
