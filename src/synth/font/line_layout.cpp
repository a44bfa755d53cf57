#include "line_layout.h"

#include <algorithm>
#include <cmath>

#include "font_library.h"
#include "synth/default_bias.h"

namespace synth::font {
namespace {

constexpr double kPi = 3.141592653589793;

// A letter's own small deviation from the writer's norm.
struct LetterVariation {
  double scale_x, scale_y, slant, shift_y, spacing;
  // A smooth warp: two low-frequency waves, so the shape bends rather than jitters.
  double warp_ax, warp_ay, warp_fx, warp_fy, warp_px, warp_py;
};

LetterVariation draw_variation(Rng& r, double v) {
  LetterVariation lv;
  lv.scale_x = 1 + r.bounded_normal(0, 0.035 * v);
  lv.scale_y = 1 + r.bounded_normal(0, 0.035 * v);
  lv.slant = r.bounded_normal(0, 0.035 * v);
  lv.shift_y = r.bounded_normal(0, 0.025 * v);
  lv.spacing = r.bounded_normal(0, 0.04 * v);
  // At most ~0.03 x-heights: well under 1 px at a 40 px line (notes/handwriting.md).
  lv.warp_ax = r.uniform(-0.03, 0.03) * std::min(v, 1.5);
  lv.warp_ay = r.uniform(-0.03, 0.03) * std::min(v, 1.5);
  lv.warp_fx = r.uniform(1.5, 3.0);
  lv.warp_fy = r.uniform(1.5, 3.0);
  lv.warp_px = r.uniform(0, 2 * kPi);
  lv.warp_py = r.uniform(0, 2 * kPi);
  return lv;
}

double dist(Vec2 a, Vec2 b) {
  return std::hypot(a.x - b.x, a.y - b.y);
}

}  // namespace

double variation_from_bias(double bias) {
  if (!std::isfinite(bias)) return 1;
  if (bias >= 20) return 0;  // exp(-19) would still move a point by a few nanometres
  return std::min(3.0, std::exp(-(bias - kDefaultBias)));
}

std::vector<Polyline> layout_line(const std::string& text, const WriterStyle& w,
                                  const LayoutOptions& opt, Rng& rng) {
  const Font& font = *w.font;
  const double v = std::max(0.0, opt.variation) * w.variability;
  const double drift_phase = rng.uniform(0, 2 * kPi);
  const double drift_amp = w.drift * std::min(opt.variation, 1.5);
  std::vector<Polyline> out;      // x-height units, y down
  std::vector<Polyline> pending;  // dots and bars, made when the word ends
  double pen_x = 0;
  // The letter before, if the next may join it (its last main stroke is the last of `out`).
  const Glyph* join_from = nullptr;
  auto end_word = [&] {
    for (Polyline& p : pending) out.push_back(std::move(p));
    pending.clear();
    join_from = nullptr;
  };
  for (char ch : text) {
    const char32_t c = static_cast<unsigned char>(ch);
    const Glyph* g = font.find(c);
    if (!g || (g->strokes.empty() && c != ' ')) {
      const Glyph* fb = fallback_glyph(c);
      if (fb) g = fb;
    }
    if (c == ' ' || !g) {
      // Some fonts' spaces are far wider than a hand leaves between words: at most 1.1 x-heights.
      double adv = std::min(g ? g->advance : 0.8, 1.1);
      pen_x += adv * w.width * w.word_spacing * (1 + rng.bounded_normal(0, 0.08 * v));
      end_word();
      continue;
    }
    LetterVariation lv = draw_variation(rng, v);
    const double shear = std::tan(w.slant + lv.slant);
    auto place = [&](Vec2 p) {
      double gx = p.x * w.width * lv.scale_x;
      double gy = p.y * lv.scale_y;
      gx += lv.warp_ax * std::sin(lv.warp_fx * p.y + lv.warp_px);
      gy += lv.warp_ay * std::sin(lv.warp_fy * p.x + lv.warp_py);
      gy += lv.shift_y;
      double x = pen_x + gx - gy * shear;
      double y =
          gy + drift_amp * std::sin(2 * kPi * x / w.drift_wavelength + drift_phase) + w.tilt * x;
      return Vec2{x, y};
    };
    const std::vector<bool> late = afterthought_strokes(*g);
    bool first_stroke = true;
    const Polyline* last_main = nullptr;  // the glyph's last stroke made in its turn
    for (size_t si = 0; si < g->strokes.size(); ++si) {
      const Polyline& src = g->strokes[si];
      Polyline placed;
      placed.reserve(src.size());
      for (const Vec2& p : src) placed.push_back(place(p));
      if (font.script && late[si]) {
        pending.push_back(std::move(placed));
        continue;
      }
      bool joined = false;
      if (first_stroke && join_from && font.script &&
          joins(last_main_stroke(*join_from)->back(), join_from->advance, src.front())) {
        Polyline& prev = out.back();
        size_t from = dist(prev.back(), placed.front()) < 1e-6 ? 1 : 0;
        prev.insert(prev.end(), placed.begin() + static_cast<long>(from), placed.end());
        joined = true;
      }
      if (!joined) out.push_back(std::move(placed));
      first_stroke = false;
      last_main = &src;
    }
    join_from = last_main ? g : nullptr;
    pen_x += g->advance * w.width * lv.scale_x + w.letter_spacing + lv.spacing;
  }
  end_word();
  // To millimetres, starting at x = 0.
  const double mm = opt.x_height_mm * w.size;
  double min_x = 1e300;
  for (const Polyline& p : out)
    for (const Vec2& q : p) min_x = std::min(min_x, q.x);
  if (out.empty()) min_x = 0;
  for (Polyline& p : out) {
    for (Vec2& q : p) {
      q.x = (q.x - min_x) * mm;
      q.y *= mm;
    }
  }
  return out;
}

}  // namespace synth::font
