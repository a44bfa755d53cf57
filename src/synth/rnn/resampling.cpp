#include "synth/rnn/resampling.h"

#include "ink/resample.h"
#include "synth/corpus/corpus.h"

namespace synth::rnn {
namespace {

// The median step of the pen between samples in UNIPEN's kept lines at 40 points per second
// (docs/corpus.md), for ink without time stamps given to a network trained in time.
constexpr double kUntimedSpacing = 0.21;

}  // namespace

Resampling model_resampling(const ModelFile& model) {
  Resampling r;
  const nlohmann::json& h = model.header;
  if (h.contains("points_per_second") && h["points_per_second"].is_number()) {
    const double pps = h["points_per_second"].get<double>();
    if (pps > 0 && pps <= 1000) {
      r.points_per_second = pps;
      r.spacing = 0;
      return r;
    }
  }
  if (h.contains("training") && h["training"].is_object() && h["training"].contains("corpus") &&
      h["training"]["corpus"].is_object()) {
    const nlohmann::json& c = h["training"]["corpus"];
    if (c.contains("spacing_x_heights") && c["spacing_x_heights"].is_number()) {
      const double s = c["spacing_x_heights"].get<double>();
      if (s > 0 && s < 10) r.spacing = s;
    }
  }
  return r;
}

NetworkPoints network_points(const ink::Ink& ink, const Resampling& r) {
  NetworkPoints out;
  if (r.points_per_second > 0 && ink::has_time(ink)) {
    ink::Ink timed = ink;
    for (ink::Stroke& s : timed.strokes) s = ink::resample_in_time(s, r.points_per_second);
    out.points = corpus::record_from_ink(timed).points;
    out.spacing = 0;
  } else {
    out.points = corpus::record_from_ink(ink).points;
    out.spacing = r.points_per_second > 0 ? kUntimedSpacing : r.spacing;
  }
  return out;
}

}  // namespace synth::rnn
