#include "pipeline/resume_jobs.h"

#include <nlohmann/json.hpp>
#include <optional>
#include <stdexcept>

#include "journal/resume_check.h"
#include "machine/preview.h"

namespace pipeline {

journal::JobEntry job_to_resume(journal::Journal& jn, const std::string& which,
                                const machine::Profile& profile) {
  std::optional<journal::JobEntry> entry;
  if (which.empty() || which == "last") {
    entry = jn.last_resumable();
    if (!entry) {
      std::string recent;
      for (const journal::JobEntry& e : jn.recent(3)) recent += "\n  " + journal::describe(e);
      throw std::runtime_error("nothing to resume: no interrupted or stopped job in " + jn.path() +
                               (recent.empty() ? std::string() : "; the last jobs:" + recent));
    }
  } else {
    int64_t id = 0;
    try {
      size_t used = 0;
      id = std::stoll(which, &used);
      if (used != which.size()) throw std::invalid_argument("");
    } catch (const std::exception&) {
      throw std::invalid_argument("--resume " + which + ": a job number from the journal");
    }
    entry = jn.job(id);
    if (!entry) throw std::runtime_error("no job " + which + " in " + jn.path());
  }
  const std::string refusal = journal::resume_refusal(*entry, machine::profile_to_json(profile));
  if (!refusal.empty()) throw std::runtime_error(refusal);
  return *entry;
}

journal::JobEntry discard_job(journal::Journal& jn, int64_t id) {
  const auto entry = jn.job(id);
  if (!entry) throw std::runtime_error("no job " + std::to_string(id) + " in " + jn.path());
  if (entry->state == journal::kRunning) {
    throw std::runtime_error(journal::resume_refusal(*entry, entry->profile_json));
  }
  jn.set_state(entry->id, journal::kDiscarded, "discarded by the user");
  return *entry;
}

ResumedPages resume_pages(journal::Journal& jn, const journal::JobEntry& entry) {
  const nlohmann::json source = nlohmann::json::parse(entry.source_json, nullptr, false);
  const bool has_source = source.is_object();
  ResumedPages out;
  if (has_source && source.contains("page_mm") && source["page_mm"].is_array() &&
      source["page_mm"].size() == 2 && source["page_mm"][0].is_number() &&
      source["page_mm"][1].is_number()) {
    out.width_mm = source["page_mm"][0].get<double>();
    out.height_mm = source["page_mm"][1].get<double>();
  }
  out.of_pages = entry.pages.size();
  if (has_source && source.value("of_pages", 0) > 0) out.of_pages = source["of_pages"];
  const bool numbered = has_source && source.contains("pages") && source["pages"].is_array();
  for (size_t p = 0; p < entry.pages.size(); ++p) {
    if (p < entry.current_page()) {
      out.done_already += entry.pages[p].total;
      continue;
    }
    PageJob pj;
    pj.job = jn.page_job(entry.id, p);
    pj.intended = machine::job_to_ink(pj.job);
    pj.first = entry.pages[p].done;
    pj.journal_page = pj.page = p;
    // `penscript write --only-page` journals one page of several: keep its number in the text.
    if (numbered && p < source["pages"].size() && source["pages"][p].is_number_unsigned() &&
        source["pages"][p].get<size_t>() > 0) {
      pj.page = source["pages"][p].get<size_t>() - 1;
    }
    out.done_already += pj.first;
    out.pages.push_back(std::move(pj));
  }
  return out;
}

}  // namespace pipeline
