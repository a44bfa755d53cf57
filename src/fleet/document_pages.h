// A queued document into the pages of ink its machine draws. The queue stores documents as given
// (fleet/queue.h); two kinds reach a worker: a merged letter (`penscript merge --json`: it names
// its card or envelope format, docs/merge.md), written in its zones and turned onto the bed if
// need be, and a plain text (`penscript queue add FILE.txt`: {"text": ...}), written as
// `penscript write` writes it with the default page. Either way the job's seed decides the ink,
// so a job written again is the same ink.
#pragma once
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "ink/ink.h"
#include "machine/profile.h"
#include "pipeline/document.h"
#include "text/page.h"

namespace fleet {

// A document the worker cannot write (not JSON, a key missing or wrong, a character the engine
// cannot write, a letter that does not fit): the job fails with this message, nothing moved.
struct DocumentPagesError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct DocumentPages {
  pipeline::Document source;    // what the journal keeps of it, so a resume knows the paper
  text::PageSize size;          // the paper, as the bed sees it
  std::vector<ink::Ink> pages;  // page mm of the bed, shaped to the machine
};

DocumentPages document_pages(const std::string& document_json, int64_t seed,
                             const machine::Profile& profile);

}  // namespace fleet
