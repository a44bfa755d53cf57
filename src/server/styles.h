// The Styles page's server side: a named style's handwriting samples (capture, list, delete,
// import, export) and priming the network from one of them. The routes are registered by
// add_style_routes(); docs/web.md lists them.
#pragma once
#include <httplib.h>

#include <functional>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

namespace server {

class Store;
class EventHub;

class Styles {
 public:
  // `adapted`: whether a style has a post-trained style file (AdaptJob::adapted), which list()
  // reports so the Write page can offer it; empty: none has.
  Styles(Store& store, EventHub& hub, std::function<bool(const std::string&)> adapted = {});
  ~Styles();
  Styles(const Styles&) = delete;
  Styles& operator=(const Styles&) = delete;

  nlohmann::json list();  // every style, its lines' ids and texts, whether it is adapted
  nlohmann::json samples(const std::string& style);   // the lines with their ink
  nlohmann::json add(const nlohmann::json& request);  // {style, text, strokes}: checked, stored
  nlohmann::json remove(int64_t id);
  nlohmann::json import_file(const nlohmann::json& request);  // {style, name, content, text?}
  std::string export_style(const std::string& style);         // export_samples() of the style
  std::string sample_ink(int64_t id);                         // one line's ink JSON

  // A write or preview request whose style is "sample:<id>" (the network primed from that stored
  // line), with the style replaced by the file the engine reads; any other request unchanged.
  nlohmann::json resolve_style(const nlohmann::json& request);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

void add_style_routes(httplib::Server& http, Styles& styles);

}  // namespace server
