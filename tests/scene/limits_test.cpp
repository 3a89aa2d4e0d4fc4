// Hostile scene input: every bound of common/scene/scene_limits.h is met before the work it
// guards, with the bound in the message, and the bytes toml++ would choke on never reach it.
#include <gtest/gtest.h>

#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <string>

#include "common/expr/text.h"
#include "common/scene/scene_limits.h"
#include "common/scene/scene_loader.h"

namespace isotrace {
namespace {

const std::string kSphere = "[[surface]]\nkind = \"sphere\"\nradius = 1.0\n";

Error error_of(const std::string& text) {
  try {
    parse_scene(text, "hostile.toml");
  } catch (const Error& e) {
    return e;
  }
  ADD_FAILURE() << "accepted: " << text.substr(0, 200);
  return Error("accepted");
}

Error load_error(const std::string& path) {
  try {
    load_scene(path);
  } catch (const Error& e) {
    return e;
  }
  ADD_FAILURE() << "accepted: " << path;
  return Error("accepted");
}

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

void expect_at(const Error& e, int line, int column, const std::string& message) {
  EXPECT_EQ(e.where().line, line) << e.format();
  EXPECT_EQ(e.where().column, column) << e.format();
  EXPECT_NE(e.message().find(message), std::string::npos) << e.format();
}

class ScratchFolder {
 public:
  ScratchFolder() {
    path_ = std::filesystem::temp_directory_path() /
            ("isotrace-scene-limits-" + std::to_string(::getpid()));
    std::filesystem::create_directories(path_);
  }
  ~ScratchFolder() {
    std::error_code ignored;
    std::filesystem::remove_all(path_, ignored);
  }
  std::string file(const std::string& name) const { return (path_ / name).string(); }

