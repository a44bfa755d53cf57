#include "merge/csv.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>

namespace {

using merge::CsvError;
using merge::parse_csv;

// The error a CSV text gets, or a failure when it is read without one.
CsvError error_of(const std::string& csv, const merge::CsvLimits& limits = {}) {
  try {
    parse_csv(csv, "t.csv", limits);
  } catch (const CsvError& e) {
    return e;
  }
  ADD_FAILURE() << "accepted: " << csv;
  return CsvError("", 0, 0);
}

TEST(Csv, HeaderNamesTheColumnsAndEachRowKeepsItsFileLine) {
  const merge::CsvTable t = parse_csv("name,city\nAda,London\nAlan,Wilmslow\n");
  ASSERT_EQ(t.columns, (std::vector<std::string>{"name", "city"}));
  ASSERT_EQ(t.rows.size(), 2u);
  EXPECT_EQ(t.rows[1].fields, (std::vector<std::string>{"Alan", "Wilmslow"}));
  EXPECT_EQ(t.rows[0].line, 2u);
  EXPECT_EQ(t.rows[1].line, 3u);
  EXPECT_EQ(t.column("city"), 1);
  EXPECT_EQ(t.column("City"), -1);
}

TEST(Csv, CrlfAndLfRowsAndAMissingLastLineBreakReadTheSame) {
  const merge::CsvTable lf = parse_csv("a,b\n1,2\n3,4\n");
  const merge::CsvTable crlf = parse_csv("a,b\r\n1,2\r\n3,4");
  ASSERT_EQ(crlf.rows.size(), 2u);
  for (size_t r = 0; r < 2; ++r) EXPECT_EQ(lf.rows[r].fields, crlf.rows[r].fields);
}

TEST(Csv, QuotedFieldsHoldCommasDoubledQuotesAndLineBreaks) {
  const merge::CsvTable t = parse_csv(
      "name,address,note\n\"Lovelace, Ada\",\"12 St James's Sq\r\nLondon\",\"5\"\" tall\"\n"
      "\"\",\"x\ny\",\"\"\"\"\nlast,row,here\n");
  ASSERT_EQ(t.rows.size(), 3u);
  EXPECT_EQ(t.rows[0].fields[0], "Lovelace, Ada");
  EXPECT_EQ(t.rows[0].fields[1], "12 St James's Sq\r\nLondon");  // RFC 4180 keeps the CRLF
  EXPECT_EQ(t.rows[0].fields[2], "5\" tall");
  EXPECT_EQ(t.rows[1].fields[0], "");
  EXPECT_EQ(t.rows[1].fields[1], "x\ny");
  EXPECT_EQ(t.rows[1].fields[2], "\"");
  // A row starts on the line its first field is on; the quoted breaks move the next rows down.
  EXPECT_EQ(t.rows[0].line, 2u);
  EXPECT_EQ(t.rows[1].line, 4u);
  EXPECT_EQ(t.rows[2].line, 6u);
}

TEST(Csv, EmptyFieldsAndEmptyLinesAndSpacesAroundHeaderNames) {
  const merge::CsvTable t = parse_csv(" name , city\n\nAda,\n,\n\n\n");
  EXPECT_EQ(t.columns, (std::vector<std::string>{"name", "city"}));
  ASSERT_EQ(t.rows.size(), 2u);
  EXPECT_EQ(t.rows[0].fields, (std::vector<std::string>{"Ada", ""}));
  EXPECT_EQ(t.rows[1].fields, (std::vector<std::string>{"", ""}));
  EXPECT_EQ(t.rows[1].line, 4u);
}

TEST(Csv, AUtf8ByteOrderMarkIsSkippedAndUtf8IsKept) {
  const merge::CsvTable t = parse_csv("\xEF\xBB\xBFname\nJos\xC3\xA9\n");
  EXPECT_EQ(t.columns[0], "name");
  EXPECT_EQ(t.rows[0].fields[0], "Jos\xC3\xA9");
}

TEST(Csv, AnUnterminatedQuoteNamesWhereItOpened) {
  const CsvError e = error_of("a,b\n1,\"never\nclosed\n");
  EXPECT_EQ(e.line, 2u);
  EXPECT_EQ(e.column, 3u);
  EXPECT_NE(std::string(e.what()).find("never closed"), std::string::npos) << e.what();
  EXPECT_EQ(std::string(e.what()).rfind("t.csv: line 2, column 3", 0), 0u) << e.what();
}

TEST(Csv, AQuoteInsideAnUnquotedFieldIsRefused) {
  const CsvError e = error_of("a,b\n1,5\" tall\n");
  EXPECT_EQ(e.line, 2u);
  EXPECT_EQ(e.column, 4u);
  EXPECT_NE(std::string(e.what()).find("unquoted"), std::string::npos) << e.what();
}

TEST(Csv, TextAfterAClosingQuoteIsRefused) {
  const CsvError e = error_of("a,b\n\"x\"y,2\n");
  EXPECT_EQ(e.line, 2u);
  EXPECT_EQ(e.column, 4u);
}

TEST(Csv, ARaggedRowNamesItsLineAndBothCounts) {
  const CsvError e = error_of("a,b,c\n1,2,3\n1,2\n");
  EXPECT_EQ(e.line, 3u);
  const std::string m = e.what();
  EXPECT_NE(m.find("2 fields"), std::string::npos) << m;
  EXPECT_NE(m.find("header has 3"), std::string::npos) << m;
  EXPECT_EQ(error_of("a\n1,2\n").line, 2u);
}

TEST(Csv, BadBytesAndBadHeadersAreRefused) {
  EXPECT_EQ(error_of("a\nx\ry\n").line, 2u);  // a lone carriage return
  const CsvError latin1 = error_of("name\nJos\xE9\n");
  EXPECT_EQ(latin1.line, 2u);
  EXPECT_EQ(latin1.column, 4u);
  EXPECT_NE(std::string(latin1.what()).find("UTF-8"), std::string::npos);
  EXPECT_EQ(error_of(std::string("a\nx\0y\n", 6)).line, 2u);
  EXPECT_NE(std::string(error_of("").what()).find("empty"), std::string::npos);
  EXPECT_NE(std::string(error_of("\xEF\xBB\xBF\n\n").what()).find("empty"), std::string::npos);
  EXPECT_NE(std::string(error_of("a,,c\n").what()).find("field 2"), std::string::npos);
  EXPECT_NE(std::string(error_of("a,b,a\n").what()).find("'a' twice"), std::string::npos);
}

TEST(Csv, LimitsOnBytesRowsAndColumnsAreClearErrors) {
  merge::CsvLimits limits;
  limits.max_rows = 2;
  EXPECT_NO_THROW(parse_csv("a\n1\n2\n", "t", limits));
  const CsvError rows = error_of("a\n1\n2\n3\n", limits);
  EXPECT_EQ(rows.line, 4u);
  EXPECT_NE(std::string(rows.what()).find("more than 2 rows"), std::string::npos);
  limits = {};
  limits.max_bytes = 10;
  EXPECT_NE(std::string(error_of("abc\n1234567890\n", limits).what()).find("at most 10"),
            std::string::npos);
  limits = {};
  limits.max_columns = 3;
  EXPECT_NE(std::string(error_of("a,b,c,d\n", limits).what()).find("more than 3 fields"),
            std::string::npos);
}

TEST(Csv, AFileIsRefusedBeforeReadingWhenTooLargeOrMissing) {
  const std::string path = ::testing::TempDir() + "/merge_csv_test.csv";
  {
    std::ofstream out(path, std::ios::binary);
    out << "name\nAda\n";
  }
  EXPECT_EQ(merge::read_csv_file(path).rows.at(0).fields.at(0), "Ada");
  merge::CsvLimits small;
  small.max_bytes = 4;
  EXPECT_THROW(merge::read_csv_file(path, small), CsvError);
  std::remove(path.c_str());
  EXPECT_THROW(merge::read_csv_file(path), CsvError);
}

}  // namespace
