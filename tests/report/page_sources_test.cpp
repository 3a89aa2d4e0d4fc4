// report.html reads only the report's own files, never through a symbolic link, and links
// only to relative files and http(s): a picture or link from outside text is shown as text.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "common/error.h"
#include "compare/report/html_page.h"
#include "compare/report/page_sources.h"
#include "tests/image/scratch_dir.h"

namespace isotrace {
namespace {

namespace fs = std::filesystem;

TEST(PageSources, LinksOnlyToRelativeFilesAndHttp) {
  for (const char* safe : {"cpu.exr", "a-vs-b.png", "sub/file.svg", "#top", "?q", "x.png#p:1",
                           "http://example.org/a", "HTTPS://example.org/a"})
    EXPECT_TRUE(is_safe_link(safe)) << safe;
  for (const char* unsafe :
       {"javascript:alert(1)", "JavaScript:alert(1)", "data:text/html,x", "file:///etc/passwd",
        "vbscript:x", "/etc/hostname", "//evil.example/x", "\\\\host\\share", "java\tscript:x",
        " javascript:x", "", "mailto:a@b"})
    EXPECT_FALSE(is_safe_link(unsafe)) << unsafe;
}

TEST(HtmlPage, EmbedsOnlyTheReportsOwnFilesAndReadsNoOther) {
  testing::ScratchDir scratch("html-own-files");
  const fs::path dir = scratch.path() / "report";
  fs::create_directories(dir);
  std::ofstream(scratch.path() / "secret.svg") << "<svg>OUTSIDE-SECRET</svg>";
  std::ofstream(dir / "mine.svg") << "<svg>MINE</svg>";
  std::ofstream(dir / "other.svg") << "<svg>NOT-LISTED</svg>";
  const std::string md =
      "![a](../secret.svg) ![b](/etc/hostname) ![c](other.svg) ![d](mine.svg) "
      "![e](/dev/zero)\n";
  const std::string html = html_page("t", md, dir.string(), {"mine.svg", "../secret.svg"});
  EXPECT_NE(html.find("MINE"), std::string::npos) << html;
  EXPECT_EQ(html.find("OUTSIDE-SECRET"), std::string::npos) << "a name with '..' is never own";
  EXPECT_EQ(html.find("NOT-LISTED"), std::string::npos) << "a file the report did not write";
  EXPECT_EQ(html.find("<img"), std::string::npos) << html;
  for (const char* alt : {">a ", " b ", " c ", " e"})
    EXPECT_NE(html.find(alt), std::string::npos) << alt << " is shown as text: " << html;
}

TEST(HtmlPage, AnOwnPictureThatIsASymbolicLinkIsNotFollowed) {
  testing::ScratchDir scratch("html-own-link");
  std::ofstream(scratch.path() / "target.png") << "LINKED-BYTES";
  fs::create_symlink(scratch.path() / "target.png", scratch.path() / "own.png");
  EXPECT_THROW(html_page("t", "![x](own.png)\n", scratch.path().string(), {"own.png"}), Error);
}

TEST(HtmlPage, LinksThatCouldRunOrFetchSomethingAreText) {
  testing::ScratchDir scratch("html-links");
  const std::string md =
      "[t](javascript:alert(1)) [d](data:text/html,x) [f](file:///etc/passwd) [ok](cpu.exr) "
      "[w](https://example.org/)\n";
  const std::string html = html_page("t", md, scratch.path().string(), {});
  EXPECT_EQ(html.find("javascript:"), std::string::npos) << html;
  EXPECT_EQ(html.find("href=\"data:"), std::string::npos) << html;
  EXPECT_EQ(html.find("href=\"file:"), std::string::npos) << html;
  EXPECT_NE(html.find("<a href=\"cpu.exr\">ok</a>"), std::string::npos) << html;
  EXPECT_NE(html.find("<a href=\"https://example.org/\">w</a>"), std::string::npos) << html;
}

}  // namespace
}  // namespace isotrace
