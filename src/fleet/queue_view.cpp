#include "fleet/queue_view.h"

#include <cstdio>

namespace fleet {
namespace {

std::string progress_of(const Job& j) {
  if (j.moves_total == 0) return "-";
  return std::to_string(j.moves_done) + "/" + std::to_string(j.moves_total) + " (" +
         std::to_string(j.moves_done * 100 / j.moves_total) + " %)";
}

std::string or_dash(const std::string& s) {
  return s.empty() ? "-" : s;
}

std::string row(const std::vector<std::string>& cells, const std::vector<size_t>& widths) {
  std::string out;
  for (size_t i = 0; i < cells.size(); ++i) {
    out += cells[i];
    if (i + 1 < cells.size()) out += std::string(widths[i] - cells[i].size() + 2, ' ');
  }
  while (!out.empty() && out.back() == ' ') out.pop_back();
  return out + "\n";
}

std::string table(const std::vector<std::vector<std::string>>& rows) {
  std::vector<size_t> widths(rows.at(0).size(), 0);
  for (const auto& r : rows)
    for (size_t i = 0; i < r.size(); ++i) widths[i] = std::max(widths[i], r[i].size());
  std::string out;
  for (const auto& r : rows) out += row(r, widths);
  return out;
}

}  // namespace

std::string time_ago(int64_t then_ms, int64_t now_ms) {
  const int64_t s = (now_ms - then_ms) / 1000;
  if (s < 0) return "just now";
  if (s < 120) return std::to_string(s) + " s ago";
  if (s < 7200) return std::to_string(s / 60) + " min ago";
  if (s < 172800) return std::to_string(s / 3600) + " h ago";
  return std::to_string(s / 86400) + " d ago";
}

std::string format_table(const std::vector<Job>& jobs, const std::vector<Machine>& machines,
                         int64_t now_ms) {
  std::string out;
  if (jobs.empty()) {
    out += "no jobs\n";
  } else {
    std::vector<std::vector<std::string>> rows = {
        {"JOB", "STATE", "MACHINE", "PROGRESS", "TITLE", "NOTE"}};
    for (const Job& j : jobs)
      rows.push_back({std::to_string(j.id), to_string(j.state), or_dash(j.machine), progress_of(j),
                      j.title, j.error});
    out += table(rows);
  }
  out += "\n";
  if (machines.empty()) {
    out += "no machines\n";
  } else {
    std::vector<std::vector<std::string>> rows = {{"MACHINE", "STATE", "HEARTBEAT", "JOB"}};
    for (const Machine& m : machines)
      rows.push_back({m.name, to_string(m.state), time_ago(m.last_heartbeat_ms, now_ms),
                      m.current_job ? std::to_string(*m.current_job) : "-"});
    out += table(rows);
  }
  return out;
}

nlohmann::json to_json(const std::vector<Job>& jobs, const std::vector<Machine>& machines,
                       int64_t now_ms) {
  nlohmann::json out = {
      {"now_ms", now_ms}, {"jobs", nlohmann::json::array()}, {"machines", nlohmann::json::array()}};
  for (const Job& j : jobs)
    out["jobs"].push_back(
        {{"id", j.id},
         {"batch", j.batch},
         {"title", j.title},
         {"seed", j.seed},
         {"state", to_string(j.state)},
         {"machine", j.machine.empty() ? nlohmann::json() : nlohmann::json(j.machine)},
         {"moves_done", j.moves_done},
         {"moves_total", j.moves_total},
         {"has_resume_point", !j.resume_point.empty()},
         {"error", j.error},
         {"created_ms", j.created_ms},
         {"updated_ms", j.updated_ms}});
  for (const Machine& m : machines)
    out["machines"].push_back(
        {{"name", m.name},
         {"state", to_string(m.state)},
         {"last_heartbeat_ms", m.last_heartbeat_ms},
         {"heartbeat_age_s", (now_ms - m.last_heartbeat_ms) / 1000},
         {"current_job", m.current_job ? nlohmann::json(*m.current_job) : nlohmann::json()}});
  return out;
}

}  // namespace fleet
