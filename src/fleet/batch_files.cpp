#include "fleet/batch_files.h"

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <random>
#include <sstream>

namespace fleet {
namespace {

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw QueueError("queue: cannot read " + path);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

int64_t fresh_seed() {
  std::random_device rd;
  return static_cast<int64_t>(rd() & 0x7fffffffu);
}

int64_t seed_of(const nlohmann::json& doc) {
  const auto it = doc.find("seed");
  if (it != doc.end() && it->is_number_integer()) return it->get<int64_t>();
  return fresh_seed();
}

}  // namespace

NewJob job_from_text(const std::string& name, const std::string& text) {
  if (text.find_first_not_of(" \t\r\n") == std::string::npos)
    throw QueueError("queue: " + name + " has no text to write");
  NewJob job;
  job.title = std::filesystem::path(name).filename().string();
  try {
    job.document = nlohmann::json{{"text", text}}.dump();
  } catch (const nlohmann::json::exception&) {
    throw QueueError("queue: " + name + " is not UTF-8 text");
  }
  job.seed = fresh_seed();
  return job;
}

std::vector<NewJob> jobs_from_documents(const std::string& name, const std::string& json_text) {
  nlohmann::json all;
  try {
    all = nlohmann::json::parse(json_text);
  } catch (const nlohmann::json::exception& e) {
    throw QueueError("queue: " + name + " is not valid JSON (" + e.what() + ")");
  }
  // `penscript merge --json` writes {"penscript": "documents", "version": 1, "documents": [...]}.
  if (all.is_object() && all.value("penscript", "") == "documents" && all.contains("documents"))
    all = nlohmann::json(all["documents"]);
  if (!all.is_array())
    throw QueueError("queue: " + name +
                     " must hold a JSON array of documents, or a documents file "
                     "({\"penscript\": \"documents\", \"documents\": [...]})");
  std::vector<NewJob> jobs;
  for (size_t i = 0; i < all.size(); ++i) {
    const nlohmann::json& doc = all[i];
    const std::string where = name + " document " + std::to_string(i + 1);
    if (!doc.is_object()) throw QueueError("queue: " + where + " is not a JSON object");
    NewJob job;
    const auto title = doc.find("title");
    job.title = title != doc.end() && title->is_string() ? title->get<std::string>() : where;
    job.document = doc.dump();
    job.seed = seed_of(doc);
    jobs.push_back(std::move(job));
  }
  if (jobs.empty()) throw QueueError("queue: " + name + " holds no documents");
  return jobs;
}

std::vector<NewJob> jobs_from_text_file(const std::string& path) {
  return {job_from_text(path, read_file(path))};
}

std::vector<NewJob> jobs_from_documents_file(const std::string& path) {
  return jobs_from_documents(path, read_file(path));
}

}  // namespace fleet
