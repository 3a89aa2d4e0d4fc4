// OpenEXR frame files: every channel and every metadata entry survives a round trip exactly.
#include <ImfChannelList.h>
#include <ImfCompression.h>
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfInputFile.h>
#include <ImfOutputFile.h>
#include <ImfStringAttribute.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>

#include "common/error.h"
#include "common/image/exr.h"
#include "scratch_dir.h"

namespace isotrace {
namespace {

constexpr float kInf = std::numeric_limits<float>::infinity();

// Every channel holds values that would expose a swapped channel, a flipped row, a lossy
// codec or a float/uint mix-up: all distinct, with +inf, negatives, denormals and 2^32 - 1.
Frame distinct_frame(int w, int h) {
  Frame f(w, h);
  for (size_t k = 0; k < f.pixel_count(); ++k) {
    const float u = float(k);
    for (int c = 0; c < 4; ++c) f.rgba[4 * k + c] = 0.001f * u + 10.0f * c - 3.0f;
    f.z[k] = k % 3 == 0 ? kInf : 1.0f + u / 7.0f;
    f.nx[k] = -0.5f - u;
    f.ny[k] = k == 1 ? std::numeric_limits<float>::denorm_min() : 0.25f * u;
    f.nz[k] = 1.0f / (1.0f + u);
    f.steps[k] = k == 2 ? 0xFFFFFFFFu : uint32_t(100 + 3 * k);
    f.invalid[k] = uint32_t(k % 4);
  }
  f.metadata = {{"scene", "torus"},
                {"path", "cpu"},
                {"march.step", "0.3"},
                {"march.test", "taylor"},
                {"note", "spaces, commas = and \xc3\xa9 survive"},
                {"a.key.longer.than.thirty.one.characters.for.long.names", "yes"}};
  return f;
}

TEST(Exr, FrameRoundTripsWithEveryChannelAndMetadataBitForBit) {
  testing::ScratchDir dir("exr-roundtrip");
  const Frame written = distinct_frame(7, 5);  // odd sizes catch stride mistakes
  write_exr(written, dir.file("f.exr"));
  const Frame read = read_exr(dir.file("f.exr"));

  ASSERT_EQ(read.width, 7);
  ASSERT_EQ(read.height, 5);
  // memcmp: bit-for-bit, so +inf and denormals must come back unchanged.
  ASSERT_EQ(read.rgba.size(), written.rgba.size());
  EXPECT_EQ(0, std::memcmp(read.rgba.data(), written.rgba.data(), 4 * sizeof(float) * 35));
  EXPECT_EQ(0, std::memcmp(read.z.data(), written.z.data(), sizeof(float) * 35));
  EXPECT_EQ(read.nx, written.nx);
  EXPECT_EQ(0, std::memcmp(read.ny.data(), written.ny.data(), sizeof(float) * 35));
  EXPECT_EQ(read.nz, written.nz);
  EXPECT_EQ(read.steps, written.steps);
  EXPECT_EQ(read.invalid, written.invalid);
  EXPECT_EQ(read.metadata, written.metadata);
  EXPECT_TRUE(std::isinf(read.z[0]));
  EXPECT_EQ(read.steps[2], 0xFFFFFFFFu);
}

TEST(Exr, FileStoresFloatColourUintCountsZipAndPrefixedStringAttributes) {
  testing::ScratchDir dir("exr-header");
  write_exr(distinct_frame(4, 3), dir.file("f.exr"));
  Imf::InputFile file(dir.file("f.exr").c_str());
  const Imf::Header& h = file.header();
  EXPECT_EQ(h.compression(), Imf::ZIP_COMPRESSION);
  for (const char* name : {"R", "G", "B", "A", "Z", "N.X", "N.Y", "N.Z"}) {
    const Imf::Channel* ch = h.channels().findChannel(name);
    ASSERT_NE(ch, nullptr) << name;
    EXPECT_EQ(ch->type, Imf::FLOAT) << name;
  }
  for (const char* name : {"steps", "invalid"}) {
    const Imf::Channel* ch = h.channels().findChannel(name);
    ASSERT_NE(ch, nullptr) << name;
    EXPECT_EQ(ch->type, Imf::UINT) << name;
  }
  const auto* scene = h.findTypedAttribute<Imf::StringAttribute>("isotrace/scene");
  ASSERT_NE(scene, nullptr);
  EXPECT_EQ(scene->value(), "torus");
  const auto* step = h.findTypedAttribute<Imf::StringAttribute>("isotrace/march.step");
  ASSERT_NE(step, nullptr);
  EXPECT_EQ(step->value(), "0.3");
}

TEST(Exr, ChannelsAFrameLacksAreNotWrittenAndReadBackAsDefaults) {
  testing::ScratchDir dir("exr-missing");
  Frame f = distinct_frame(3, 2);
  f.steps.clear();
  f.nx.clear();
  f.ny.clear();
  f.nz.clear();
  write_exr(f, dir.file("f.exr"));
  {
    Imf::InputFile file(dir.file("f.exr").c_str());
    EXPECT_EQ(file.header().channels().findChannel("steps"), nullptr);
    EXPECT_EQ(file.header().channels().findChannel("N.X"), nullptr);
  }
  const Frame read = read_exr(dir.file("f.exr"));
  EXPECT_EQ(read.steps, std::vector<uint32_t>(6, 0));
  EXPECT_EQ(read.nx, std::vector<float>(6, 0.0f));
  EXPECT_EQ(read.z, f.z);
}

TEST(Exr, RgbOnlyFileFromAnotherToolReadsAsOpaqueAndMissingEverywhere) {
  testing::ScratchDir dir("exr-rgb");
  const int w = 2, h = 2;
  float rgb[3][4] = {{0.1f, 0.2f, 0.3f, 0.4f}, {1, 2, 3, 4}, {5, 6, 7, 8}};
  Imf::Header header(w, h);
  Imf::FrameBuffer fb;
  const char* names[3] = {"R", "G", "B"};
  for (int c = 0; c < 3; ++c) {
    header.channels().insert(names[c], Imf::Channel(Imf::FLOAT));
    fb.insert(names[c], Imf::Slice(Imf::FLOAT, reinterpret_cast<char*>(rgb[c]), sizeof(float),
                                   sizeof(float) * w));
  }
  {
    Imf::OutputFile out(dir.file("rgb.exr").c_str(), header);
    out.setFrameBuffer(fb);
    out.writePixels(h);
  }
  const Frame f = read_exr(dir.file("rgb.exr"));
  ASSERT_EQ(f.pixel_count(), 4u);
  EXPECT_FLOAT_EQ(f.rgba[4 * 3 + 0], 0.4f);
  EXPECT_FLOAT_EQ(f.rgba[4 * 3 + 2], 8.0f);
  EXPECT_FLOAT_EQ(f.rgba[4 * 3 + 3], 1.0f);  // A assumed opaque
  EXPECT_FALSE(f.hit(0));                    // Z assumed +inf
  EXPECT_TRUE(f.metadata.empty());
}

TEST(Exr, ReadingAMissingFileIsAnErrorNamingIt) {
  try {
    read_exr("/nonexistent/dir/frame.exr");
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.where().file, "/nonexistent/dir/frame.exr");
    EXPECT_NE(e.format().find("frame.exr"), std::string::npos);
  }
}

TEST(Exr, ReadingANonExrFileIsAnErrorNotACrash) {
  testing::ScratchDir dir("exr-garbage");
  {
    FILE* f = std::fopen(dir.file("bad.exr").c_str(), "wb");
    std::fputs("this is not an OpenEXR file", f);
    std::fclose(f);
  }
  EXPECT_THROW(read_exr(dir.file("bad.exr")), Error);
}

TEST(Exr, InconsistentBuffersAreRejectedBeforeAnythingIsWritten) {
  testing::ScratchDir dir("exr-bad");
  Frame f = distinct_frame(4, 4);
  f.z.resize(3);
  EXPECT_THROW(write_exr(f, dir.file("f.exr")), Error);
  Frame empty;
  EXPECT_THROW(write_exr(empty, dir.file("g.exr")), Error);
  EXPECT_EQ(dir.entries(), 0u);
}

TEST(Exr, MetadataKeyTooLongForAnAttributeNameIsAnError) {
  testing::ScratchDir dir("exr-key");
  Frame f = distinct_frame(2, 2);
  f.metadata[std::string(300, 'k')] = "v";
  EXPECT_THROW(write_exr(f, dir.file("f.exr")), Error);
  EXPECT_EQ(dir.entries(), 0u);
}

// Found by the image_metadata fuzz target: OpenEXR keeps attribute names as C strings, so a
// key "8\0th" was written as "isotrace/8" and read back as another key (and two such keys would
// have shared one attribute). Such a key is refused, and the message shows the NUL.
TEST(Exr, MetadataKeyWithANulIsAnErrorNotATruncatedAttribute) {
  testing::ScratchDir dir("exr-nul-key");
  Frame f = distinct_frame(2, 2);
  f.metadata[std::string("8\0th", 4)] = "glsl-compute";
  try {
    write_exr(f, dir.file("f.exr"));
    FAIL() << "a key with a NUL was written";
  } catch (const Error& e) {
    EXPECT_NE(e.message().find("metadata key '8\\x00th' cannot be an EXR attribute name"),
              std::string::npos)
        << e.message();
  }
  EXPECT_EQ(dir.entries(), 0u);
  // NULs and other bytes in values are stored exactly.
  Frame g = distinct_frame(2, 2);
  g.metadata["scene"] = std::string("a\0b\x01\xff", 5);
  write_exr(g, dir.file("g.exr"));
  EXPECT_EQ(read_exr(dir.file("g.exr")).metadata, g.metadata);
}

}  // namespace
}  // namespace isotrace
