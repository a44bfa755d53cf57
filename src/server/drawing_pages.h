// The Write page's pages with uploaded drawings placed on them. Each page's handwriting (laid out
// by src/text: wrapped, aligned, paged) and the drawings the request puts on that page go through
// plot::compose, the composition `penscript plot --page` uses: drawings placed (position, scale or
// fit box, rotation), their strokes ordered for less pen-up travel from where the handwriting ends.
#pragma once
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "ink/ink.h"

namespace server {

class DrawingLibrary;

struct DrawingPages {
  std::vector<ink::Ink> pages;        // page mm, handwriting then drawings
  std::vector<std::string> notes;     // what the readers left out (fills, text), per drawing
  std::vector<std::string> off_page;  // a line for each drawing that reaches outside its page
  nlohmann::json drawings = nlohmann::json::array();  // where each one went, for the UI
  double pen_up_before_mm = 0, pen_up_after_mm = 0;   // the drawings' travel, before/after order
};

constexpr size_t kMaxPlacedDrawings = 50;

// `placements` is the request's "drawings": [{"id": 3, "at": [x, y], "scale": 1 | "fit": [w, h],
// "rotate": degrees, "page": 1, "order": "greedy"|"2opt"|"none"}], `at` the top-left corner of the
// placed drawing's box in page mm, `page` counted from 1. Throws ApiError 400 naming the field
// ("drawings[1].at: ..."), 404 for a drawing that is not stored.
DrawingPages place_drawings(std::vector<ink::Ink> text_pages, double page_width_mm,
                            double page_height_mm, const nlohmann::json& placements,
                            DrawingLibrary& library);

}  // namespace server
