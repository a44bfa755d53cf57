#include "drawing_library.h"

#include <chrono>
#include <cmath>

#include "api_error.h"
#include "ink/ink.h"
#include "store.h"

namespace server {

using nlohmann::json;

namespace {

[[noreturn]] void refuse(const std::string& where, const std::string& what) {
  throw ApiError(400, "'" + where + "' " + what);
}

bool flag(const json& j, const char* key, const std::string& where) {
  if (!j.contains(key)) return false;
  if (!j[key].is_boolean()) refuse(where + key, "must be true or false");
  return j[key].get<bool>();
}

// The reading options as the request gives them, checked, in the form they are stored in.
json checked_options(const json& request) {
  json out = {{"outline_fills", flag(request, "outline_fills", "")}};
  if (!request.contains("gcode") || request["gcode"].is_null()) return out;
  const json& g = request["gcode"];
  if (!g.is_object()) refuse("gcode", "must be an object");
  json go = json::object();
  for (auto it = g.begin(); it != g.end(); ++it) {
    const std::string& k = it.key();
    if (k == "flip_y" || k == "lenient") {
      go[k] = flag(g, k.c_str(), "gcode.");
    } else if (k == "z_down") {
      if (!it->is_string() || (*it != "below" && *it != "above"))
        refuse("gcode.z_down", "must be \"below\" or \"above\"");
      go[k] = *it;
    } else if (k == "pen_down_z") {
      if (!it->is_number() || !std::isfinite(it->get<double>()) ||
          std::abs(it->get<double>()) > 1e4)
        refuse("gcode.pen_down_z", "must be a number of mm");
      go[k] = *it;
    } else {
      refuse("gcode." + k, "is not an option (flip_y, z_down, pen_down_z, lenient)");
    }
  }
  out["gcode"] = go;
  return out;
}

plot::DrawingOptions reading_options(const json& stored, const DrawingLimits& limits) {
  plot::DrawingOptions o;
  o.svg.outline_fills = stored.value("outline_fills", false);
  o.svg.max_bytes = o.gcode.max_bytes = limits.max_bytes;
  o.svg.max_points = o.gcode.max_points = limits.max_points;
  const json g = stored.value("gcode", json::object());
  o.gcode.flip_y = g.value("flip_y", false);
  o.gcode.lenient = g.value("lenient", false);
  o.gcode.pen_down_z = g.value("pen_down_z", 0.0);
  o.gcode.z_rule = g.value("z_down", "below") == "above"
                       ? plot::GcodeOptions::ZRule::kDownAtOrAbove
                       : plot::GcodeOptions::ZRule::kDownAtOrBelow;
  return o;
}

// The CLI's readers suggest its own flag; on the web the same switch is the upload's option.
std::string web_wording(std::string message) {
  const std::string flag_text = "--lenient skips unknown codes";
  const size_t at = message.find(flag_text);
  if (at != std::string::npos) {
    message.replace(at, flag_text.size(), "\"skip unknown G-code\" leaves them out");
  }
  return message;
}

plot::Drawing read_or_refuse(const std::string& name, const std::string& content,
                             plot::Drawing::Kind kind, const plot::DrawingOptions& options) {
  try {
    return plot::read_drawing(content, kind, options);
  } catch (const svg::SvgError& e) {
    throw ApiError(400, name + ": " + e.what(), e.line);
  } catch (const plot::GcodeError& e) {
    throw ApiError(400, name + ": " + web_wording(e.what()), e.line);
  }
}

std::string base_name(const std::string& name) {
  const size_t slash = name.find_last_of("/\\");
  return slash == std::string::npos ? name : name.substr(slash + 1);
}

json summary(const plot::Drawing& d) {
  const ink::Box b = ink::bounds(d.ink);
  return {{"width_mm", b.width()},
          {"height_mm", b.height()},
          {"document_width_mm", d.width_mm},
          {"document_height_mm", d.height_mm},
          {"strokes", d.ink.strokes.size()},
          {"points", ink::point_count(d.ink)},
          {"pen_down_mm", ink::pen_down_length(d.ink)},
          {"notes", d.notes}};
}

json listed(const DrawingRecord& r) {
  json out = json::parse(r.summary_json, nullptr, false);
  if (!out.is_object()) out = json::object();
  out["id"] = r.id;
  out["name"] = r.name;
  out["kind"] = r.kind;
  out["created"] = r.created;
  return out;
}

}  // namespace

// One of the kMaxReaders places to read a file in; waits a few seconds for one, then refuses.
class DrawingLibrary::ReadSlot {
 public:
  explicit ReadSlot(DrawingLibrary& library) : library_(library) {
    std::unique_lock<std::mutex> lock(library_.readers_mu_);
    if (!library_.readers_free_.wait_for(lock, std::chrono::seconds(5),
                                         [&] { return library_.readers_ < kMaxReaders; })) {
      throw ApiError(503, "other drawings are being read; try again in a moment");
    }
    ++library_.readers_;
  }
  ~ReadSlot() {
    {
      std::lock_guard<std::mutex> lock(library_.readers_mu_);
      --library_.readers_;
    }
    library_.readers_free_.notify_one();
  }
  ReadSlot(const ReadSlot&) = delete;
  ReadSlot& operator=(const ReadSlot&) = delete;

