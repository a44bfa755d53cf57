#include "styles.h"

#include <unistd.h>

#include <cctype>
#include <filesystem>
#include <fstream>

#include "api_error.h"
#include "event_hub.h"
#include "http_json.h"
#include "ink/ink_json.h"
#include "paths/data_dir.h"
#include "samples.h"
#include "store.h"
#include "synth/engine.h"

namespace server {

using nlohmann::json;
namespace fs = std::filesystem;

namespace {

std::string string_field(const json& body, const char* key, bool required) {
  if (!body.contains(key) || body[key].is_null()) {
    if (required) throw ApiError(400, std::string("'") + key + "' is missing");
    return "";
  }
  if (!body[key].is_string()) throw ApiError(400, std::string("'") + key + "' must be a string");
  return body[key].get<std::string>();
}

std::string style_of(const json& body) {
  const std::string style = string_field(body, "style", true);
  try {
    check_style_name(style);
  } catch (const SampleError& e) {
    throw ApiError(400, e.what());
  }
  return style;
}

ink::Ink stored_ink(const SampleRecord& rec) {
  ink::Ink ink = ink::from_json(rec.ink_json);
  ink.text = rec.text;
  return ink;
}

// A style named over the API, as the engine is to read it. Names only: for the network a name is
// a style file the server has (models/styles/NAME.psstyle, post-trained, or NAME.json, a priming
// line), found here and given to the engine as its path; a path sent by a page would be opened
// (any file the user can read, /dev/zero), and whether it exists would be told in the answer.
// File paths stay a command-line feature (`penscript write --style FILE`).
std::string api_style(const std::string& style, const std::string& engine) {
  if (style.empty() || style == "none") return style;
  if (engine == "font") {
    // Font names, "writer=N", "random", "plain", separated by commas: no path is ever read.
    for (unsigned char c : style) {
      if (!std::isalnum(c) && c != ',' && c != '=' && c != ' ' && c != '-' && c != '_')
        throw ApiError(400, "the font style '" + style.substr(0, 60) +
                                "' may hold only font names, writer=N, random and plain");
    }
    return style;
  }
  try {
    check_style_name(style);
  } catch (const SampleError&) {
    throw ApiError(400,
                   "a style is given by its name over the API (letters, digits, '-' and '_'), "
                   "not as a file; file paths are for the command line");
  }
  const fs::path dir = fs::path(paths::data_dir()) / "models" / "styles";
  for (const char* ext : {".psstyle", ".json"}) {
    const fs::path file = dir / (style + ext);
    std::error_code ec;
    if (fs::is_regular_file(file, ec)) return file.string();
  }
  throw ApiError(400, "unknown style '" + style +
                          "': post-train it on the Styles page, or choose one of the menu");
}

}  // namespace

struct Styles::Impl {
  Store& store;
  EventHub& hub;
  std::function<bool(const std::string&)> adapted;
  fs::path priming_dir;  // files the network is primed from, one per stored line asked for
  Impl(Store& s, EventHub& h, std::function<bool(const std::string&)> a)
      : store(s), hub(h), adapted(std::move(a)) {}
};

Styles::Styles(Store& store, EventHub& hub, std::function<bool(const std::string&)> adapted)
    : impl_(std::make_unique<Impl>(store, hub, std::move(adapted))) {
  impl_->priming_dir =
      fs::temp_directory_path() / ("penscript-priming-" + std::to_string(getpid()));
}

Styles::~Styles() {
  std::error_code ec;
  fs::remove_all(impl_->priming_dir, ec);
}

json Styles::list() {
  json styles = json::array();
  for (const std::string& name : impl_->store.styles()) {
    json lines = json::array();
    for (const SampleRecord& r : impl_->store.samples(name))
      lines.push_back({{"id", r.id}, {"text", r.text}});
    const bool adapted = impl_->adapted && impl_->adapted(name);
    styles.push_back(
        {{"style", name}, {"samples", lines.size()}, {"lines", lines}, {"adapted", adapted}});
  }
  return {{"styles", styles}};
}

json Styles::samples(const std::string& style) {
  json out = json::array();
  for (const SampleRecord& r : impl_->store.samples(style)) {
    json ink = json::parse(r.ink_json, nullptr, false);
    out.push_back({{"id", r.id}, {"text", r.text}, {"created", r.created}, {"ink", ink}});
  }
  return {{"style", style}, {"samples", out}};
}

json Styles::add(const json& body) {
  const std::string style = style_of(body);
  ink::Ink ink;
  try {
    json doc = {{"units", "mm"},
                {"text", string_field(body, "text", true)},
                {"strokes", body.value("strokes", json())}};
    ink = ink::from_json(doc.dump());
    check_sample(ink);
  } catch (const ink::FormatError& e) {
    throw ApiError(400, e.what());
  } catch (const SampleError& e) {
    throw ApiError(422, e.what());
  }
  const int64_t id = impl_->store.add_sample(style, ink.text, ink::to_json(ink));
  impl_->hub.publish("styles", json{{"style", style}, {"added", json::array({id})}}.dump());
  return {{"id", id}, {"style", style}, {"text", ink.text}, {"points", ink::point_count(ink)}};
}

json Styles::remove(int64_t id) {
  if (!impl_->store.delete_sample(id)) throw ApiError(404, "no sample " + std::to_string(id));
  return {{"deleted", id}};
}

json Styles::import_file(const json& body) {
  const std::string style = style_of(body);
  const std::string name = string_field(body, "name", false);
  const std::string file = name.empty() ? "the file" : name;
  std::vector<std::pair<std::string, std::string>> rows;
  try {
    const std::vector<ink::Ink> lines = read_sample_file(file, string_field(body, "content", true),
                                                         string_field(body, "text", false));
    for (size_t i = 0; i < lines.size(); ++i) {
      try {
        check_sample(lines[i]);
      } catch (const SampleError& e) {
        const std::string which = lines.size() > 1 ? " line " + std::to_string(i + 1) : "";
        throw SampleError(file + which + ": " + e.what());
      }
      rows.emplace_back(lines[i].text, ink::to_json(lines[i]));
    }
  } catch (const SampleError& e) {
    throw ApiError(422, e.what());
  }
  // All the file's lines or none: the user fixes the file and imports it again, with no doubles.
  const std::vector<int64_t> ids = impl_->store.add_samples(style, rows);
  impl_->hub.publish("styles", json{{"style", style}, {"added", ids}}.dump());
  return {{"style", style}, {"imported", ids.size()}, {"ids", ids}};
}

std::string Styles::export_style(const std::string& style) {
  std::vector<ink::Ink> lines;
  for (const SampleRecord& r : impl_->store.samples(style)) lines.push_back(stored_ink(r));
  if (lines.empty()) throw ApiError(404, "the style '" + style + "' has no samples");
  return export_samples(style, lines);
}

std::string Styles::sample_ink(int64_t id) {
  auto rec = impl_->store.sample(id);
  if (!rec) throw ApiError(404, "no sample " + std::to_string(id));
  return ink::to_json(stored_ink(*rec));
}

json Styles::resolve_style(const json& request) {
  if (!request.contains("style") || request["style"].is_null()) return request;
  if (!request["style"].is_string()) throw ApiError(400, "'style' must be a string");
  const std::string style = request["style"];
  const std::string engine = request.contains("engine") && request["engine"].is_string()
                                 ? request["engine"].get<std::string>()
                                 : synth::default_engine_name();
  static const std::string prefix = "sample:";
  if (style.rfind(prefix, 0) != 0) {
    json resolved = request;
    resolved["style"] = api_style(style, engine);
    return resolved;
  }
  if (engine != "rnn")
    throw ApiError(
        400, "priming from a stored line needs the network engine (rnn), not '" + engine + "'");
  int64_t id = 0;
  try {
    size_t used = 0;
    id = std::stoll(style.substr(prefix.size()), &used);
    if (used != style.size() - prefix.size()) throw std::invalid_argument("trailing");
  } catch (const std::exception&) {
    throw ApiError(400, "the style '" + style + "' must be sample:<number>");
  }
  const std::string ink = sample_ink(id);
  fs::create_directories(impl_->priming_dir);
  const fs::path file = impl_->priming_dir / ("sample-" + std::to_string(id) + ".json");
  {
    std::ofstream out(file, std::ios::binary);
    out << ink << "\n";
    if (!out) throw ApiError(500, "cannot write " + file.string());
  }
  json resolved = request;
  resolved["style"] = file.string();
  return resolved;
}

void add_style_routes(httplib::Server& http, Styles& styles) {
  http.Get("/api/styles", [&styles](const httplib::Request&, httplib::Response& res) {
    send_json(res, styles.list());
  });
  http.Get("/api/samples", [&styles](const httplib::Request& req, httplib::Response& res) {
    if (!req.has_param("style")) throw ApiError(400, "give ?style=NAME");
    send_json(res, styles.samples(req.get_param_value("style")));
  });
  http.Post("/api/samples", [&styles](const httplib::Request& req, httplib::Response& res) {
    send_json(res, styles.add(parse_body(req)));
  });
  http.Post("/api/samples/import", [&styles](const httplib::Request& req, httplib::Response& res) {
    send_json(res, styles.import_file(parse_body(req)));
  });
  http.Get("/api/samples/export", [&styles](const httplib::Request& req, httplib::Response& res) {
    if (!req.has_param("style")) throw ApiError(400, "give ?style=NAME");
    const std::string style = req.get_param_value("style");
    check_style_name(style);
    res.set_content(styles.export_style(style), "application/json");
    res.set_header("Content-Disposition", "attachment; filename=\"" + style + "-samples.json\"");
  });
  http.Get(R"(/api/samples/(\d{1,18})/ink)",
           [&styles](const httplib::Request& req, httplib::Response& res) {
             const int64_t id = std::stoll(req.matches[1].str());
             res.set_content(styles.sample_ink(id), "application/json");
             res.set_header("Content-Disposition",
                            "attachment; filename=\"sample-" + std::to_string(id) + ".json\"");
           });
  http.Delete(R"(/api/samples/(\d{1,18}))",
              [&styles](const httplib::Request& req, httplib::Response& res) {
                send_json(res, styles.remove(std::stoll(req.matches[1].str())));
              });
}

}  // namespace server
