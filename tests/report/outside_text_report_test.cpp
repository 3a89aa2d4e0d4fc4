// Reports of scenes whose names are hostile: a picture of a file of the machine, a javascript:
// link, terminal escapes and a bidi override in a file name, a spreadsheet formula. report.md
// shows them escaped, report.html embeds only the report's own pictures and links nowhere
// unsafe, and the CSV cell starts with "'=". Asserted on the files the commands write.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>

#include "compare/cli/commands.h"
#include "compare/report/html_page.h"
#include "tests/image/scratch_dir.h"
#include "tests/support/read_text.h"

namespace isotrace {
namespace {

namespace fs = std::filesystem;

// scenes/default.toml with its scene's `name` line replaced by `name_line` (empty: none, so
// that the name is the file's).
std::string default_scene_with(const std::string& name_line) {
  std::string text = test_support::read_text_file("scenes/default.toml");
  const std::string line = "name = \"torus\"\n";
  text.replace(text.find(line), line.size(), name_line.empty() ? "" : name_line + "\n");
  return text;
}

CompareArgs small_compare(const std::string& scene, const std::string& dir) {
  CompareArgs args;
  args.scene = scene;
  args.paths = "cpu";
  args.output = dir;
  args.overrides.width = 32;
  args.overrides.height = 18;
  args.frames = 2;
  args.warmup = 0;
  args.accuracy = false;
  return args;
}

// Every data-file="..." of the page's pictures, by the element that carries it.
std::multiset<std::string> embedded(const std::string& html, const std::string& element) {
  std::multiset<std::string> files;
  const std::regex picture("<" + element + R"([^>]*data-file="([^"]*)\")");
  for (auto it = std::sregex_iterator(html.begin(), html.end(), picture);
       it != std::sregex_iterator(); ++it)
    files.insert((*it)[1]);
  return files;
}

size_t occurrences(const std::string& text, const std::string& what) {
  size_t n = 0;
  for (size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

TEST(OutsideText, ASceneNamedAsPicturesAndLinksGetsAnEscapedReportThatEmbedsNoOtherFile) {
  testing::ScratchDir scratch("outside-text-compare");
  std::ofstream(scratch.path() / "secret.svg") << "<svg>OUTSIDE-SECRET-BYTES</svg>";
  const std::string scene = scratch.file("hostile.toml");
  std::ofstream(scene) << default_scene_with(
      "name = \"![x](/etc/hostname) ![s](../secret.svg) [t](javascript:alert(1)) \\u202E "
      "=evil\"");
  const CompareArgs args = small_compare(scene, scratch.file("report"));
  std::ostringstream out;
  ASSERT_EQ(run_compare(args, out), 0);

  const std::string md = test_support::read_text_file(fs::path(args.output) / "report.md");
  EXPECT_NE(md.find("# isotrace compare: \\![x\\](/etc/hostname) \\![s\\](../secret.svg) "
                    "[t\\](javascript:alert(1)) U+202E =evil\n"),
            std::string::npos)
      << md;
  EXPECT_EQ(md.find("\xe2\x80\xae"), std::string::npos) << "no raw bidi override";
  // The report's own links are to its files; none from the name survives.
  EXPECT_FALSE(std::regex_search(md, std::regex(R"([^\\]\]\((/|\.\./|javascript))"))) << md;

  const std::string html = test_support::read_text_file(fs::path(args.output) / "report.html");
  EXPECT_EQ(embedded(html, "img"), std::multiset<std::string>{"cpu.png"});
  EXPECT_EQ(occurrences(html, "<img"), 1u) << "every picture names its own file";
  EXPECT_EQ(occurrences(html, "src=\"data:image/png;base64,"), 1u);
  EXPECT_EQ(embedded(html, "span"),
            (std::multiset<std::string>{"frame-times.svg", "wall-times.svg"}));
  EXPECT_EQ(html.find("href=\"javascript"), std::string::npos) << html;
  EXPECT_EQ(html.find("OUTSIDE-SECRET-BYTES"), std::string::npos);
  EXPECT_EQ(html.find(base64("<svg>OUTSIDE-SECRET-BYTES</svg>")), std::string::npos);
  if (fs::is_regular_file("/etc/hostname")) {
    const std::string hostname = test_support::read_text_file("/etc/hostname");
    if (!hostname.empty()) {
      EXPECT_EQ(html.find(base64(hostname)), std::string::npos);
    }
  }
}

TEST(OutsideText, EscapesAndABidiOverrideInASceneFileNameAreVisibleInReportMd) {
  testing::ScratchDir scratch("outside-text-file-name");
  const std::string scene = scratch.file("\x1b[31mred\xe2\x80\xae.toml");
  std::ofstream(scene) << default_scene_with("");
  const CompareArgs args = small_compare(scene, scratch.file("report"));
  std::ostringstream out;
  ASSERT_EQ(run_compare(args, out), 0);
  const std::string md = test_support::read_text_file(fs::path(args.output) / "report.md");
  EXPECT_EQ(md.find('\x1b'), std::string::npos) << "no raw escape byte";
  EXPECT_EQ(md.find("\xe2\x80\xae"), std::string::npos) << "no raw bidi override";
  EXPECT_NE(md.find("# isotrace compare: \\x1B[31mredU+202E\n"), std::string::npos) << md;
  EXPECT_NE(md.find("/\\x1B[31mredU+202E.toml`"), std::string::npos) << md;
  for (const char* file : {"frame-times.svg", "report.html"}) {
    const std::string text = test_support::read_text_file(fs::path(args.output) / file);
    EXPECT_EQ(text.find('\x1b'), std::string::npos) << file;
    EXPECT_NE(text.find("\\x1B[31mredU+202E"), std::string::npos) << file;
  }
}

TEST(OutsideText, BenchKeepsAFormulaNameFromBeingAFormulaAndItsPageFromEmbedding) {
  testing::ScratchDir scratch("outside-text-bench");
  const std::string formula = scratch.file("formula.toml");
  std::ofstream(formula) << default_scene_with("name = \"=SUM(1,2)\"");
  const std::string picture = scratch.file("picture.toml");
  std::ofstream(picture) << default_scene_with("name = \"![x](/etc/hostname)\"");
  BenchArgs args;
  args.scenes = {formula, picture};
  args.paths = "cpu";
  args.sizes = {"16x16"};
  args.frames = 1;
  args.warmup = 0;
  args.accuracy = false;
  args.output = scratch.file("bench");
  std::ostringstream out;
  ASSERT_EQ(run_bench(args, out, nullptr), 0);

  const std::string csv = test_support::read_text_file(args.output + ".csv");
  EXPECT_NE(csv.find("\n\"'=SUM(1,2)\",cpu,"), std::string::npos) << csv;
  EXPECT_EQ(csv.find("\n=SUM"), std::string::npos) << csv;
  EXPECT_EQ(csv.find("\n\"=SUM"), std::string::npos) << csv;

  const std::string md = test_support::read_text_file(args.output + ".md");
  EXPECT_NE(md.find("| \\![x\\](/etc/hostname) |"), std::string::npos) << md;
  const std::string html = test_support::read_text_file(args.output + ".html");
  EXPECT_EQ(html.find("<img"), std::string::npos) << "the bench tables embed no picture";
  EXPECT_NE(html.find("<td>![x](/etc/hostname)</td>"), std::string::npos) << html;
}

}  // namespace
}  // namespace isotrace
