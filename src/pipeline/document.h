// A document: text with the engine and page options that write it, what `penscript write` is
// asked for and what a fleet worker takes from a queue; and what the job journal keeps of it.
#pragma once
#include <cstddef>
#include <string>
#include <vector>

#include "pipeline/page_job.h"
#include "pipeline/pages.h"
#include "synth/engine.h"
#include "text/page.h"

namespace pipeline {

struct Document {
  std::string text;
  std::string engine;  // synth::make_engine's name
  synth::Options synth;
  PageOptions page;
};

// The journal's source for a job written from `doc` (journal::Journal::begin): the text and every
// option a person would ask about, the page in mm, the document's page (from 1) of each of
// `jobs`, and how many pages the document has; resume_pages() reads the pages back from it.
std::string journal_source(const std::string& command, const Document& doc,
                           const text::PageSize& size, const std::vector<PageJob>& jobs,
                           size_t of_pages);

}  // namespace pipeline
