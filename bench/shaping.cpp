#include "shaping.h"

#include <stdexcept>
#include <utility>

#include "machine/shaping.h"

namespace bench {

Shaping shaping_from_name(const std::string& name, const machine::Profile& profile) {
  Shaping s;
  s.simplify_options = machine::shape_options(profile).simplify_options;
  if (name == "none") return s;
  if (name == "simplify") {
    s.simplify = true;
  } else if (name == "order") {
    s.order = true;
  } else if (name == "all") {
    s.simplify = s.order = true;
  } else {
    throw std::invalid_argument("shaping '" + name + "': use none, simplify, order or all");
  }
  return s;
}

std::string shaping_name(const Shaping& s) {
  if (s.simplify && s.order) return "all";
  if (s.simplify) return "simplify";
  if (s.order) return "order";
  return "none";
}

ink::Ink apply_shaping(const ink::Ink& page, const Shaping& s, std::vector<int> groups,
                       double line_pitch_mm) {
  machine::ShapeOptions o;
  o.simplify = s.simplify;
  o.order = s.order;
  o.allow_reverse = s.allow_reverse;
  o.simplify_options = s.simplify_options;
  return machine::shape_page(page, o, line_pitch_mm, std::move(groups));
}

}  // namespace bench
