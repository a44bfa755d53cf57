// svg::read_svg on any bytes: a reading or svg::SvgError. The first byte turns outline_fills on
// or off; the point limit is lowered so huge geometry is refused quickly.
#include "fuzz_input.h"
#include "svg/svg_reader.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size == 0) return 0;
  svg::SvgReadOptions opt;
  opt.outline_fills = data[0] & 1;
  opt.max_points = 200'000;
  fuzz::expect_only<svg::SvgError>(
      [&] { svg::read_svg(fuzz::as_string(data + 1, size - 1), opt); });
  return 0;
}
