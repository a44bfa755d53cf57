// A journaled job taken up again: which job (the last one that can be continued, or one by number),
// and its pages still to do, each continuing from its first move not completed (run_jobs() brings
// the pen back to it after a fresh HOME).
#pragma once
#include <cstddef>
#include <string>
#include <vector>

#include "journal/journal.h"
#include "machine/profile.h"
#include "pipeline/page_job.h"

namespace pipeline {

// `which`: empty or "last" for the last job that can be resumed, else a job number. Throws
// std::invalid_argument for a bad number, std::runtime_error when there is no such job or it cannot
// be resumed on `profile` (journal::resume_refusal), saying why.
journal::JobEntry job_to_resume(journal::Journal& journal, const std::string& which,
                                const machine::Profile& profile);

// Marks job `id` as not to be resumed; returns it as it was. Throws std::runtime_error for no
// such job, or one running (journal::resume_refusal says so).
journal::JobEntry discard_job(journal::Journal& journal, int64_t id);

struct ResumedPages {
  std::vector<PageJob> pages;              // from the first page not complete
  size_t done_already = 0;                 // moves of the whole job completed before
  size_t of_pages = 0;                     // pages of the document the job was written from
  double width_mm = 148, height_mm = 210;  // its paper, as the journal's source says
};

// The pages of `entry` still to do, read from the journal. Throws journal::JournalError.
ResumedPages resume_pages(journal::Journal& journal, const journal::JobEntry& entry);

}  // namespace pipeline
