// The picture: the same text by a held-out person and by each source, one line above the other,
// each with its source's name, as SVG and (with rsvg-convert) PNG.
#pragma once
#include <string>
#include <vector>

#include "ink/ink.h"

namespace humanlike {

// `path` ends in ".svg"; the PNG goes beside it.
void save_rows(const std::vector<ink::Ink>& rows, const std::vector<std::string>& labels,
               double x_height_mm, const std::string& path);

}  // namespace humanlike
