// A small read-only XML tree, parsed with Expat (Debian's libexpat1-dev), for the SVG reader. Only
// elements, attributes and text: enough for SVG, with limits so a hostile file cannot exhaust
// memory.
#pragma once
#include <cstddef>
#include <memory>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace svg {

// Not well-formed XML, or over a limit. `line` is 1-based, 0 when unknown.
struct XmlError : std::runtime_error {
  XmlError(const std::string& message, int line_number)
      : std::runtime_error(message), line(line_number) {}
  int line;
};

struct XmlElement {
  std::string name;  // the local name: "svg:path" becomes "path"
  std::vector<std::pair<std::string, std::string>> attributes;  // as written ("xlink:href")
  std::vector<std::unique_ptr<XmlElement>> children;
  std::string text;  // character data directly inside (for <style>)
  int line = 0;

  // The attribute's value, or nullptr.
  const std::string* attribute(const std::string& key) const;
};

struct XmlLimits {
  size_t max_bytes = 32u << 20;
  size_t max_elements = 200'000;
  size_t max_depth = 200;
  // Character data kept, all elements together (only <style> needs any): entities can make a
  // small file's text large.
  size_t max_text_bytes = 4u << 20;
  // Expat's billion-laughs protection: past `entity_threshold_bytes` of output, entities may
  // expand the input at most this many times (Expat's default is 100: a 4 MB file may become
  // 400 MB of attributes). A real SVG with entities (Illustrator's) expands it by a few percent.
  float max_entity_amplification = 4.0f;
  unsigned long long entity_threshold_bytes = 1u << 20;
};

// The document's root element. Throws XmlError.
std::unique_ptr<XmlElement> parse_xml(const std::string& text, const XmlLimits& limits = {});

}  // namespace svg
