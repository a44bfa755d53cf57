// The text blocks of a plot page (plot/drawing_page.h) written by the handwriting engines
// (synth::make_engine, each made once): the block's own lines, one baseline under the other, as
// written (no wrapping); blank lines keep their place.
#pragma once
#include <map>
#include <memory>
#include <string>

#include "plot/drawing_page.h"
#include "synth/engine.h"

namespace pipeline {

class EngineTextWriter : public plot::TextWriter {
 public:
  ink::Ink write(const plot::TextBlock& block) override;

 private:
  std::map<std::string, std::unique_ptr<synth::Engine>> engines_;
};

}  // namespace pipeline
