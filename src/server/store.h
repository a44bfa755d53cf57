// What the server keeps across restarts, in one SQLite file: settings (the machine profile the UI
// edited, the page origin), jobs (what was asked, how far it got), handwriting samples, and the
// drawings uploaded for the Write page.
#pragma once
#include <cstdint>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

struct sqlite3;

namespace server {

struct StoreError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct JobRecord {
  int64_t id = 0;
  std::string created;       // UTC, ISO 8601
  std::string request_json;  // the write request as the API received it
  std::string state;  // queued, running, paused, done, stopped, failed, interrupted, discarded
  int64_t moves_total = 0;
  int64_t moves_done = 0;
  std::string message;  // why it stopped or failed
};

struct SampleRecord {
  int64_t id = 0;
  std::string style;
  std::string text;
  std::string ink_json;
  std::string created;
};

struct DrawingRecord {
  int64_t id = 0;
  std::string name;          // the uploaded file's name
  std::string kind;          // "svg" or "gcode"
  std::string options_json;  // how it was read (G-code's Y direction, ...), to read it again
  std::string summary_json;  // size, strokes, notes: for the list without reading it again
  std::string content;       // the file itself (empty in drawings())
  std::string created;
};

class Store {
 public:
  explicit Store(const std::string& path);  // ":memory:" for tests; throws StoreError
  ~Store();
  Store(const Store&) = delete;
  Store& operator=(const Store&) = delete;

  std::optional<std::string> setting(const std::string& key);
  void set_setting(const std::string& key, const std::string& value);

  int64_t add_job(const std::string& request_json, int64_t moves_total);
  void update_job(int64_t id, const std::string& state, int64_t moves_done,
                  const std::string& message = "");
  std::optional<JobRecord> job(int64_t id);
  // Jobs left queued, running or paused by a server that ended mid-job become interrupted (run at
  // start-up, when no job can be running); returns how many.
  int interrupt_unfinished();
  std::vector<JobRecord> recent_jobs(int limit);

  int64_t add_sample(const std::string& style, const std::string& text,
                     const std::string& ink_json);
  // Several lines at once, in one transaction: all of them are stored, or none (throws).
  std::vector<int64_t> add_samples(
      const std::string& style, const std::vector<std::pair<std::string, std::string>>& text_ink);
  std::vector<SampleRecord> samples(const std::string& style);
  std::optional<SampleRecord> sample(int64_t id);
  std::vector<std::string> styles();
  bool delete_sample(int64_t id);

  int64_t add_drawing(const DrawingRecord& drawing);  // id and created are ignored
  std::optional<DrawingRecord> drawing(int64_t id);
  std::vector<DrawingRecord> drawings();  // oldest first, without their content
  bool delete_drawing(int64_t id);

 private:
  void exec(const char* sql);
  sqlite3* db_ = nullptr;
  std::mutex mutex_;
};

}  // namespace server
