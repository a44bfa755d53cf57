// Small text helpers shared by the font readers: files, UTF-8, numbers. (XML is read by Expat,
// through svg/xml_tree.h.)
#pragma once
#include <string>

namespace synth::font {

std::string read_text_file(const std::string& path);  // throws FontError naming the path
std::string file_stem(const std::string& path);       // "/a/b/EMSAllure.svg" -> "EMSAllure"

// UTF-8 to code points; a malformed byte becomes U+FFFD (never throws).
std::u32string utf8_decode(const std::string& s);
std::string utf8_encode(char32_t c);
// A character for a message: printable ASCII as itself, others as U+XXXX.
std::string display_char(char32_t c);

// A finite number, or FontError "<what>: not a number".
double parse_number(const std::string& s, const std::string& what);

}  // namespace synth::font
