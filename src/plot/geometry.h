// The geometry plot shares with the SVG reader (src/svg): points and affine maps, in page mm.
#pragma once
#include "svg/affine.h"

namespace plot {

using svg::Affine;
using svg::Vec2;

}  // namespace plot
