// The files `penscript queue add` reads into one batch: a plain text file is one document with
// default options ({"text": ...}); a documents file is a JSON array of document objects, each
// stored as given (another part of penscript writes them: the text with page and engine options
// and perhaps a seed), or the documents file `penscript merge --json` writes.
#pragma once
#include <string>
#include <vector>

#include "fleet/queue.h"

namespace fleet {

// A document's seed is its "seed" member when it has an integer one; otherwise a fresh random
// seed, kept with the job so that writing it again writes the same ink.
std::vector<NewJob> jobs_from_text_file(const std::string& path);
std::vector<NewJob> jobs_from_documents_file(const std::string& path);
// The same from text already read, `name` for messages and titles.
NewJob job_from_text(const std::string& name, const std::string& text);
std::vector<NewJob> jobs_from_documents(const std::string& name, const std::string& json_text);

}  // namespace fleet
