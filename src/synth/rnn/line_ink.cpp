#include "synth/rnn/line_ink.h"

#include <algorithm>
#include <cmath>

namespace synth::rnn {

double pen_up_seconds(double x_heights) {
  // A short lift between letters takes about a tenth of a second; longer jumps are flown at
  // about 20 x-heights per second (what UNIPEN's sites with pen-up samples show, roughly).
  return 0.1 + std::max(0.0, x_heights) / 20.0;
}

ink::Ink offsets_to_ink(const std::vector<std::array<float, 3>>& offsets, double x_height_mm,
                        const std::string& text, double points_per_second) {
  ink::Ink out;
  out.text = text;
  double x = 0, y = 0, t = 0;
  const double step = points_per_second > 0 ? 1.0 / points_per_second : 0;
  ink::Stroke stroke;
  for (const auto& o : offsets) {
    x += double(o[0]) * x_height_mm;
    y += double(o[1]) * x_height_mm;
    if (step > 0 && !(out.strokes.empty() && stroke.empty()))
      t += stroke.empty() ? pen_up_seconds(std::hypot(o[0], o[1])) : step;
    stroke.push_back({x, y, t});
    if (o[2] > 0.5f) {
      out.strokes.push_back(std::move(stroke));
      stroke.clear();
    }
  }
  if (!stroke.empty()) out.strokes.push_back(std::move(stroke));
  return out;
}

Baseline estimate_baseline(const ink::Ink& ink, double x_height_mm) {
  std::vector<std::array<double, 2>> bottoms;
  for (const ink::Stroke& s : ink.strokes) {
    for (size_t i = 0; i < s.size(); ++i) {
      const bool below_prev = i == 0 || s[i].y >= s[i - 1].y;
      const bool below_next = i + 1 == s.size() || s[i].y >= s[i + 1].y;
      if (below_prev && below_next && s.size() > 1) bottoms.push_back({s[i].x, s[i].y});
    }
  }
  Baseline line;
  if (bottoms.empty()) return line;
  std::vector<double> ys;
  for (const auto& b : bottoms) ys.push_back(b[1]);
  std::nth_element(ys.begin(), ys.begin() + std::ptrdiff_t(ys.size() / 2), ys.end());
  const double median = ys[ys.size() / 2];
  // Bottoms near the median are on the baseline; descenders and dots are not.
  double n = 0, sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (const auto& b : bottoms) {
    if (std::fabs(b[1] - median) > 0.35 * x_height_mm) continue;
    n += 1;
    sx += b[0];
    sy += b[1];
    sxx += b[0] * b[0];
    sxy += b[0] * b[1];
  }
  if (n < 1) return {median, 0};
  const double var = sxx / n - (sx / n) * (sx / n);
  if (n >= 4 && var > 1e-9) line.slope = std::clamp((sxy / n - sx / n * sy / n) / var, -0.1, 0.1);
  line.offset = sy / n - line.slope * sx / n;
  return line;
}

void place_on_baseline(ink::Ink& ink, double x_height_mm) {
  const ink::Box box = ink::bounds(ink);
  if (box.empty) return;
  const Baseline line = estimate_baseline(ink, x_height_mm);
  for (ink::Stroke& s : ink.strokes)
    for (ink::Point& p : s) {
      p.y -= line.offset + line.slope * p.x;
      p.x -= box.min_x;
    }
}

}  // namespace synth::rnn