 private:
  DrawingLibrary& library_;
};

DrawingLibrary::DrawingLibrary(Store& store, DrawingLimits limits)
    : store_(store), limits_(limits) {}

json DrawingLibrary::upload(const json& request) {
  if (!request.contains("name") || !request["name"].is_string())
    refuse("name", "must be the file's name, a string");
  const std::string name = base_name(request["name"].get<std::string>());
  if (name.empty()) refuse("name", "is empty");
  if (name.size() > limits_.max_name_chars) refuse("name", "is too long");
  for (unsigned char c : name) {
    if (c < 0x20) refuse("name", "has control characters");
  }
  if (!request.contains("content") || !request["content"].is_string())
    refuse("content", "must be the file's text (SVG or G-code)");
  const std::string& content = request["content"].get_ref<const std::string&>();
  if (content.size() > limits_.max_bytes) {
    throw ApiError(413, name + " is " + std::to_string(content.size()) +
                            " bytes; the server takes drawings of at most " +
                            std::to_string(limits_.max_bytes) + " bytes");
  }
  if (content.find('\0') != std::string::npos)
    throw ApiError(400, name + " is not a text file (it has NUL bytes): send SVG or G-code");
  plot::Drawing::Kind kind = plot::drawing_kind(name, content);
  if (request.contains("kind") && !request["kind"].is_null()) {
    if (request["kind"] == "svg") {
      kind = plot::Drawing::Kind::kSvg;
    } else if (request["kind"] == "gcode") {
      kind = plot::Drawing::Kind::kGcode;
    } else {
      refuse("kind", "must be \"svg\" or \"gcode\"");
    }
  }
  const json options = checked_options(request);
  plot::Drawing drawing;
  {
    ReadSlot slot(*this);
    drawing = read_or_refuse(name, content, kind, reading_options(options, limits_));
  }
  if (drawing.ink.strokes.empty()) {
    std::string why;
    for (const std::string& n : drawing.notes) why += (why.empty() ? " (" : "; ") + n;
    throw ApiError(400, name + ": nothing to draw" + (why.empty() ? "" : why + ")"));
  }
  DrawingRecord record;
  record.name = name;
  record.kind = kind == plot::Drawing::Kind::kSvg ? "svg" : "gcode";
  record.options_json = options.dump();
  record.summary_json = summary(drawing).dump();
  record.content = content;
  std::lock_guard<std::mutex> lock(mu_);
  if (store_.drawings().size() >= limits_.max_stored) {
    throw ApiError(409, "the server keeps at most " + std::to_string(limits_.max_stored) +
                            " drawings; delete one first");
  }
  record.id = store_.add_drawing(record);
  auto stored = std::make_shared<StoredDrawing>();
  stored->id = record.id;
  stored->name = name;
  stored->drawing = std::move(drawing);
  remember(std::move(stored));
  auto saved = store_.drawing(record.id);
  return listed(saved ? *saved : record);
}

void DrawingLibrary::remember(std::shared_ptr<const StoredDrawing> drawing) {  // mu_ held
  // A few drawings are in use at a time; the rest are read again from the store when asked for.
  while (cache_.size() >= kCached) cache_.erase(cache_.begin());
  cache_[drawing->id] = std::move(drawing);
}

json DrawingLibrary::list() {
  json out = json::array();
  for (const DrawingRecord& r : store_.drawings()) out.push_back(listed(r));
  return {{"drawings", out}};
}

json DrawingLibrary::remove(int64_t id) {
  std::lock_guard<std::mutex> lock(mu_);
  if (!store_.delete_drawing(id)) throw ApiError(404, "no drawing " + std::to_string(id));
  cache_.erase(id);
  return {{"deleted", id}};
}

std::shared_ptr<const StoredDrawing> DrawingLibrary::get(int64_t id) {
  std::lock_guard<std::mutex> lock(mu_);
  auto it = cache_.find(id);
  if (it != cache_.end()) return it->second;
  const auto record = store_.drawing(id);
  if (!record) throw ApiError(404, "no drawing " + std::to_string(id) + " (deleted?)");
  json options = json::parse(record->options_json, nullptr, false);
  if (!options.is_object()) options = json::object();
  auto stored = std::make_shared<StoredDrawing>();
  stored->id = id;
  stored->name = record->name;
  stored->drawing = read_or_refuse(
      record->name, record->content,
      record->kind == "gcode" ? plot::Drawing::Kind::kGcode : plot::Drawing::Kind::kSvg,
      reading_options(options, limits_));
  remember(stored);
  return stored;
}

}  // namespace server
