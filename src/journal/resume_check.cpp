#include "resume_check.h"

#include <nlohmann/json.hpp>

#include "machine/profile.h"

namespace journal {

using nlohmann::json;

namespace {

// The profile with every key spelled out: one written before a key existed reads with that key's
// default, which is what that older penscript did, so an upgrade alone changes nothing. Text that
// is JSON but no profile any more (a key since removed) is compared as written.
json complete_profile(const std::string& text) {
  json raw = json::parse(text, nullptr, false);
  if (raw.is_discarded()) throw JournalError("journal: a machine profile that is not JSON");
  try {
    return json::parse(machine::profile_to_json(machine::parse_profile(text)));
  } catch (const machine::ProfileError&) {
    return raw;
  }
}

}  // namespace

std::vector<std::string> profile_differences(const std::string& was, const std::string& now) {
  const json a = complete_profile(was), b = complete_profile(now);
  std::vector<std::string> paths;
  for (const json& op : json::diff(a, b)) {
    const std::string path = op.value("path", "");
    if (paths.empty() || paths.back() != path) paths.push_back(path);
  }
  return paths;
}

std::string resume_refusal(const JobEntry& job, const std::string& profile_json) {
  const std::string name = "job " + std::to_string(job.id);
  if (job.state == kDone) return name + " finished (" + job.updated + "): nothing to resume";
  if (job.state == kDiscarded) return name + " was discarded (" + job.updated + ")";
  if (job.state == kRunning) {
    return name + " is being written right now (process " + std::to_string(job.pid) + ")";
  }
  if (job.current_page() >= job.pages.size()) {
    return name + " has every move completed: nothing to resume";
  }
  const std::vector<std::string> changed = profile_differences(job.profile_json, profile_json);
  if (!changed.empty()) {
    std::string list;
    for (size_t i = 0; i < changed.size() && i < 4; ++i) list += (i ? ", " : "") + changed[i];
    if (changed.size() > 4) list += ", ...";
    return "the machine profile changed since " + name + " was written (" + list +
           "): its moves were made for the old one and would not land where the first part is; "
           "resume with the profile it was written with, or discard it";
  }
  return "";
}

std::string describe(const JobEntry& job) {
  const json source = json::parse(job.source_json, nullptr, false);
  std::string what;
  if (source.is_object() && source.contains("text") && source["text"].is_string()) {
    what = source["text"].get<std::string>();
    for (char& c : what) {
      if (c == '\n' || c == '\r' || c == '\t') c = ' ';
    }
    if (what.size() > 40) {
      size_t cut = 40;
      while (cut > 0 && (static_cast<unsigned char>(what[cut]) & 0xC0) == 0x80) --cut;
      what = what.substr(0, cut) + "...";
    }
    what = "\"" + what + "\", ";
  }
  const size_t page = job.current_page();
  std::string out = "job " + std::to_string(job.id) + " (" + job.state + " " + job.updated +
                    "): " + what + "page " + std::to_string(std::min(page + 1, job.pages.size())) +
                    " of " + std::to_string(job.pages.size()) + ", " +
                    std::to_string(job.moves_done()) + " of " + std::to_string(job.moves_total()) +
                    " moves done";
  if (!job.message.empty()) out += ": " + job.message;
  return out;
}

}  // namespace journal