 private:
  std::filesystem::path path_;
};

TEST(SceneLimits, ADevZeroSceneFailsAtOnceInsteadOfGrowing) {
  const auto start = std::chrono::steady_clock::now();
  const Error e = load_error("/dev/zero");
  EXPECT_LT(seconds_since(start), 1.0);
  EXPECT_EQ(e.where().file, "/dev/zero");
  EXPECT_NE(e.message().find("is a character device, not a regular file"), std::string::npos)
      << e.format();
  EXPECT_NE(e.message().find(std::to_string(kMaxSceneFileBytes) + " bytes"), std::string::npos);
}

TEST(SceneLimits, AFifoSceneFailsAtOnceWithoutWaitingForAWriter) {
  ScratchFolder dir;
  const std::string fifo = dir.file("scene.toml");
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  const auto start = std::chrono::steady_clock::now();
  const Error e = load_error(fifo);
  EXPECT_LT(seconds_since(start), 1.0);
  EXPECT_NE(e.message().find("is a FIFO (named pipe), not a regular file"), std::string::npos)
      << e.format();
}

TEST(SceneLimits, AFileOverTheSizeCapIsRefusedWithTheCap) {
  ScratchFolder dir;
  const std::string path = dir.file("big.toml");
  {
    std::ofstream out(path, std::ios::binary);
    out << kSphere << std::string(kMaxSceneFileBytes, '#');
  }
  const Error e = load_error(path);
  EXPECT_EQ(e.where().file, path);
  EXPECT_NE(e.message().find("a scene file may have at most 1048576 bytes (1 MiB)"),
            std::string::npos)
      << e.format();
  // The same cap holds for text handed over directly.
  EXPECT_NE(error_of(kSphere + std::string(kMaxSceneFileBytes, '#')).message().find("1 MiB"),
            std::string::npos);
}

TEST(SceneLimits, AFileJustUnderTheCapLoads) {
  ScratchFolder dir;
  const std::string path = dir.file("padded.toml");
  {
    std::ofstream out(path, std::ios::binary);
    const std::string comment = "# padding\n";
    out << kSphere;
    for (std::size_t n = kSphere.size(); n + comment.size() <= kMaxSceneFileBytes;
         n += comment.size())
      out << comment;
  }
  EXPECT_NO_THROW(load_scene(path));
}

TEST(SceneLimits, ParamsBeyondTheCapAreRefusedAtTheFirstOneTooMany) {
  std::string text = "[params]\n";
  for (int i = 0; i <= kMaxParams; ++i) text += expr::cat({"p", std::to_string(i), " = 1.0\n"});
  const Error e = error_of(text + kSphere);
  expect_at(e, kMaxParams + 2, 1, "at most 32 params are supported, [params] has 33");
  EXPECT_EQ(e.key(), "params.p32");
}

TEST(SceneLimits, AParamNameLongerThanTheCapIsRefusedWithTheCap) {
  const std::string name(kMaxParamNameLength + 1, 'k');
  const Error e = error_of("[params]\n" + name + " = 1\n" + kSphere);
  expect_at(e, 2, 1, "parameter names may have at most 64 characters, this one has 65");
  EXPECT_NO_THROW(
      parse_scene("[params]\n" + name.substr(1) + " = 1\n" + kSphere, "long-name.toml"));
}

TEST(SceneLimits, AMegabyteOfParamsFailsFast) {
  std::string text = "[params]\n";
  for (int i = 0; text.size() < kMaxSceneFileBytes - 100; ++i)
    text += expr::cat({"p", std::to_string(i), "=1\n"});
  const auto start = std::chrono::steady_clock::now();
  const Error e = error_of(text);
  EXPECT_LT(seconds_since(start), 5.0);  // a few hundred ms, sanitizers included
  EXPECT_NE(e.message().find("at most 32 params are supported"), std::string::npos) << e.format();
}

TEST(SceneLimits, LightsAndSurfacesBeyondTheirCapsAreRefusedAtTheFirstOneTooMany) {
  std::string lights;
  for (int i = 0; i <= kMaxLights; ++i) lights += "[[light]]\nposition = [1, 2, 3]\n";
  Error e = error_of(lights + kSphere);
  expect_at(e, 2 * kMaxLights + 1, 1, "at most 8 lights are supported, the scene has 9");
  EXPECT_EQ(e.key(), "light[8]");

  std::string surfaces;
  for (int i = 0; i <= kMaxSurfaces; ++i) surfaces += kSphere;
  e = error_of(surfaces);
  expect_at(e, 3 * kMaxSurfaces + 1, 1, "at most 16 surfaces are supported, the scene has 17");
  EXPECT_EQ(e.key(), "surface[16]");
}

// Bytes toml++ must never see. Its parser reached an assertion and an "unreachable" point
// (undefined behaviour under UBSan) on short inputs that mixed table headers with NUL bytes or
// a byte-order mark inside a key; they are refused before it runs, at their line and column.
TEST(SceneLimits, NulBytesAreRefusedAtTheirLineAndColumn) {
  using namespace std::string_literals;
  expect_at(error_of("name = \"a\0b\"\n"s + kSphere), 1, 10,
            "control character U+0000 (NUL) is not allowed in a scene file");
  expect_at(error_of("[camera]\n\0[image]\n"s + kSphere), 2, 1, "U+0000 (NUL)");
  expect_at(error_of("[camera]\n[ima\0ge]\n"s), 2, 5, "U+0000 (NUL)");
  // Columns count characters, not bytes.
  expect_at(error_of("name = \"\xC3\xA9\0\"\n"s), 1, 10, "U+0000 (NUL)");
}

TEST(SceneLimits, AByteOrderMarkIsAcceptedFirstAndRefusedAnywhereElse) {
  EXPECT_NO_THROW(parse_scene("\xEF\xBB\xBF" + kSphere, "bom.toml"));
  expect_at(error_of("[image]\nwi\xEF\xBB\xBF"
                     "dth = 3\n" +
                     kSphere),
            2, 3, "a byte-order mark (U+FEFF) is allowed only as the first character");
  expect_at(error_of("[\xEF\xBB\xBF"
                     "camera]\n" +
                     kSphere),
            1, 2, "byte-order mark");
  expect_at(error_of("\xEF\xBB\xBF\xEF\xBB\xBF" + kSphere), 1, 1, "byte-order mark");
}

TEST(SceneLimits, InvalidUtf8IsRefusedAtTheFirstBadCharacter) {
  expect_at(error_of("name = \"\xFF\"\n" + kSphere), 1, 9,
            "invalid UTF-8: byte 0xFF cannot start a character");
  expect_at(error_of("name = \"\xC0\x80\"\n"), 1, 9, "byte 0xC0 cannot start a character");
  expect_at(error_of("# \xE2\x82\n"), 1, 3,
            "the character starting with byte 0xE2 is cut short or malformed");
  expect_at(error_of("# \xED\xA0\x80 surrogate\n"), 1, 3, "byte 0xED is cut short or malformed");
  expect_at(error_of("# \xF4\x90\x80\x80 beyond U+10FFFF\n"), 1, 3, "byte 0xF4");
  expect_at(error_of(kSphere + "# \xC3"), 4, 3, "byte 0xC3 is cut short");
}

TEST(SceneLimits, OtherControlCharactersAndBareCarriageReturnsAreRefused) {
  expect_at(error_of("name = \"a\x1B[31m\"\n"), 1, 10, "U+001B (escape)");
  expect_at(error_of("name = \"a\x7F\"\n"), 1, 10, "U+007F (delete)");
  expect_at(error_of("name = \"a\xC2\x85\"\n"), 1, 10, "U+0085");
  expect_at(error_of("name = \"a\"\r[[surface]]\n"), 1, 11,
            "a carriage return not followed by a line feed");
}

TEST(SceneLimits, TabsLineEndsAndUnicodeTextStillLoad) {
  const std::string text =
      "# Tore \xC3\xA0 trou \xE2\x88\x9E \xF0\x9F\x99\x82\r\n"
      "name = \"Tore \xC3\xA0 trou\"\t# tab\r\n" +
      kSphere;
  const Scene scene = parse_scene(text, "unicode.toml");
  EXPECT_EQ(scene.name, "Tore \xC3\xA0 trou");
}

// Shapes that break an assumption of toml++ 3.3's parser (an assertion in a debug build,
// undefined behaviour in a release one), each found by the scene_loader fuzz target
// (docs/fuzzing.md) and refused before toml++ runs.
TEST(SceneLimits, ATableHeaderThatDoesNotBeginWithAKeyIsRefusedBeforeTomlSeesIt) {
  // The fuzzer's input: a third bracket where the header's key should begin.
  expect_at(error_of("[march]\ntolerance = 0\n\n[[[camera]]\nf = \"x^2\"\n"), 4, 3,
            "a table header must begin with a key (letters, digits, _ and -, or a quoted key), "
            "found '['");
  expect_at(error_of("[&"), 1, 2, "found '&'");
  expect_at(error_of("[[ =]]\n"), 1, 4, "found '='");
  expect_at(error_of("[\n"), 1, 2, "found the end of the line");
  // The same characters inside strings, comments and arrays are not headers.
  const Scene scene = parse_scene(
      "name = \"[[[x]]\" # [[[y]]\n[params]\nk = 1\n"
      "t = 2\n" +
          kSphere,
      "fine.toml");
  EXPECT_EQ(scene.name, "[[[x]]");
  EXPECT_THROW(parse_scene("[params]\nk = [\n[[[z]]]\n]\n" + kSphere, "array.toml"), Error);
}

TEST(SceneLimits, NonAsciiOutsideStringsAndCommentsIsRefusedBeforeTomlSeesIt) {
  // The fuzzer's input began with U+FCFF, for which toml++'s whitespace test reaches an
  // "unreachable" point; so do most characters of U+00A1..U+0499, "é" among them.
  expect_at(error_of("\xEF\xB3\xBF[[surface]]\nkind = \"plane\"\n"), 1, 1,
            "a non-ASCII character outside a string or a comment");
  expect_at(error_of("[march]\nstep = 0.3\xC3\xA9\n"), 2, 11, "outside a string or a comment");
  expect_at(error_of("[params]\n\xC3\xA9t\xC3\xA9 = 1\n"), 2, 1, "written quoted");
  // Inside strings and comments any character is fine.
  EXPECT_NO_THROW(
      parse_scene("# \xEF\xB3\xBF \xC3\xA9\nname = '\xEF\xB3\xBF'\n" + kSphere, "strings.toml"));
}

TEST(SceneLimits, AnArrayClosedByABraceIsRefusedBeforeTomlSeesIt) {
  // From the fuzzer: "max = [1.5,}", where toml++ assumes a value or ']' follows the comma.
  expect_at(error_of("[[surface]]\nf = \"x\"\nbounds = { min = [-1, -1, -1], max = [1.5,}\n"), 3,
            43, "an array expects a value or ']' here, found '}'");
  expect_at(error_of("[camera]\neye = [\n  # nothing yet\n}\n"), 4, 1, "found '}'");
  // Braces inside strings, and inline tables as elements, are fine.
  EXPECT_NO_THROW(parse_scene("name = \"[1,}\"\n" + kSphere, "strings.toml"));
}

TEST(SceneLimits, AQuoteInsideAValueTokenDoesNotHideWhatFollowsIt) {
  // From the fuzzer: toml++ reads "64imagence'..." as one token, quote and all, and asks its
  // whitespace test about every character of it; so the non-ASCII one after the quote is
  // refused, not skipped as if it were inside a string.
  expect_at(error_of("[image]\nwidth = 64abc'\xD9\x9D'\n"), 2, 15,
            "a non-ASCII character outside a string or a comment");
  expect_at(error_of("[march]\nstep = 1.'\xC3\xA9'\n"), 2, 11, "outside a string");
  // Nor does a bracket: "23i''['''0ag2..." is one token to toml++, the "['''" included.
  expect_at(error_of("w = 23i''['''0ag2\xEF\xBB\x88"
                     "e]\n'''\n"),
            1, 18, "outside a string");
  // A quote where a value begins opens a string, as ever.
  const Scene scene = parse_scene("name = '\xD9\x9D'\n" + kSphere, "value.toml");
  EXPECT_EQ(scene.name, "\xD9\x9D");
}

TEST(SceneLimits, ADateFollowedByASpaceAndOneDigitIsRefusedBeforeTomlSeesIt) {
  // From the fuzzer: "sadk= 14------(x 3", read by toml++ as a date, a space and the start of
  // a time, where it assumes more than one digit follows.
  expect_at(error_of("sadk= 14------(x 3\n-"), 1, 18,
            "a date followed by a space and a single digit; a date-time is written");
  expect_at(error_of("[params]\nk = [1979-05-27 7]\n"), 2, 17, "a single digit");
  // A real date-time with a space is toml++'s to read (and [params] then says it is no number).
  expect_at(error_of("[params]\nk = 1979-05-27 07:32:00\n" + kSphere), 2, 5,
            "expected a number, got a date-time");
}

TEST(SceneLimits, AContinuedLineInAMultiLineStringMustResumeWithAsciiForTheTomlReader) {
  expect_at(error_of("name = \"\"\"a \\\n  \xC3\xA9t\xC3\xA9\"\"\"\n"), 2, 3,
            "a line continued with a backslash in a multi-line string resumes with a non-ASCII "
            "character");
  expect_at(error_of("name = \"\"\"a \\\xC3\xA9\"\"\"\n"), 1, 14,
            "a backslash followed by a non-ASCII character in a multi-line string");
  const Scene scene =
      parse_scene("name = \"\"\"a \\\n  b\xC3\xA9\"\"\"\n" + kSphere, "continued.toml");
  EXPECT_EQ(scene.name, "a b\xC3\xA9");
}

// A TOML escape puts any character into a string, and names are written into the generated
// CUDA and GLSL comments: "evil\n#error injected" as a scene name put an #error line into the
// kernel's source. Names are one line of text without control characters.
TEST(SceneLimits, ANameWithALineBreakOrAControlCharacterIsRefused) {
  Error e = error_of("name = \"evil\\n#error injected\"\n" + kSphere);
  EXPECT_EQ(e.key(), "name");
  EXPECT_NE(e.message().find("must be one line of text without control characters; character 5 "
                             "is U+000A"),
            std::string::npos)
      << e.format();
  e = error_of("[[surface]]\nname = \"s\\u0000x\"\nkind = \"sphere\"\nradius = 1.0\n");
  EXPECT_EQ(e.key(), "surface[0].name");
  EXPECT_NE(e.message().find("character 2 is U+0000"), std::string::npos) << e.format();
  e = error_of("name = \"\\u00e9\\u0085\"\n" + kSphere);
  EXPECT_NE(e.message().find("character 2 is U+0085"), std::string::npos) << e.format();
  EXPECT_NO_THROW(parse_scene("name = \"tab\\u00e9 \\u2014 ok\"\n" + kSphere, "name.toml"));
}

}  // namespace
}  // namespace isotrace
