// A mail merge made into one batch of queue jobs, whole or not at all: the template and the CSV
// rows checked by the merge library (every field of every row, every letter laid out on its card
// or envelope, every point of it on the machine's bed), then one job per letter with the letter's
// own seed (merge::letter_seed), so a job written again is the same ink. `penscript merge` checks
// its letters the same way before it writes previews or documents.
#pragma once
#include <string>
#include <vector>

#include "fleet/queue.h"
#include "machine/profile.h"
#include "merge/csv.h"
#include "merge/document.h"
#include "merge/letter.h"
#include "merge/merge.h"
#include "merge/template.h"
#include "synth/engine.h"

namespace fleet {

struct CheckedMerge {
  std::vector<merge::Document> documents;  // one per data row, in order
  std::vector<merge::Letter> letters;      // each document written on its format
};

// Every row made into its document and written, and every letter built for `profile`'s bed
// (turned onto it if need be). `options.engine` is set from `engine`. Throws merge::MergeError
// listing every problem, each naming the row's line in the CSV file and the column.
CheckedMerge check_merge(const merge::CsvTable& data, const merge::Template& body,
                         const merge::Template* return_address, merge::MergeOptions options,
                         synth::Engine& engine, const machine::Profile& profile);

// The texts of a merge as a person hands them over (files read, or a web form); each name goes in
// front of its messages ("guests.csv: line 4, column 9: ...").
struct MergeTexts {
  std::string template_text, template_name = "the template";
  std::string csv_text, csv_name = "the data";
  std::string return_address_text, return_address_name = "the return address";  // "": none
};

// The merge parsed (the CSV within `limits`), checked as check_merge() does, and made into one
// NewJob per letter: its title, its document JSON (merge::to_json, as `penscript merge --json`
// writes it) and its seed. A CSV or template that cannot be read is a merge::MergeError too, so a
// caller has one refusal to report.
std::vector<NewJob> merge_jobs(const MergeTexts& texts, const merge::MergeOptions& options,
                               synth::Engine& engine, const machine::Profile& profile,
                               const merge::CsvLimits& limits = {});

// One job per document, as merge_jobs() makes them.
std::vector<NewJob> jobs_from_merged(const std::vector<merge::Document>& documents);

}  // namespace fleet
