#include "fleet/merge_jobs.h"

#include <optional>

#include "machine/transform.h"
#include "text/page_format.h"

namespace fleet {
namespace {

// Each letter as the machine would take it: turned onto the bed if need be, then every point
// checked against the travel.
void check_on_machine(const CheckedMerge& merged, const machine::Profile& profile, double bed_w,
                      double bed_h) {
  const machine::Transform transform(profile);
  std::vector<std::string> problems;
  for (size_t i = 0; i < merged.letters.size(); ++i) {
    const merge::Letter& letter = merged.letters[i];
    const text::BedPlacement p = text::fit_on_bed(letter.format, bed_w, bed_h);
    try {
      transform.build_job(text::onto_bed(letter.ink, letter.format, p));
    } catch (const machine::BoundsError& e) {
      problems.push_back(merged.documents[i].title + ": " + e.what());
    }
  }
  if (!problems.empty()) throw merge::MergeError(problems, problems.size());
}

merge::Template parse_template(const std::string& text, const std::string& name) {
  try {
    return merge::parse_template(text, name);
  } catch (const merge::TemplateError& e) {
    throw merge::MergeError(e.problems, e.problems.size());
  }
}

}  // namespace

CheckedMerge check_merge(const merge::CsvTable& data, const merge::Template& body,
                         const merge::Template* return_address, merge::MergeOptions options,
                         synth::Engine& engine, const machine::Profile& profile) {
  options.engine = engine.name();
  CheckedMerge merged;
  merged.documents = merge::make_documents(data, body, return_address, options, engine);
  const double bed_w = profile.axes[0].travel_mm - profile.page_offset_x_mm;
  const double bed_h = profile.axes[1].travel_mm - profile.page_offset_y_mm;
  merged.letters = merge::write_letters(merged.documents, engine, bed_w, bed_h);
  check_on_machine(merged, profile, bed_w, bed_h);
  return merged;
}

std::vector<NewJob> jobs_from_merged(const std::vector<merge::Document>& documents) {
  std::vector<NewJob> jobs;
  jobs.reserve(documents.size());
  for (const merge::Document& d : documents) {
    NewJob job;
    job.title = d.title;
    job.document = merge::to_json(d).dump();
    // Below 2^53 (merge::letter_seed), so it fits the queue's signed seed exactly.
    job.seed = static_cast<int64_t>(d.options.seed);
    jobs.push_back(std::move(job));
  }
  return jobs;
}

std::vector<NewJob> merge_jobs(const MergeTexts& texts, const merge::MergeOptions& options,
                               synth::Engine& engine, const machine::Profile& profile,
                               const merge::CsvLimits& limits) {
  const merge::Template body = parse_template(texts.template_text, texts.template_name);
  std::optional<merge::Template> back;
  if (!texts.return_address_text.empty())
    back = parse_template(texts.return_address_text, texts.return_address_name);
  merge::CsvTable data;
  try {
    data = merge::parse_csv(texts.csv_text, texts.csv_name, limits);
  } catch (const merge::CsvError& e) {
    throw merge::MergeError({e.what()}, 1);
  }
  const CheckedMerge merged =
      check_merge(data, body, back ? &*back : nullptr, options, engine, profile);
  return jobs_from_merged(merged.documents);
}

}  // namespace fleet
