// The queue as `penscript queue list` shows it: a table for people, JSON for scripts.
#pragma once
#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "fleet/queue.h"

namespace fleet {

// "4 s ago", "3 min ago", "2 h ago", "5 d ago"; "just now" for a clock a little ahead.
std::string time_ago(int64_t then_ms, int64_t now_ms);

std::string format_table(const std::vector<Job>& jobs, const std::vector<Machine>& machines,
                         int64_t now_ms);
// Every field but the documents themselves (they can be long; `job()` has them).
nlohmann::json to_json(const std::vector<Job>& jobs, const std::vector<Machine>& machines,
                       int64_t now_ms);

}  // namespace fleet
