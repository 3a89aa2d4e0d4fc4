// report.html (html_page.h): one page that needs nothing beside it. Pictures are inside it
// (PNG as data: URIs, SVG inline), tables and notes come from the same Markdown as report.md,
// and a missing picture of the report's own is an error rather than a broken page.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "common/error.h"
#include "compare/cli/commands.h"
#include "compare/report/html_page.h"
#include "tests/image/scratch_dir.h"
#include "tests/support/read_text.h"

namespace isotrace {
namespace {

namespace fs = std::filesystem;

TEST(HtmlPage, Base64MatchesRfc4648) {
  EXPECT_EQ(base64(""), "");
  EXPECT_EQ(base64("f"), "Zg==");
  EXPECT_EQ(base64("fo"), "Zm8=");
  EXPECT_EQ(base64("foo"), "Zm9v");
  EXPECT_EQ(base64("foobar"), "Zm9vYmFy");
}

TEST(HtmlPage, RendersTheReportsMarkdownWithTablesNotesAndEscapedCells) {
  testing::ScratchDir scratch("html-page");
  const std::string md =
      "# Title `x`\n\n> **Note.** a <b> note\n\nText with `code` and [a link](a.exr).\n\n"
      "| a | \\|dt\\| |\n| --- | ---: |\n| `cpu` | 1 |\n\n- one\n- two\n";
  const std::string html = html_page("t", md, scratch.path().string(), {});
  EXPECT_NE(html.find("<h1>Title <code>x</code></h1>"), std::string::npos) << html;
  EXPECT_NE(html.find("<blockquote><strong>Note.</strong> a &lt;b&gt; note"), std::string::npos);
  EXPECT_NE(html.find("<th class=\"r\">|dt|</th>"), std::string::npos) << html;
  EXPECT_NE(html.find("<td><code>cpu</code></td><td class=\"r\">1</td>"), std::string::npos);
  EXPECT_NE(html.find("<a href=\"a.exr\">a link</a>"), std::string::npos);
  EXPECT_NE(html.find("<li>two</li>"), std::string::npos);
}

TEST(HtmlPage, AMissingPictureIsAnErrorNotABrokenPage) {
  testing::ScratchDir scratch("html-missing");
  EXPECT_THROW(html_page("t", "![x](nothing.png)\n", scratch.path().string(), {"nothing.png"}),
               Error);
}

TEST(HtmlPage, CompareWritesAPageThatHoldsEveryPictureAndFetchesNothing) {
  testing::ScratchDir scratch("html-compare");
  CompareArgs args;
  args.scene = "scenes/default.toml";
  args.paths = "cpu,cpu";
  args.output = scratch.file("report");
  args.overrides.width = 32;
  args.overrides.height = 18;
  args.frames = 2;
  args.warmup = 0;
  args.accuracy = false;
  std::ostringstream out;
  ASSERT_EQ(run_compare(args, out), 0);
  const std::string html = test_support::read_text_file(fs::path(args.output) / "report.html");
  size_t pngs = 0, svgs = 0;
  for (size_t at = html.find("src=\"data:image/png;base64,"); at != std::string::npos;
       at = html.find("src=\"data:image/png;base64,", at + 1))
    ++pngs;
  for (size_t at = html.find("<svg "); at != std::string::npos; at = html.find("<svg ", at + 1))
    ++svgs;
  EXPECT_EQ(pngs, 2u + 3u) << "two paths' pictures and one pair's three heatmaps";
  EXPECT_EQ(svgs, 2u) << "the two frame-time figures";
  EXPECT_EQ(html.find("http://"), html.find("http://www.w3.org/2000/svg"))
      << "no address but the SVG namespace";
  EXPECT_EQ(html.find("https://"), std::string::npos);
  EXPECT_EQ(html.find("src=\"cpu"), std::string::npos) << "no picture left outside the page";
}

}  // namespace
}  // namespace isotrace
