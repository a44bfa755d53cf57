#include "merge.h"

#include <algorithm>
#include <set>

#include "text/page_format.h"

namespace merge {

namespace {

bool blank(const std::string& s) {
  return s.find_first_not_of(" \t\r\n") == std::string::npos;
}

// Line breaks are not characters an engine writes: the layout breaks the line there.
std::string one_line(std::string s) {
  std::replace(s.begin(), s.end(), '\n', ' ');
  std::replace(s.begin(), s.end(), '\r', ' ');
  return s;
}

std::string quoted_list(const std::string& chars) {
  std::string out;
  for (size_t i = 0; i < chars.size();) {
    const unsigned char c = static_cast<unsigned char>(chars[i]);
    const size_t n = c >= 0xF0 ? 4 : c >= 0xE0 ? 3 : c >= 0xC0 ? 2 : 1;
    out += (out.empty() ? "'" : ", '") + chars.substr(i, n) + "'";
    i += n;
  }
  return out;
}

// A template file ends in a line break; the letter does not need it.
std::string without_trailing_space(std::string s) {
  s.erase(s.find_last_not_of(" \t\r\n") + 1);
  return s;
}

std::string first_line(const std::string& text) {
  const size_t start = text.find_first_not_of(" \t\n");
  if (start == std::string::npos) return "";
  std::string line = text.substr(start, text.find('\n', start) - start);
  line.erase(line.find_last_not_of(" \t") + 1);
  if (line.size() > 60) line = line.substr(0, 57) + "...";
  return line;
}

class Problems {
 public:
  explicit Problems(size_t limit) : limit_(limit) {}
  void add(const std::string& p) {
    if (list_.size() < limit_) list_.push_back(p);
    ++total_;
  }
  bool any() const { return total_ > 0; }
  size_t total() const { return total_; }
  [[noreturn]] void raise() { throw MergeError(list_, total_); }

 private:
  size_t limit_, total_ = 0;
  std::vector<std::string> list_;
};

// The template's own problems, once for the merge: fields naming no column, characters the
// engine cannot write in its text.
void check_template(const Template& t, const std::string& what, const CsvTable& data,
                    const synth::Engine& engine, Problems& problems) {
  std::set<std::string> reported;
  for (const TemplatePiece& p : t.pieces) {
    if (!p.field || data.column(p.text) >= 0 || !reported.insert(p.text).second) continue;
    std::string columns;
    for (const std::string& c : data.columns) columns += (columns.empty() ? "" : ", ") + c;
    problems.add(what + ": line " + std::to_string(p.line) + ", column " +
                 std::to_string(p.column) + ": {{" + p.text + "}} names no column of the data (" +
                 columns + ")");
  }
  const std::vector<std::string> lines = t.literal_lines();
  for (size_t k = 0; k < lines.size(); ++k) {
    const std::string bad = engine.unsupported(lines[k]);
    if (!bad.empty()) {
      problems.add(what + ": line " + std::to_string(k + 1) + ": the '" + engine.name() +
                   "' engine cannot write " + quoted_list(bad));
    }
  }
}

// Each field of `t` on `row`: required ones not empty, every character writable.
std::string fill(const Template& t, const CsvRow& row, const CsvTable& data,
                 const synth::Engine& engine, Problems& problems) {
  const std::string where = "line " + std::to_string(row.line) + ", column '";
  std::set<std::string> checked;
  return render(t, [&](const TemplatePiece& p) -> std::string {
    const int k = data.column(p.text);
    if (k < 0) return "";  // reported once by check_template
    const std::string& value = row.fields[static_cast<size_t>(k)];
    if (!checked.insert(p.text).second) return value;
    if (blank(value) && !p.optional) {
      problems.add(where + p.text + "': empty, and the template needs it (write {{" + p.text +
                   "?}} to let it be empty)");
    }
    const std::string bad = engine.unsupported(one_line(value));
    if (!bad.empty()) {
      problems.add(where + p.text + "': the '" + engine.name() + "' engine cannot write " +
                   quoted_list(bad));
    }
    return value;
  });
}

}  // namespace

MergeError::MergeError(std::vector<std::string> list, size_t count)
    : std::runtime_error(std::to_string(count) + " problem" + (count == 1 ? "" : "s") +
                         " in the merge; nothing was made" +
                         (list.empty() ? std::string() : ": " + list.front())),
      problems(std::move(list)),
      total(count) {}

uint64_t letter_seed(uint64_t base, size_t row) {
  uint64_t z = base + static_cast<uint64_t>(row) * 0x9E3779B97F4A7C15ull;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  z ^= z >> 31;
  return z >> 11;
}

std::vector<Document> make_documents(const CsvTable& data, const Template& body,
                                     const Template* return_address, const MergeOptions& options,
                                     const synth::Engine& engine) {
  Problems problems(options.max_problems);
  const text::PageFormat format = text::page_format(options.format);
  if (data.rows.empty())
    problems.add("the data has a header but no rows: there is nothing to merge");
  if (return_address && !format.envelope) {
    problems.add("a return address goes on an envelope, not on a " + format.description);
  }
  check_template(body, "the template", data, engine, problems);
  if (return_address) check_template(*return_address, "the return address", data, engine, problems);

  std::vector<Document> documents;
  for (size_t r = 0; r < data.rows.size(); ++r) {
    const CsvRow& row = data.rows[r];
    const size_t before = problems.total();
    Document d;
    d.row = r + 1;
    d.line = row.line;
    d.format = format.name;
    d.engine = options.engine;
    d.options = options.options;
    d.options.seed = letter_seed(options.options.seed, d.row);
    d.text = without_trailing_space(fill(body, row, data, engine, problems));
    if (return_address) {
      d.return_address = without_trailing_space(fill(*return_address, row, data, engine, problems));
    }
    if (blank(d.text) && problems.total() == before) {  // not when a field said why already
      problems.add("line " + std::to_string(row.line) + ": the letter has no text to write");
    }
    d.title = "row " + std::to_string(d.row) + ": " + first_line(d.text);
    documents.push_back(std::move(d));
  }
  if (problems.any()) problems.raise();
  return documents;
}

}  // namespace merge
