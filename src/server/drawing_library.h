// The drawings uploaded through the web UI (SVG or G-code): read with src/plot's readers when they
// arrive, so a file that cannot be read is refused with its line and nothing is stored; kept in the
// store (they survive a restart) and, once read, in memory for the previews that follow.
#pragma once
#include <condition_variable>
#include <cstddef>
#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <nlohmann/json.hpp>
#include <string>

#include "plot/drawing_file.h"

namespace server {

class Store;

struct DrawingLimits {
  size_t max_bytes = 4u << 20;    // one file
  size_t max_points = 1'000'000;  // after flattening its curves
  size_t max_stored = 100;        // drawings kept at once
  size_t max_name_chars = 200;
};

struct StoredDrawing {
  int64_t id = 0;
  std::string name;
  plot::Drawing drawing;  // mm in the drawing's own frame
};

class DrawingLibrary {
 public:
  DrawingLibrary(Store& store, DrawingLimits limits);

  // {"name": "signature.svg", "content": "<svg ...", "kind"?: "svg"|"gcode",
  //  "outline_fills"?: bool, "gcode"?: {"flip_y", "z_down": "below"|"above", "pen_down_z",
  //  "lenient"}} -> the drawing's summary (id, name, kind, size, strokes, notes).
  // Throws ApiError: 413 over a limit, 400 (with the line) when the reader refuses it.
  nlohmann::json upload(const nlohmann::json& request);
  nlohmann::json list();
  nlohmann::json remove(int64_t id);  // 404 when there is no such drawing
  // The drawing, read from the store the first time after a restart. Throws ApiError 404.
  std::shared_ptr<const StoredDrawing> get(int64_t id);

  const DrawingLimits& limits() const { return limits_; }

 private:
  static constexpr size_t kCached = 16;
  // Files read at once: reading holds the whole file's tree and points in memory (up to some
  // hundred MB for a hostile 4 MB SVG), so six uploads in parallel must not multiply that.
  static constexpr size_t kMaxReaders = 2;
  void remember(std::shared_ptr<const StoredDrawing> drawing);
  class ReadSlot;

  Store& store_;
  DrawingLimits limits_;
  std::mutex mu_;
  std::map<int64_t, std::shared_ptr<const StoredDrawing>> cache_;
  std::mutex readers_mu_;
  std::condition_variable readers_free_;
  size_t readers_ = 0;
};

}  // namespace server
