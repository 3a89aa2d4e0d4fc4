// One reader for WIDTHxHEIGHT that refuses instead of wrapping, and one image-size bound that
// every reader and the Frame itself apply, with the arithmetic checked.
#include <gtest/gtest.h>

#include <cstdint>
#include <fstream>
#include <limits>

#include <zlib.h>

#include "common/image/frame.h"
#include "common/image/image_limits.h"
#include "common/image/png.h"
#include "common/size_text.h"
#include "scratch_dir.h"

namespace isotrace {
namespace {

TEST(WidthXHeight, ReadsBothSidesAndEitherCaseOfX) {
  EXPECT_EQ(parse_width_x_height("1920x1080"), (std::pair{1920, 1080}));
  EXPECT_EQ(parse_width_x_height("64X48"), (std::pair{64, 48}));
}

TEST(WidthXHeight, ANumberTooLargeForAnIntIsRefusedNotWrapped) {
  // sscanf's %d made this 64x48: 4294967360 is 2^32 + 64.
  std::string why;
  EXPECT_FALSE(parse_width_x_height("4294967360x48", 0, INT_MAX, &why));
  EXPECT_EQ(why, "width 4294967360 is out of range (0 to 2147483647)");
  EXPECT_FALSE(parse_width_x_height("48x99999999999999999999999"));
  EXPECT_EQ(parse_width_x_height("2147483647x1"), (std::pair{2147483647, 1}));
}

TEST(WidthXHeight, SignsSpacesAndTrailingTextAreRefused) {
  for (const char* bad : {"+640x480", " 640x480", "640 x480", "640x480 ", "640x-480", "-1x1",
                          "640x480x2", "640x", "x480", "", "640*480", "0x10 ", "6.4x48", "0x1F"})
    EXPECT_FALSE(parse_width_x_height(bad)) << bad;
}

TEST(WidthXHeight, TheRangeIsTheCallersAndTheReasonSaysWhichSide) {
  std::string why;
  EXPECT_FALSE(parse_width_x_height("1025x8", 1, 1024, &why));
  EXPECT_EQ(why, "width 1025 is out of range (1 to 1024)");
  EXPECT_FALSE(parse_width_x_height("8x0", 1, 1024, &why));
  EXPECT_EQ(why, "height 0 is out of range (1 to 1024)");
  EXPECT_FALSE(parse_width_x_height("8x8y", 1, 1024, &why));
  EXPECT_EQ(why, "height '8y' is not a whole number in decimal digits");
}

TEST(ImageLimits, SizesWithinTheBoundsPassAndTheBoundsAreStated) {
  EXPECT_EQ(image_size_problem(7680, 4320), "");  // 8K UHD
  EXPECT_EQ(image_size_problem(16384, 2048), "");
  EXPECT_EQ(image_size_problem(1, 1), "");
  EXPECT_EQ(image_size_problem(100000, 100000),
            "image 100000x100000 is too large: each side at most 16384 and at most 33554432 "
            "pixels in all (8K UHD, 7680x4320, fits); a frame of that size would need 381469 MiB");
  EXPECT_NE(image_size_problem(16384, 16384).find("too large"), std::string::npos);
  EXPECT_NE(image_size_problem(65536, 65536).find("too large"), std::string::npos);
  EXPECT_NE(image_size_problem(0, 480).find("is empty"), std::string::npos);
  EXPECT_NE(image_size_problem(-640, 480).find("is empty"), std::string::npos);
}

TEST(ImageLimits, ByteCountsAreCheckedForOverflow) {
  EXPECT_EQ(image_bytes(1920, 1080, kFrameChannels, kFrameBytesPerChannel),
            std::int64_t(1920) * 1080 * 40);
  const std::int64_t big = std::numeric_limits<std::int64_t>::max() / 2;
  EXPECT_FALSE(image_bytes(big, 3, 1, 1));
  EXPECT_FALSE(image_bytes(2147483647, 2147483647, 10, 4));
  EXPECT_FALSE(image_bytes(-1, 2, 1, 1));
  // The message for the largest int sides still states the bounds (no byte count fits).
  EXPECT_NE(image_size_problem(2147483647, 2147483647).find("each side at most 16384"),
            std::string::npos);
}

TEST(ImageLimits, ReadImageSizeGivesOneMessageForEveryWayOfBeingOutOfRange) {
  try {
    read_image_size("4294967360x48", "--size");
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.key(), "--size");
    EXPECT_EQ(e.message(),
              "expected WIDTHxHEIGHT, each side an integer from 1 to 16384, got "
              "'4294967360x48': width 4294967360 is out of range (1 to 16384)");
  }
  try {
    read_image_size("16384x16384", "--size");
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(e.message().find("image 16384x16384 is too large"), std::string::npos);
  }
  EXPECT_EQ(read_image_size("1920x1080", "--size"), (std::pair{1920, 1080}));
}

TEST(ImageLimits, AFrameTooLargeIsAnErrorBeforeAnyAllocationNotBadAlloc) {
  try {
    Frame frame(100000, 100000);
    FAIL() << "allocated " << frame.pixel_count() << " pixels";
  } catch (const Error& e) {
    EXPECT_NE(e.message().find("image 100000x100000 is too large"), std::string::npos);
  }
  EXPECT_THROW(Frame(-5, 5), Error);
  EXPECT_NO_THROW(Frame(0, 0));  // the empty frame
}

// A PNG header may claim a million pixels a side; the reader says so instead of allocating.
TEST(ImageLimits, APngWhoseHeaderClaimsAHugeImageIsRefusedBeforeItsPixelsAreRead) {
  testing::ScratchDir dir("png-limits");
  Frame small(2, 2);
  const std::string path = dir.file("huge.png");
  write_png(small, path);
  std::string bytes;
  {
    std::ifstream in(path, std::ios::binary);
    bytes.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }
  // IHDR's width and height are the 4-byte big-endian words at offsets 16 and 20, and its CRC
  // (over the chunk type and data, offsets 12 to 28) follows at 29; 1000000 is libpng's own
  // limit, so libpng accepts the header and the size check is what refuses it.
  for (int k : {16, 20}) {
    bytes[k] = 0x00;
    bytes[k + 1] = 0x0F;
    bytes[k + 2] = 0x42;
    bytes[k + 3] = 0x40;
  }
  const uLong crc = crc32(0, reinterpret_cast<const Bytef*>(bytes.data() + 12), 17);
  for (int i = 0; i < 4; ++i) bytes[29 + i] = char((crc >> (24 - 8 * i)) & 0xFF);
  {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out << bytes;
  }
  try {
    read_png_rgb8(path);
    FAIL() << "read a 1000000x1000000 PNG";
  } catch (const Error& e) {
    EXPECT_EQ(e.where().file, path);
    EXPECT_NE(e.message().find("PNG header: image 1000000x1000000 is too large"), std::string::npos)
        << e.format();
  }
}

}  // namespace
}  // namespace isotrace
