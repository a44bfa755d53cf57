// An SVG picture of ink, for previews and for README figures. Units are millimetres.
#pragma once
#include <string>
#include <vector>

#include "ink.h"

namespace ink {

struct SvgLayer {
  const Ink* ink = nullptr;
  std::string color = "#1a1a6e";
  double width_mm = 0.35;
  double opacity = 1.0;
};

struct SvgOptions {
  double page_width_mm = 0;  // 0: fit the ink's bounds plus margin
  double page_height_mm = 0;
  double margin_mm = 2;
  bool page_border = false;
  std::string background = "white";
};

std::string to_svg(const std::vector<SvgLayer>& layers, const SvgOptions& options = {});
std::string to_svg(const Ink& ink, const SvgOptions& options = {});
void save_svg(const std::string& svg, const std::string& path);

}  // namespace ink
