// Templates for a mail merge: text with fields that each row of the data fills in.
//
//   {{name}}       the row's value of column "name"; an empty value is an error
//   {{name?}}      optional: an empty value writes nothing, and a line left with nothing but
//                  empty optional fields (and spaces) is dropped, so "{{address2?}}" on its own
//                  line leaves no gap in an address
//   \{{            a literal "{{" (a backslash anywhere else is itself)
//
// Spaces inside the braces are ignored ({{ name }}); column names are matched exactly, case
// included. A "}}" outside a field is ordinary text.
#pragma once
#include <cstddef>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

namespace merge {

// Every problem with a template, each with its line and column in the template.
struct TemplateError : std::runtime_error {
  TemplateError(const std::string& message, std::vector<std::string> list)
      : std::runtime_error(message), problems(std::move(list)) {}
  std::vector<std::string> problems;
};

struct TemplatePiece {
  std::string text;  // literal text, or the column's name
  bool field = false;
  bool optional = false;        // {{name?}}
  size_t line = 1, column = 1;  // where it starts in the template
};

struct Template {
  std::vector<TemplatePiece> pieces;
  std::vector<std::string> literal_lines() const;  // the literal text, line by line
};

// Throws TemplateError listing every unclosed or empty field.
Template parse_template(const std::string& source, const std::string& name = "the template");

// The text with each field's value from `value` (called once per field, in order). Values may hold
// line breaks (CRLF is written as LF).
std::string render(const Template& t,
                   const std::function<std::string(const TemplatePiece&)>& value);

}  // namespace merge
