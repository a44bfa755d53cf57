#include "preview.h"

#include <cstdio>
#include <sstream>

#include "ink/ink_svg.h"

namespace machine {

ink::Ink job_to_ink(const Job& job) {
  ink::Ink out;
  bool down = false;
  for (const Move& m : job.moves) {
    const ink::Point p{job.page_x_mm(m), job.page_y_mm(m), 0};
    switch (m.kind) {
      case MoveKind::kLower:
        out.strokes.push_back({p});
        down = true;
        break;
      case MoveKind::kDraw:
        if (down) out.strokes.back().push_back(p);
        break;
      case MoveKind::kLift:
      case MoveKind::kTravel:
        down = false;
        break;
    }
  }
  return out;
}

ink::Ink job_travel(const Job& job) {
  // One polyline per pen-up travel, from where the pen left the paper to where it comes down (a
  // ramped travel is several moves). The way from home to the first stroke is not drawn.
  ink::Ink out;
  bool after_lift = false, in_travel = false;
  ink::Point last;
  for (const Move& m : job.moves) {
    const ink::Point p{job.page_x_mm(m), job.page_y_mm(m), 0};
    if (m.kind == MoveKind::kTravel && after_lift) {
      if (!in_travel) out.strokes.push_back({last});
      out.strokes.back().push_back(p);
      in_travel = true;
    } else {
      in_travel = false;
    }
    if (m.kind == MoveKind::kLift) after_lift = true;
    last = p;
  }
  return out;
}

namespace {

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f", v);
  return buf;
}

}  // namespace

std::string preview_svg(const ink::Ink& drawn, const Job* job, const PreviewOptions& options) {
  std::vector<ink::SvgLayer> layers;
  if (options.underlay) layers.push_back({options.underlay, "#d08080", 0.6, 0.45});
  layers.push_back({&drawn, "#1a1a6e", 0.35, 1.0});
  ink::SvgOptions svg;
  svg.page_width_mm = options.page_width_mm;
  svg.page_height_mm = options.page_height_mm;
  svg.page_border = options.page_width_mm > 0;
  std::string out = ink::to_svg(layers, svg);
  if (options.show_travel && job) {
    // ink_svg has no dashed layers, so the travel group is written here and put before </svg>.
    std::ostringstream g;
    g << "<g fill=\"none\" stroke=\"#c04040\" stroke-width=\"0.12\" stroke-dasharray=\"0.8 "
         "0.6\">\n";
    for (const ink::Stroke& s : job_travel(*job).strokes) {
      g << "<path d=\"M" << num(s[0].x) << " " << num(s[0].y) << "L" << num(s[1].x) << " "
        << num(s[1].y) << "\"/>\n";
    }
    g << "</g>\n";
    const size_t end = out.rfind("</svg>");
    if (end != std::string::npos) out.insert(end, g.str());
  }
  return out;
}

}  // namespace machine
