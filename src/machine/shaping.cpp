#include "shaping.h"

#include <algorithm>

namespace machine {

ShapeOptions shape_options(const Profile& profile) {
  ShapeOptions o;
  const double step_mm =
      1.0 / std::min(profile.axes[0].steps_per_mm(), profile.axes[1].steps_per_mm());
  o.simplify_options.tolerance_mm = 0.5 * step_mm;
  o.simplify_options.min_segment_mm = 2.0 * step_mm;
  return o;
}

ink::Ink shape_page(const ink::Ink& page, const ShapeOptions& options, double line_pitch_mm,
                    std::vector<int> groups) {
  ink::Ink out = page;
  if (options.simplify) out = ink::simplify(out, options.simplify_options);
  if (options.order) {
    if (groups.size() != out.strokes.size()) groups = ink::line_groups(out, line_pitch_mm);
    ink::OrderOptions o;
    o.allow_reverse = options.allow_reverse;
    out = ink::order_strokes(out, groups, o);
  }
  return out;
}

}  // namespace machine
