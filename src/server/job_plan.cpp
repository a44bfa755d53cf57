#include "job_plan.h"

#include "api_error.h"
#include "http_json.h"
#include "pipeline/pages.h"
#include "synth/engine.h"

namespace server {

using nlohmann::json;

namespace {

bool blank(const std::string& text) {
  return text.find_first_not_of(" \t\r\n") == std::string::npos;
}

}  // namespace

WritePlan plan_write(const json& body, const machine::Profile& p, const EngineByName& engine_named,
                     DrawingLibrary& drawings, size_t max_text_chars,
                     const synth::CancelToken* cancel) {
  const std::string text = text_field(body, "text", "");
  if (utf8_length(text) > max_text_chars) {
    throw ApiError(413, "the text has " + std::to_string(utf8_length(text)) +
                            " characters; the server writes at most " +
                            std::to_string(max_text_chars) + " at a time");
  }
  synth::Engine* engine = nullptr;
  try {
    engine = &engine_named(text_field(body, "engine", synth::default_engine_name()));
  } catch (const std::exception& e) {
    throw ApiError(400, e.what());
  }
  synth::Options so;
  so.x_height_mm = number(body, "size", 2.5, 0.5, 50);
  so.bias = number(body, "bias", synth::kDefaultBias, 0, 10);
  so.seed = static_cast<uint64_t>(number(body, "seed", 1, 0, 4e9));
  so.style = text_field(body, "style", "");
  so.cancel = cancel;
  pipeline::PageOptions po;
  po.page = text_field(body, "page", "A5");
  po.margin_mm = number(body, "margin", 12, 0, 200);
  po.line_spacing_mm = number(body, "line_spacing", 0, 0, 200);
  po.align = text_field(body, "align", "left");
  // Simplified to the machine's resolution and its strokes ordered within each line, as
  // `penscript write` does (machine/shaping.h): the preview shows what is drawn.
  po.shaping = flag(body, "shaping", true);
  pipeline::PageFormat format;
  try {
    format = pipeline::page_format(po, p);  // an unknown page or alignment
  } catch (const std::exception& e) {
    throw ApiError(400, e.what());
  }
  WritePlan plan;
  plan.width_mm = format.size.width_mm;
  plan.height_mm = format.size.height_mm;
  const json placements = body.value("drawings", json());
  const bool has_drawings = placements.is_array() && !placements.empty();
  std::vector<ink::Ink> text_pages;
  // A page of drawings alone needs no text; otherwise the text must be there to write.
  if (!(has_drawings && blank(text))) {
    pipeline::TextPages written;
    try {
      written = pipeline::write_text_pages(text, *engine, so, po, p);
    } catch (const synth::Cancelled&) {
      throw;  // not a fault of the request: the caller answers it
    } catch (const std::exception& e) {
      throw ApiError(400, e.what());  // empty text, characters the engine cannot write
    }
    plan.lines = written.lines;
    if (written.shrunk_lines) plan.warnings.push_back("some lines were shrunk to fit the width");
    text_pages = std::move(written.pages);
  }
  for (const ink::Ink& page : text_pages) plan.text_boxes.push_back(ink::bounds(page));
  plan.drawings =
      place_drawings(std::move(text_pages), plan.width_mm, plan.height_mm, placements, drawings);
  for (const std::string& n : plan.drawings.notes) plan.warnings.push_back(n);
  for (const std::string& n : plan.drawings.off_page) plan.warnings.push_back(n);
  try {
    plan.pages = pipeline::plan_jobs(std::move(plan.drawings.pages), p);
  } catch (const pipeline::PageBoundsError& e) {
    throw ApiError(400, std::string(e.what()) +
                            (has_drawings ? " (move or shrink the drawing, or choose a smaller "
                                            "page or margin)"
                                          : " (choose a smaller page or margin)"));
  }
  plan.drawings.pages.clear();
  return plan;
}

json request_record(const json& body) {
  static const char* const kFields[] = {"text",  "engine",  "style",       "bias",
                                        "size",  "page",    "margin",      "seed",
                                        "align", "shaping", "line_spacing"};
  static const char* const kPlacement[] = {"id", "at", "scale", "fit", "rotate", "page", "order"};
  json kept = json::object();
  for (const char* key : kFields) {
    if (body.contains(key) && !body[key].is_null()) kept[key] = body[key];
  }
  if (body.contains("drawings") && body["drawings"].is_array()) {
    json placements = json::array();
    for (const json& d : body["drawings"]) {
      json p = json::object();
      for (const char* key : kPlacement) {
        if (d.is_object() && d.contains(key)) p[key] = d[key];
      }
      placements.push_back(std::move(p));
    }
    kept["drawings"] = std::move(placements);
  }
  return kept;
}

}  // namespace server
