// The CSV reader against the writer: random tables written by CsvTable read back field for field, and
// the malformed cases, each a lightnav::Error naming the source and the line.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "lightnav/common/csv_reader.h"
#include "lightnav/common/csv_writer.h"
#include "lightnav/common/error.h"
#include "lightnav/common/random.h"

using namespace lightnav;

namespace {

using Table = std::vector<std::vector<std::string>>;

Table fieldsOf(const std::vector<CsvRecord>& records) {
  Table t;
  for (const auto& r : records) t.push_back(r.fields);
  return t;
}

// The message of the lightnav::Error parseCsv throws for `text` ("" if none).
std::string errorOf(const std::string& text) {
  try {
    parseCsv(text, "in.csv");
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(CsvReader, ReadsBackWhatTheWriterWroteForRandomStrings) {
  // Commas, quotes, spaces, newlines and carriage returns, often at the ends of a field, empty
  // fields, one-column tables (whose empty cells are empty lines) and tables without rows.
  static const char kAlphabet[] = {'a', 'Z', '0', ' ', ' ', ',', ',', '"', '"', '\n', '\r', '\t', ';', '\''};
  Random rng(2026);
  auto draw = [&](std::size_t n) { return std::size_t(rng.nextU64() % n); };
  for (int trial = 0; trial < 500; ++trial) {
    const std::size_t columns = 1 + draw(4), rows = draw(6);
    std::vector<std::string> header;
    for (std::size_t c = 0; c < columns; ++c) header.push_back("c" + std::to_string(c));
    CsvTable table(header);
    Table expected{header};
    for (std::size_t r = 0; r < rows; ++r) {
      table.row();
      expected.emplace_back();
      for (std::size_t c = 0; c < columns; ++c) {
        std::string s;
        for (std::size_t n = draw(7); n > 0; --n) s += kAlphabet[draw(sizeof kAlphabet)];
        table.cell(s);
        expected.back().push_back(s);
      }
    }
    const std::string text = table.str();
    std::vector<CsvRecord> records;
    ASSERT_NO_THROW(records = parseCsv(text, "t.csv")) << "text: " << text;
    ASSERT_EQ(fieldsOf(records), expected) << "text: " << text;
  }
}

TEST(CsvReader, QuotedFieldsDoubledQuotesAndLinesOfRecords) {
  const auto records = parseCsv("a,b\n\"x,y\",\"say \"\"hi\"\"\"\n\"two\nlines\",\n,\n", "in.csv");
  ASSERT_EQ(records.size(), 4u);
  EXPECT_EQ(records[1].fields, (std::vector<std::string>{"x,y", "say \"hi\""}));
  EXPECT_EQ(records[2].fields, (std::vector<std::string>{"two\nlines", ""}));
  EXPECT_EQ(records[3].fields, (std::vector<std::string>{"", ""}));
  EXPECT_EQ(records[1].line, 2);
  EXPECT_EQ(records[2].line, 3);
  EXPECT_EQ(records[3].line, 5);  // after the record that spans lines 3 and 4
  // Spaces and a CRLF file's '\r' are data; a missing last newline still ends the record.
  EXPECT_EQ(fieldsOf(parseCsv(" a , b\r\nc", "in.csv")), (Table{{" a ", " b\r"}, {"c"}}));
  EXPECT_TRUE(parseCsv("", "in.csv").empty());
  EXPECT_EQ(fieldsOf(parseCsv("\n", "in.csv")), (Table{{""}}));
}

TEST(CsvReader, MalformedTextIsAnErrorNamingTheSourceAndLine) {
  EXPECT_EQ(errorOf("a,b\nx,\"open\n\nstill open"), "in.csv:2: field 2: the quote opened here is never closed");
  EXPECT_EQ(errorOf("a,b\n\"x\"y,z\n"), "in.csv:2: field 1: 'y' after the closing quote (expected ',' or the end of the line)");
  EXPECT_EQ(errorOf("a\n\"multi\nline\" x\n"), "in.csv:3: field 1: ' ' after the closing quote (expected ',' or the end of the line)");
  EXPECT_EQ(errorOf("a,\"b\"\r\n"), "in.csv:1: field 2: byte 0x0d after the closing quote (expected ',' or the end of the line)");
  EXPECT_NE(errorOf("a,b\n1,2\nx,y\"z\n").find("in.csv:3: field 2: a quote inside an unquoted field"), std::string::npos);
  EXPECT_EQ(errorOf("a,\"\"\"\n"), "in.csv:1: field 2: the quote opened here is never closed");
}
