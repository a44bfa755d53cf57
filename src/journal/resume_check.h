// Deciding whether a journaled job may be continued now, and saying so to a person.
#pragma once
#include <string>
#include <vector>

#include "journal/journal.h"

namespace journal {

// The JSON paths (e.g. "/pen/up_z_mm") where two profiles (profile_to_json) differ; empty when
// they are the same machine. Throws JournalError when either is not JSON.
std::vector<std::string> profile_differences(const std::string& was, const std::string& now);

// Why `job` cannot be resumed with the machine profile `profile_json` now, or "" when it can: it
// finished or was discarded, it is still being written, or the profile changed (the moves were
// built for the old one, and would land elsewhere on the paper).
std::string resume_refusal(const JobEntry& job, const std::string& profile_json);

// One line for a person: "job 3 (interrupted 2026-12-13T22:50:01Z): "Ink on pap…", page 1 of 1,
// 1234 of 5678 moves done: <message>".
std::string describe(const JobEntry& job);

}  // namespace journal
