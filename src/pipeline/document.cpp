#include "pipeline/document.h"

#include <nlohmann/json.hpp>

namespace pipeline {

std::string journal_source(const std::string& command, const Document& doc,
                           const text::PageSize& size, const std::vector<PageJob>& jobs,
                           size_t of_pages) {
  nlohmann::json source = {{"command", command},
                           {"text", doc.text},
                           {"engine", doc.engine},
                           {"style", doc.synth.style},
                           {"seed", doc.synth.seed},
                           {"bias", doc.synth.bias},
                           {"temperature", doc.synth.temperature},
                           {"size_mm", doc.synth.x_height_mm},
                           {"page", size.name},
                           {"page_mm", {size.width_mm, size.height_mm}},
                           {"margin_mm", doc.page.margin_mm},
                           {"line_spacing_mm", doc.page.line_spacing_mm},
                           {"align", doc.page.align},
                           {"chars_per_line", doc.page.chars_per_line},
                           {"pages", nlohmann::json::array()},
                           {"of_pages", of_pages}};
  for (const PageJob& pj : jobs) source["pages"].push_back(pj.page + 1);
  return source.dump();
}

}  // namespace pipeline
