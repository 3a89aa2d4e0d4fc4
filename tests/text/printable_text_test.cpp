// Outside bytes in a message: printable UTF-8 as written, everything else as \xNN.
#include <gtest/gtest.h>

#include <string>

#include "common/error.h"
#include "common/text/printable_text.h"

namespace isotrace {
namespace {

using namespace std::string_literals;

TEST(PrintableText, PrintableAsciiAndValidUtf8AreKeptAsWritten) {
  EXPECT_EQ(printable_text("scenes/torus.toml"), "scenes/torus.toml");
  EXPECT_EQ(printable_text("Brücke — 東京 😀.toml"), "Brücke — 東京 😀.toml");
}

TEST(PrintableText, ControlCharactersAreEscapedByteByByte) {
  EXPECT_EQ(printable_text("a\0b"s), "a\\x00b");
  EXPECT_EQ(printable_text("\x1b[2Jtitle"), "\\x1B[2Jtitle");
  EXPECT_EQ(printable_text("line\nbreak\ttab\r"), "line\\x0Abreak\\x09tab\\x0D");
  EXPECT_EQ(printable_text("del\x7f"), "del\\x7F");
  EXPECT_EQ(printable_text("c1 \xc2\x85 next line"), "c1 \\xC2\\x85 next line");  // U+0085
}

TEST(PrintableText, BytesThatAreNotUtf8AreEscapedAndWhatFollowsIsReadAfresh) {
  EXPECT_EQ(printable_text("\xff.toml"), "\\xFF.toml");
  EXPECT_EQ(printable_text("cut \xe6\x9d"), "cut \\xE6\\x9D");            // a character cut short
  EXPECT_EQ(printable_text("\xe6\x9dx"), "\\xE6\\x9Dx");                  // ... and one interrupted
  EXPECT_EQ(printable_text("\xc0\xaf"), "\\xC0\\xAF");                    // an overlong '/'
  EXPECT_EQ(printable_text("\xed\xa0\x80"), "\\xED\\xA0\\x80");           // a surrogate
  EXPECT_EQ(printable_text("\xf4\x90\x80\x80"), "\\xF4\\x90\\x80\\x80");  // above U+10FFFF
  EXPECT_EQ(printable_text("\x80\xc3\xa9"), "\\x80é");
}

TEST(PrintableText, LineBreaksAreKeptOnlyWhenAsked) {
  EXPECT_EQ(printable_text("usage:\n  a\x01\n", true), "usage:\n  a\\x01\n");
}

TEST(ErrorFormat, EscapesTheFileTheKeyAndTheMessage) {
  const Error e(
      "unknown path 'vu\x1b"
      "lkan'",
      {"sc\xffne.toml", 3, 4}, "--pa\0ths"s);
  EXPECT_EQ(e.format(), "sc\\xFFne.toml:3:4: --pa\\x00ths: unknown path 'vu\\x1Blkan'");
  EXPECT_EQ(e.message(),
            "unknown path 'vu\x1b"
            "lkan'")
      << "the value itself stays as it was";
}

TEST(ErrorFormat, TheMessageKeepsItsLineBreaksForTheCaretUnderAnExpression) {
  const Error e("expected a name\n  x^2 + * y\n        ^", {"a\nb.toml", 2, 9}, "f");
  EXPECT_EQ(e.format(), "a\\x0Ab.toml:2:9: f: expected a name\n  x^2 + * y\n        ^");
}

}  // namespace
}  // namespace isotrace
