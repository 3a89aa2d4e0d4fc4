// Outside text in the reports is data, never markup: markdown_text() and markdown_code() leave
// ordinary names as they are and escape what Markdown would read as markup, and report.html
// renders the escapes as the characters they stand for.
#include <gtest/gtest.h>

#include "compare/report/html_page.h"
#include "compare/report/markdown_escape.h"
#include "tests/image/scratch_dir.h"

namespace isotrace {
namespace {

TEST(MarkdownText, OrdinaryNamesAndNumbersStayAsTheyAre) {
  for (const char* plain :
       {"torus", "three-spheres", "llvmpipe (LLVM 15.0.6, 256 bits)", "snake_case", "-0.5",
        "[0, 2.5, 4]", "R&D", "a + b", "x^2 + y^2 - 1", "Brücke", "taylor + ridders", "1.5",
        "NVIDIA H100 80GB HBM3/PCIe/SSE2", "scenes/default.toml", "ptxas's choice"})
    EXPECT_EQ(markdown_text(plain), plain) << plain;
  EXPECT_EQ(markdown_code("scenes/default.toml"), "`scenes/default.toml`");
}

TEST(MarkdownText, PicturesLinksAndEmphasisAreEscaped) {
  EXPECT_EQ(markdown_text("![x](/etc/hostname)"), "\\![x\\](/etc/hostname)");
  EXPECT_EQ(markdown_text("[t](javascript:alert(1))"), "[t\\](javascript:alert(1))");
  EXPECT_EQ(markdown_text("[a][b] [c]: d"), "[a\\][b] [c\\]: d");
  EXPECT_EQ(markdown_text("x*x + *y*"), "x\\*x + \\*y\\*");
  EXPECT_EQ(markdown_text("_a_ b_c"), "\\_a\\_ b_c");
  EXPECT_EQ(markdown_text("`code` <b> a\\b ~~s~~"), "\\`code\\` \\<b\\> a\\\\b \\~\\~s\\~\\~");
  EXPECT_EQ(markdown_text("&#x202E; &amp; & b"), "\\&#x202E; \\&amp; & b");
  EXPECT_EQ(markdown_text("# h"), "\\# h");
  EXPECT_EQ(markdown_text("- item"), "\\- item");
  EXPECT_EQ(markdown_text("---"), "\\---");
  EXPECT_EQ(markdown_text("+ item"), "\\+ item");
  EXPECT_EQ(markdown_text("12. item"), "12\\. item");
  EXPECT_EQ(markdown_text("a # b - c"), "a # b - c") << "inside a line no block starts";
}

TEST(MarkdownText, ControlsAndBidiOverridesAreVisibleEscapes) {
  EXPECT_EQ(markdown_text("\x1b[31mred"), "\\x1B[31mred");
  EXPECT_EQ(markdown_text("a\nb\tc\x7f"), "a\\x0Ab\\x09c\\x7F");
  EXPECT_EQ(markdown_text("c1 \xc2\x9b"), "c1 \\xC2\\x9B") << "a C1 control, each byte";
  EXPECT_EQ(markdown_text("bad \xff byte"), "bad \\xFF byte");
  EXPECT_EQ(markdown_text("abc\xe2\x80\xae"
                          "fed"),
            "abcU+202Efed");
  EXPECT_EQ(markdown_text("\xe2\x81\xa6x\xe2\x81\xa9"), "U+2066xU+2069");
  EXPECT_EQ(markdown_code("dir/\x1b]0;title\x07.toml"), "`dir/\\x1B]0;title\\x07.toml`");
  EXPECT_EQ(markdown_code("a\xe2\x80\xaa"
                          "b"),
            "`aU+202Ab`");
  EXPECT_EQ(markdown_code("a`b"), "a\\`b") << "a backtick would end the span";
  EXPECT_EQ(visible_text("*a* \x1b[2J\xe2\x80\xae"), "*a* \\x1B[2JU+202E") << "no markup escapes";
}

TEST(HtmlPage, EscapedMarkupRendersAsItsText) {
  testing::ScratchDir scratch("html-escaped");
  const std::string md = "# " + markdown_text("![x](/etc/hostname) [t](javascript:alert(1))") +
                         "\n\n| a |\n| --- |\n| " + markdown_text("a\\|*b*") + " |\n";
  // As MarkdownTable writes the cell: its '|' escaped once more.
  std::string table_md = md;
  table_md.replace(table_md.find("a\\\\|"), 4, "a\\\\\\|");
  const std::string html = html_page("t", table_md, scratch.path().string(), {});
  EXPECT_NE(html.find("<h1>![x](/etc/hostname) [t](javascript:alert(1))</h1>"), std::string::npos)
      << html;
  EXPECT_EQ(html.find("<a "), std::string::npos) << html;
  EXPECT_NE(html.find("<td>a\\|*b*</td>"), std::string::npos) << html;
}

}  // namespace
}  // namespace isotrace
