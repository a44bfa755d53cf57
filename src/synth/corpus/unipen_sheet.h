// A contact sheet of one UNIPEN site: some of the lines the cleaning kept (black) and some it
// dropped (red, with the reason and where the segment is), so a person can see at a glance that
// the cleaning does the right thing.
#pragma once
#include <map>
#include <string>
#include <vector>

#include "synth/corpus/unipen_lines.h"

namespace synth::corpus::unipen {

class SheetBuilder {
 public:
  explicit SheetBuilder(std::string site, size_t kept_rows = 8, size_t per_reason = 2)
      : site_(std::move(site)), kept_rows_(kept_rows), per_reason_(per_reason) {}
  void add(const CleanLine& line, const std::string& where);
  std::string svg() const;
  void save(const std::string& path) const;  // throws CorpusError if it cannot be written

 private:
  struct Row {
    ink::Ink ink;
    std::string caption;
    bool kept;
  };
  std::string site_;
  size_t kept_rows_, per_reason_;
  std::vector<Row> kept_, dropped_;
  std::map<int, size_t> dropped_per_reason_;
};

}  // namespace synth::corpus::unipen
