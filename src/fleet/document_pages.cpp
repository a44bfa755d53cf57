#include "fleet/document_pages.h"

#include <memory>
#include <nlohmann/json.hpp>

#include "machine/shaping.h"
#include "merge/document.h"
#include "merge/letter.h"
#include "pipeline/pages.h"
#include "synth/engine.h"
#include "text/layout.h"
#include "text/page_format.h"

namespace fleet {
namespace {

std::string text_member(const nlohmann::json& j) {
  const auto it = j.find("text");
  if (it == j.end() || !it->is_string() || it->get<std::string>().empty()) {
    throw DocumentPagesError("the document has no \"text\" to write");
  }
  return it->get<std::string>();
}

// A merged letter: its format's zones, turned onto the bed when only that fits.
DocumentPages letter_pages(const nlohmann::json& j, int64_t seed, const machine::Profile& profile) {
  merge::Document doc;
  try {
    doc = merge::document_from_json(j);
  } catch (const merge::DocumentError& e) {
    throw DocumentPagesError(std::string("a bad letter: ") + e.what());
  }
  doc.options.seed = static_cast<uint64_t>(seed);
  std::unique_ptr<synth::Engine> engine = synth::make_engine(doc.engine);
  const merge::Letter letter = merge::write_letter(doc, *engine);
  const double bed_w = profile.axes[0].travel_mm - profile.page_offset_x_mm;
  const double bed_h = profile.axes[1].travel_mm - profile.page_offset_y_mm;
  const text::BedPlacement placement = text::fit_on_bed(letter.format, bed_w, bed_h);
  const bool turned = placement == text::BedPlacement::kRotated;

  DocumentPages out;
  out.size = {letter.format.name, turned ? letter.format.height_mm : letter.format.width_mm,
              turned ? letter.format.width_mm : letter.format.height_mm};
  out.source.text = doc.text;
  out.source.engine = engine->name();
  out.source.synth = doc.options;
  out.source.page.page = letter.format.name;
  const double pitch = text::line_pitch_mm(text::zone_page(letter.format, letter.format.text),
                                           doc.options.x_height_mm);
  out.pages.push_back(machine::shape_page(text::onto_bed(letter.ink, letter.format, placement),
                                          machine::shape_options(profile), pitch));
  return out;
}

// A plain text: written as `penscript write` writes it, on its default page and engine.
DocumentPages text_pages(const nlohmann::json& j, int64_t seed, const machine::Profile& profile) {
  DocumentPages out;
  out.source.text = text_member(j);
  out.source.engine = j.value("engine", synth::default_engine_name());
  out.source.synth.seed = static_cast<uint64_t>(seed);
  std::unique_ptr<synth::Engine> engine = synth::make_engine(out.source.engine);
  out.source.engine = engine->name();
  pipeline::TextPages pages = pipeline::write_text_pages(out.source.text, *engine, out.source.synth,
                                                         out.source.page, profile);
  out.size = pages.format.size;
  out.pages = std::move(pages.pages);
  return out;
}

}  // namespace

DocumentPages document_pages(const std::string& document_json, int64_t seed,
                             const machine::Profile& profile) {
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(document_json);
  } catch (const nlohmann::json::exception& e) {
    throw DocumentPagesError(std::string("the document is not JSON: ") + e.what());
  }
  if (!j.is_object()) throw DocumentPagesError("the document is not a JSON object");
  try {
    return j.contains("format") ? letter_pages(j, seed, profile) : text_pages(j, seed, profile);
  } catch (const DocumentPagesError&) {
    throw;
  } catch (const std::exception& e) {  // an unknown character, a letter too long, an unknown engine
    throw DocumentPagesError(e.what());
  }
}

}  // namespace fleet
