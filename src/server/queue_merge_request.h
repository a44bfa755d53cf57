// The Queue page's merge form as the merge library takes it: POST /api/queue/merge's body checked
// field by field (each refusal names its field), within the route's own limits, before any row is
// read.
#pragma once
#include <cstddef>
#include <nlohmann/json.hpp>
#include <string>

#include "fleet/merge_jobs.h"
#include "merge/csv.h"
#include "merge/merge.h"

namespace server {

struct QueueMergeLimits {
  size_t max_template_chars = 20000;  // as a Write page text
  // A web merge is written by the server's own engine before it is added, so it is kept smaller
  // than a command-line merge (merge::CsvLimits): a few thousand letters are well under this.
  size_t max_csv_bytes = 512u << 10;
  size_t max_rows = 2000;
};

struct QueueMergeRequest {
  fleet::MergeTexts texts;
  merge::MergeOptions options;  // format, base seed and the engine's options
  std::string engine;           // a name synth::engine_names() lists
  merge::CsvLimits csv_limits;
};

// {template, csv, return_address?, format?, engine?, style?, size?, bias?, temperature?, seed?}.
// Throws ApiError: 400 for a missing or wrong field, 413 for a template or CSV over the limits.
QueueMergeRequest parse_queue_merge(const nlohmann::json& body, const QueueMergeLimits& limits);

}  // namespace server
