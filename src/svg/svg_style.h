// Which SVG elements the pen draws: the style properties that decide it (stroke, fill, display,
// visibility, zero widths and opacities), from presentation attributes, simple CSS rules in <style>
// (type, .class, #id, and combinations like path.outline) and the style attribute, in that order of
// precedence, inherited as CSS inherits them.
#pragma once
#include <string>
#include <utility>
#include <vector>

#include "xml_tree.h"

namespace svg {

struct Style {
  bool stroke = false;  // SVG's initial stroke is none
  bool fill = true;     // and its initial fill is black
  bool stroke_width_zero = false;
  bool stroke_transparent = false;  // stroke-opacity 0
  bool visible = true;              // visibility
  // Not inherited: they belong to the element only, but hide its whole subtree.
  bool display = true;
  bool transparent = false;  // opacity 0

  bool stroked() const { return stroke && !stroke_width_zero && !stroke_transparent; }
};

class StyleSheet {
 public:
  // Adds the rules of one <style> element's text. Rules with selectors it cannot match (descendant
  // combinators, pseudo-classes, attribute selectors) are counted in unsupported_rules().
  void add(const std::string& css);
  size_t unsupported_rules() const { return unsupported_; }

  // The declarations that apply to `element`, lowest precedence first.
  std::vector<std::pair<std::string, std::string>> matching(const XmlElement& element) const;

 private:
  struct Rule {
    std::string tag, id;
    std::vector<std::string> classes;
    int specificity = 0;
    size_t order = 0;
    std::vector<std::pair<std::string, std::string>> declarations;
  };
  std::vector<Rule> rules_;
  size_t unsupported_ = 0;
};

// "a: b; c: d" into pairs (names lower-cased, values trimmed, !important dropped).
std::vector<std::pair<std::string, std::string>> parse_declarations(const std::string& text);

// The element's style, given its parent's.
Style compute_style(const XmlElement& element, const Style& parent, const StyleSheet& sheet);

}  // namespace svg
