// PNG previews: sRGB-encoded, clamped, opaque, readable by libpng.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <iterator>
#include <limits>

#include "common/error.h"
#include "common/image/exr.h"
#include "common/image/image_file.h"
#include "common/image/png.h"
#include "scratch_dir.h"

namespace isotrace {
namespace {

std::string file_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

TEST(Png, LinearColourIsEncodedWithTheSrgbTransferFunction) {
  // Reference codes from IEC 61966-2-1: linear 0.5 -> 0.7354 (188), 0.18 -> 0.4614 (118),
  // 0.001 lies on the linear toe: 12.92 * 0.001 * 255 = 3.29 (3).
  EXPECT_EQ(linear_to_srgb8(0.5), 188);
  EXPECT_EQ(linear_to_srgb8(0.18), 118);
  EXPECT_EQ(linear_to_srgb8(0.001), 3);
  EXPECT_EQ(linear_to_srgb8(1.0), 255);
  EXPECT_EQ(linear_to_srgb8(0.0), 0);
  // Both branches meet at the threshold (continuity of the standard's curve).
  EXPECT_NEAR(linear_to_srgb(0.0031308), 12.92 * 0.0031308, 1e-6);
  EXPECT_NEAR(linear_to_srgb(0.0031309), 12.92 * 0.0031308, 1e-5);
}

TEST(Png, OutOfRangeAndNanValuesAreClampedNotWrapped) {
  EXPECT_EQ(linear_to_srgb8(7.5), 255);
  EXPECT_EQ(linear_to_srgb8(-2.0), 0);
  EXPECT_EQ(linear_to_srgb8(std::numeric_limits<double>::quiet_NaN()), 0);
  EXPECT_EQ(linear_to_srgb8(std::numeric_limits<double>::infinity()), 255);
}

TEST(Png, PreviewIsWrittenOpaqueWithAnSrgbChunkAndReadsBackAsEncoded) {
  testing::ScratchDir dir("png");
  Frame f(3, 2);
  const float values[6][4] = {{0.5f, 0.18f, 0.001f, 0.0f}, {1, 2, -1, 0.5f}, {0, 0, 0, 1},
                              {0.5f, 0.5f, 0.5f, 1},       {1, 1, 1, 1},     {0.18f, 0, 1, 0}};
  for (size_t k = 0; k < 6; ++k) {
    for (int c = 0; c < 4; ++c) f.rgba[4 * k + c] = values[k][c];
  }
  write_png(f, dir.file("p.png"));
  const Rgb8Image back = read_png_rgb8(dir.file("p.png"));
  ASSERT_EQ(back.width, 3);
  ASSERT_EQ(back.height, 2);
  EXPECT_EQ(back.at(0, 0), (Rgb8{188, 118, 3}));  // alpha 0 did not darken it: opaque
  EXPECT_EQ(back.at(1, 0), (Rgb8{255, 255, 0}));
  EXPECT_EQ(back.at(2, 0), (Rgb8{0, 0, 0}));
  EXPECT_EQ(back.at(0, 1), (Rgb8{188, 188, 188}));
  EXPECT_EQ(back.at(2, 1), (Rgb8{118, 0, 255}));  // second row: rows are top first
  const std::string bytes = file_bytes(dir.file("p.png"));
  EXPECT_EQ(bytes.substr(1, 3), "PNG");
  EXPECT_NE(bytes.find("sRGB"), std::string::npos) << "no sRGB chunk";
  EXPECT_EQ(dir.entries(), 1u);
}

TEST(Png, Rgb8ImageRoundTripsExactly) {
  testing::ScratchDir dir("png-rgb8");
  Rgb8Image img(5, 3);
  for (int j = 0; j < 3; ++j) {
    for (int i = 0; i < 5; ++i)
      img.set(i, j, Rgb8{uint8_t(50 * i), uint8_t(80 * j), uint8_t(i + j)});
  }
  write_png_rgb8(img, dir.file("h.png"));
  const Rgb8Image back = read_png_rgb8(dir.file("h.png"));
  EXPECT_EQ(back.width, 5);
  EXPECT_EQ(back.height, 3);
  EXPECT_EQ(back.pixels, img.pixels);
}

TEST(Png, ReadingSomethingThatIsNotAPngIsAnErrorNamingTheFile) {
  testing::ScratchDir dir("png-bad");
  std::ofstream(dir.file("x.png")) << "not a png";
  try {
    read_png_rgb8(dir.file("x.png"));
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.where().file, dir.file("x.png"));
  }
}

TEST(ImageFile, ExtensionChoosesTheFormatCaseInsensitively) {
  testing::ScratchDir dir("image-file");
  Frame f(2, 2);
  f.rgba.assign(16, 0.5f);
  f.metadata["scene"] = "s";
  write_image(f, dir.file("a.EXR"));
  write_image(f, dir.file("b.png"));
  EXPECT_EQ(read_exr(dir.file("a.EXR")).metadata.at("scene"), "s");
  EXPECT_EQ(read_png_rgb8(dir.file("b.png")).at(1, 1), (Rgb8{188, 188, 188}));
}

TEST(ImageFile, UnknownExtensionIsAnErrorListingBothFormatsAndWritesNothing) {
  testing::ScratchDir dir("image-ext");
  Frame f(2, 2);
  for (const char* name : {"out.jpg", "out"}) {
    try {
      write_image(f, dir.file(name));
      FAIL() << "no error for " << name;
    } catch (const Error& e) {
      EXPECT_NE(e.message().find(".exr"), std::string::npos) << e.message();
      EXPECT_NE(e.message().find(".png"), std::string::npos) << e.message();
      EXPECT_EQ(e.where().file, dir.file(name));
    }
  }
  EXPECT_EQ(dir.entries(), 0u);
}

}  // namespace
}  // namespace isotrace
