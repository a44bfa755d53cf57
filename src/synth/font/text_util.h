// Small text helpers shared by the font readers (and the corpus's IAM-OnDB reader, for the XML):
// files, XML elements, attributes and entities, UTF-8.
#pragma once
#include <string>

namespace synth::font {

std::string read_text_file(const std::string& path);  // throws FontError naming the path
std::string file_stem(const std::string& path);       // "/a/b/EMSAllure.svg" -> "EMSAllure"

// The offset of the '>' closing the element that starts at `pos` (outside quotes); npos if none.
size_t element_end(const std::string& text, size_t pos);
// The element starting at `pos` ("<glyph ... />"), up to its closing '>' outside quotes.
// Throws FontError naming `file` if it never closes.
std::string element_at(const std::string& text, size_t pos, const std::string& file);
// The value of attribute `name` in an element's text (raw, entities not decoded).
bool attribute(const std::string& element, const std::string& name, std::string& value);
// &amp; &lt; &gt; &quot; &apos; &#NN; &#xNN; -> UTF-8. Unknown entities are kept as written.
std::string decode_entities(const std::string& s);

// UTF-8 to code points; a malformed byte becomes U+FFFD (never throws).
std::u32string utf8_decode(const std::string& s);
std::string utf8_encode(char32_t c);
// A character for a message: printable ASCII as itself, others as U+XXXX.
std::string display_char(char32_t c);

// A finite number, or FontError "<what>: not a number".
double parse_number(const std::string& s, const std::string& what);

}  // namespace synth::font
