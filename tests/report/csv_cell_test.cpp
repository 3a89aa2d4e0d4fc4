// A CSV cell of outside text cannot be a spreadsheet formula, and its quoting stays RFC 4180.
#include <gtest/gtest.h>

#include "compare/report/csv_cell.h"

namespace isotrace {
namespace {

TEST(CsvCell, TextThatWouldBeAFormulaGetsAQuoteAndQuotingStaysRight) {
  EXPECT_EQ(csv_text("=1+1"), "'=1+1");
  EXPECT_EQ(csv_text("+1"), "'+1");
  EXPECT_EQ(csv_text("-cmd"), "'-cmd");
  EXPECT_EQ(csv_text("@SUM(A1)"), "'@SUM(A1)");
  EXPECT_EQ(csv_text("\tx"), "'\tx");
  EXPECT_EQ(csv_text("\rx"), "'\rx");
  EXPECT_EQ(csv_text("torus"), "torus");
  EXPECT_EQ(csv_text(""), "");
  EXPECT_EQ(csv_field(csv_text("=HYPERLINK(\"http://x\",\"y\")")),
            "\"'=HYPERLINK(\"\"http://x\"\",\"\"y\"\")\"");
  EXPECT_EQ(csv_field("a\rb"), "\"a\rb\"");
  EXPECT_EQ(csv_field("-0.5"), "-0.5") << "a number is not text: csv_field alone";
}

}  // namespace
}  // namespace isotrace
