// UNIPEN segment files on any bytes: a File or synth::corpus::CorpusError; every segment of an
// accepted file must then cut and clean without any other exception (includes are looked up in
// a folder that does not exist, so they are refused).
#include "fuzz_input.h"
#include "synth/corpus/unipen.h"
#include "synth/corpus/unipen_lines.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  namespace up = synth::corpus::unipen;
  fuzz::expect_only<synth::corpus::CorpusError>([&] {
    up::File file = up::parse(fuzz::as_string(data, size), "fuzz.dat", "/nonexistent-unipen");
    for (const up::Segment& s : file.segments)
      for (up::Numbering n : {up::Numbering::AllBlocks, up::Numbering::PenDownOnly}) {
        try {
          auto strokes = up::segment_strokes(file, s, n);
          up::vote_y_down(strokes);
          up::clean_line(strokes, s.text, s.quality, false, {});
        } catch (const synth::corpus::CorpusError&) {
        }
      }
  });
  return 0;
}
