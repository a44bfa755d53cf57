// Pages of ink into the jobs the machine runs: each page built into steps (machine::Transform,
// checked against the travel before anything is sent) with its estimated machine time.
#pragma once
#include <cstddef>
#include <stdexcept>
#include <vector>

#include "ink/ink.h"
#include "machine/job.h"
#include "machine/profile.h"

namespace pipeline {

// One page as the machine draws it: a plain value that planning makes, the journal keeps (its job)
// and running consumes.
struct PageJob {
  ink::Ink intended;        // page mm: what is drawn, for previews and the trace's underlay
  machine::Job job;         // absolute targets in steps
  double estimate_s = 0;    // rest-to-rest machine time (machine::job_time_s)
  size_t page = 0;          // its page of the document (from 0), for messages and file names
  size_t journal_page = 0;  // its page in the job journal
  size_t first = 0;         // moves already completed: a resumed page continues from there
};

// A page with a point outside the machine's travel: nothing of any page was sent.
struct PageBoundsError : std::runtime_error {
  PageBoundsError(size_t page_index, const std::string& what)
      : std::runtime_error(what), page(page_index) {}
  size_t page;  // from 0
};

// Every page a job, numbered in order (page and journal_page from 0). Throws PageBoundsError.
std::vector<PageJob> plan_jobs(std::vector<ink::Ink> pages, const machine::Profile& profile);

}  // namespace pipeline
