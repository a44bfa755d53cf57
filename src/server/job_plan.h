// A write request of the Write page planned into jobs: its text through the pipeline
// (pipeline/pages.h: laid out, shaped), the drawings it places (drawing_pages.h), and each page
// built into steps with its machine time (pipeline/page_job.h). What the preview shows and the
// Write sends.
#pragma once
#include <cstddef>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "drawing_pages.h"
#include "ink/ink.h"
#include "machine/profile.h"
#include "pipeline/page_job.h"
#include "synth/engine.h"

namespace server {

class DrawingLibrary;

struct WritePlan {
  std::vector<pipeline::PageJob> pages;
  size_t lines = 0;
  double width_mm = 0, height_mm = 0;
  std::vector<std::string> warnings;
  DrawingPages drawings;  // the placed drawings' boxes and notes (its pages are moved out)
  std::vector<ink::Box> text_boxes;  // the handwriting's extent on each page
};

// The engine of a name, made once (Session keeps them); throws for a name not known.
using EngineByName = std::function<synth::Engine&(const std::string& name)>;

// Throws ApiError: 413 for a text over `max_text_chars`, 400 for a field it refuses, text the
// engine cannot write or a page outside the machine's travel; synth::Cancelled when `cancel`
// (may be null) stops the handwriting before it is written (a superseded preview).
WritePlan plan_write(const nlohmann::json& body, const machine::Profile& profile,
                     const EngineByName& engine_named, DrawingLibrary& drawings,
                     size_t max_text_chars, const synth::CancelToken* cancel = nullptr);

// What of a write request is kept (the store's job and the journal): the fields plan_write()
// reads, after it accepted them, and nothing else a client sent along.
nlohmann::json request_record(const nlohmann::json& body);

}  // namespace server
