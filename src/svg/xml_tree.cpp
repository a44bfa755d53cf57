#include "xml_tree.h"

// Debian's libexpat is built with XML_DTD (its expat_config.h), so it has the billion-laughs
// settings; expat.h declares them only when XML_DTD is defined, which it leaves to the user.
#ifndef XML_DTD
#define XML_DTD 1
#endif
#include <expat.h>

#include <string>

namespace svg {

const std::string* XmlElement::attribute(const std::string& key) const {
  for (const auto& [k, v] : attributes) {
    if (k == key) return &v;
  }
  return nullptr;
}

namespace {

struct Builder {
  XML_Parser parser = nullptr;
  const XmlLimits* limits = nullptr;
  std::unique_ptr<XmlElement> root;
  std::vector<XmlElement*> open;
  size_t elements = 0;
  size_t text_bytes = 0;
  std::string error;  // set by a handler that stopped the parser

  int line() const { return static_cast<int>(XML_GetCurrentLineNumber(parser)); }

  void stop(const std::string& why) {
    error = why;
    XML_StopParser(parser, XML_FALSE);
  }
};

std::string local_name(const char* name) {
  std::string s = name;
  const size_t colon = s.rfind(':');
  return colon == std::string::npos ? s : s.substr(colon + 1);
}

void XMLCALL on_start(void* data, const XML_Char* name, const XML_Char** attributes) {
  auto& b = *static_cast<Builder*>(data);
  if (!b.error.empty()) return;
  if (++b.elements > b.limits->max_elements) {
    b.stop("more than " + std::to_string(b.limits->max_elements) + " elements");
    return;
  }
  if (b.open.size() >= b.limits->max_depth) {
    b.stop("elements nested deeper than " + std::to_string(b.limits->max_depth));
    return;
  }
  auto element = std::make_unique<XmlElement>();
  element->name = local_name(name);
  element->line = b.line();
  for (size_t i = 0; attributes[i]; i += 2)
    element->attributes.emplace_back(attributes[i], attributes[i + 1]);
  XmlElement* raw = element.get();
  if (b.open.empty()) {
    b.root = std::move(element);
  } else {
    b.open.back()->children.push_back(std::move(element));
  }
  b.open.push_back(raw);
}

void XMLCALL on_end(void* data, const XML_Char*) {
  auto& b = *static_cast<Builder*>(data);
  if (!b.open.empty()) b.open.pop_back();
}

void XMLCALL on_text(void* data, const XML_Char* s, int len) {
  auto& b = *static_cast<Builder*>(data);
  if (b.open.empty() || !b.error.empty()) return;
  b.text_bytes += static_cast<size_t>(len);
  if (b.text_bytes > b.limits->max_text_bytes) {
    b.stop("more than " + std::to_string(b.limits->max_text_bytes) + " bytes of text");
    return;
  }
  b.open.back()->text.append(s, static_cast<size_t>(len));
}

}  // namespace

std::unique_ptr<XmlElement> parse_xml(const std::string& text, const XmlLimits& limits) {
  if (text.size() > limits.max_bytes || text.size() > 0x7fffffffu) {
    throw XmlError("the file is " + std::to_string(text.size()) + " bytes; the limit is " +
                       std::to_string(limits.max_bytes),
                   0);
  }
  Builder b;
  b.limits = &limits;
  b.parser = XML_ParserCreate(nullptr);
  if (!b.parser) throw XmlError("out of memory creating the XML parser", 0);
  // Expat never loads external entities unless asked; entity expansion is bounded by its
  // billion-laughs protection (since 2.4), tightened from its defaults (XmlLimits).
  XML_SetBillionLaughsAttackProtectionMaximumAmplification(b.parser,
                                                           limits.max_entity_amplification);
  XML_SetBillionLaughsAttackProtectionActivationThreshold(b.parser, limits.entity_threshold_bytes);
  XML_SetUserData(b.parser, &b);
  XML_SetElementHandler(b.parser, on_start, on_end);
  XML_SetCharacterDataHandler(b.parser, on_text);
  const XML_Status status =
      XML_Parse(b.parser, text.data(), static_cast<int>(text.size()), XML_TRUE);
  const int line = b.line();
  std::string message;
  if (!b.error.empty()) {
    message = b.error;
  } else if (status != XML_STATUS_OK) {
    message = std::string("not well-formed XML: ") + XML_ErrorString(XML_GetErrorCode(b.parser));
  }
  XML_ParserFree(b.parser);
  if (!message.empty()) throw XmlError("line " + std::to_string(line) + ": " + message, line);
  if (!b.root) throw XmlError("no root element", 0);
  return std::move(b.root);
}

}  // namespace svg
