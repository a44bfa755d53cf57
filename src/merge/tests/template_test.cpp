#include "merge/template.h"

#include <gtest/gtest.h>

#include <map>

namespace {

std::string fill(const std::string& source, const std::map<std::string, std::string>& row) {
  return merge::render(merge::parse_template(source),
                       [&](const merge::TemplatePiece& p) { return row.at(p.text); });
}

TEST(Template, FieldsAreFilledAndSpacesInsideTheBracesIgnored) {
  EXPECT_EQ(fill("Dear {{name}},\nsee you in {{ city }}.", {{"name", "Ada"}, {"city", "Bath"}}),
            "Dear Ada,\nsee you in Bath.");
}

TEST(Template, AnEscapedBraceIsLiteralAndALoneClosingBraceIsText) {
  EXPECT_EQ(fill("\\{{name}} is {{name}} }}", {{"name", "Ada"}}), "{{name}} is Ada }}");
  EXPECT_EQ(fill("a \\ b", {}), "a \\ b");
}

TEST(Template, AnEmptyOptionalFieldAloneOnItsLineDropsTheLine) {
  const std::string t = "{{name}}\n{{street}}\n{{extra?}}\n{{city}}";
  EXPECT_EQ(fill(t, {{"name", "Ada"}, {"street", "1 St"}, {"extra", ""}, {"city", "Bath"}}),
            "Ada\n1 St\nBath");
  EXPECT_EQ(fill(t, {{"name", "Ada"}, {"street", "1 St"}, {"extra", "Flat 2"}, {"city", "Bath"}}),
            "Ada\n1 St\nFlat 2\nBath");
  // Not alone on the line: the line stays, without the value.
  EXPECT_EQ(fill("Hi {{title?}}\n", {{"title", ""}}), "Hi \n");
  EXPECT_EQ(fill("{{a?}}", {{"a", ""}}), "");
}

TEST(Template, ValuesWithLineBreaksBreakTheLineAndCrlfBecomesLf) {
  EXPECT_EQ(fill("To:\r\n{{address}}", {{"address", "1 St\r\nBath"}}), "To:\n1 St\nBath");
}

TEST(Template, FieldsRecordWhereTheyAre) {
  const merge::Template t = merge::parse_template("Dear {{name}},\n  {{ note? }}");
  ASSERT_EQ(t.pieces.size(), 4u);
  EXPECT_TRUE(t.pieces[1].field);
  EXPECT_EQ(t.pieces[1].line, 1u);
  EXPECT_EQ(t.pieces[1].column, 6u);
  EXPECT_TRUE(t.pieces[3].optional);
  EXPECT_EQ(t.pieces[3].text, "note");
  EXPECT_EQ(t.pieces[3].line, 2u);
  EXPECT_EQ(t.pieces[3].column, 3u);
  EXPECT_EQ(t.literal_lines(), (std::vector<std::string>{"Dear ,", "  "}));
}

TEST(Template, EveryUnclosedOrEmptyFieldIsReportedWithItsLineAndColumn) {
  try {
    merge::parse_template("Dear {{name,\nfrom {{}} and {{ ? }}\n{{ok}}", "card.txt");
    FAIL() << "a bad template was accepted";
  } catch (const merge::TemplateError& e) {
    ASSERT_EQ(e.problems.size(), 3u);
    EXPECT_EQ(e.problems[0].rfind("card.txt: line 1, column 6: ", 0), 0u) << e.problems[0];
    EXPECT_NE(e.problems[0].find("not closed"), std::string::npos);
    EXPECT_EQ(e.problems[1].rfind("card.txt: line 2, column 6: ", 0), 0u) << e.problems[1];
    EXPECT_EQ(e.problems[2].rfind("card.txt: line 2, column 15: ", 0), 0u) << e.problems[2];
    EXPECT_NE(std::string(e.what()).find("and 2 more"), std::string::npos);
  }
}

}  // namespace
