#include "common/image/exr.h"

#include <ImfChannelList.h>
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfInputFile.h>
#include <ImfOutputFile.h>
#include <ImfStringAttribute.h>

#include <limits>

#include "common/error.h"
#include "common/image/atomic_file.h"
#include "common/image/frame_check.h"

namespace isotrace {

namespace {

// OpenEXR stores attribute names of at most 255 characters (with the long-names flag).
constexpr size_t kMaxAttributeName = 255;

// One scalar channel of a Frame: its EXR name, pixel type and buffer.
struct ScalarChannel {
  const char* name;
  Imf::PixelType type;
  char* base;
  double fill;  // what a reader assumes when the file lacks the channel
};

std::vector<ScalarChannel> scalar_channels(Frame& f) {
  const double inf = std::numeric_limits<double>::infinity();
  auto fp = [](std::vector<float>& v) {
    return v.empty() ? nullptr : reinterpret_cast<char*>(v.data());
  };
  auto up = [](std::vector<uint32_t>& v) {
    return v.empty() ? nullptr : reinterpret_cast<char*>(v.data());
  };
  return {{"Z", Imf::FLOAT, fp(f.z), inf},
          {"N.X", Imf::FLOAT, fp(f.nx), 0.0},
          {"N.Y", Imf::FLOAT, fp(f.ny), 0.0},
          {"N.Z", Imf::FLOAT, fp(f.nz), 0.0},
          {"steps", Imf::UINT, up(f.steps), 0.0},
          {"invalid", Imf::UINT, up(f.invalid), 0.0},
          {"uncertain", Imf::UINT, up(f.uncertain), 0.0},
          {"splits", Imf::UINT, up(f.splits), 0.0}};
}

size_t pixel_size(Imf::PixelType t) {
  return t == Imf::UINT ? sizeof(uint32_t) : sizeof(float);
}

// Inserts every channel of `f` into `fb`, laid out for the data window `dw`.
void describe_frame(Frame& f, const Imath::Box2i& dw, Imf::FrameBuffer& fb) {
  const size_t w = size_t(f.width);
  const char* rgba_names[4] = {"R", "G", "B", "A"};
  for (int c = 0; c < 4 && !f.rgba.empty(); ++c) {  // a depth-set frame has no colour
    char* base = reinterpret_cast<char*>(f.rgba.data() + c);
    fb.insert(rgba_names[c], Imf::Slice::Make(Imf::FLOAT, base, dw, 4 * sizeof(float),
                                              4 * sizeof(float) * w, 1, 1, c == 3 ? 1.0 : 0.0));
  }
  for (const ScalarChannel& ch : scalar_channels(f)) {
    if (!ch.base) continue;
    const size_t ps = pixel_size(ch.type);
    fb.insert(ch.name, Imf::Slice::Make(ch.type, ch.base, dw, ps, ps * w, 1, 1, ch.fill));
  }
}

}  // namespace

void write_exr(const Frame& frame, const std::string& path) {
  check_frame_buffers(frame, path);
  Imf::Header header(frame.width, frame.height);
  header.compression() = Imf::ZIP_COMPRESSION;
  const size_t prefix_size = std::string(kExrMetadataPrefix).size();
  for (const auto& [key, value] : frame.metadata) {
    const std::string name = kExrMetadataPrefix + key;
    // OpenEXR keeps attribute names as C strings: a NUL would cut the name short, and two
    // keys could then land on one attribute, so such a key is refused rather than mangled.
    if (key.empty() || name.size() > kMaxAttributeName || key.find('\0') != std::string::npos) {
      throw Error("metadata key '" + printable_text(key) +
                      "' cannot be an EXR attribute name (1 to " +
                      std::to_string(kMaxAttributeName - prefix_size) + " characters, no NUL)",
                  {path});
    }
    header.insert(name, Imf::StringAttribute(value));
  }
  // The writer never changes the pixels; OpenEXR's Slice wants non-const pointers.
  Frame& pixels = const_cast<Frame&>(frame);
  if (frame.has_colour())  // a frame of the depth set has none (channel_set.h)
    for (const char* c : {"R", "G", "B", "A"})
      header.channels().insert(c, Imf::Channel(Imf::FLOAT));
  for (const ScalarChannel& ch : scalar_channels(pixels)) {
    if (ch.base) header.channels().insert(ch.name, Imf::Channel(ch.type));
  }
  write_atomically(path, [&](const std::string& temp) {
    Imf::FrameBuffer fb;
    describe_frame(pixels, header.dataWindow(), fb);
    Imf::OutputFile file(temp.c_str(), header);
    file.setFrameBuffer(fb);
    file.writePixels(frame.height);
  });
}

Frame read_exr(const std::string& path) {
  try {
    Imf::InputFile file(path.c_str());
    const Imf::Header& header = file.header();
    // A frame of the depth set has Z and no colour (channel_set.h); one of the display set
    // says so in its header (an RGB file from another tool reads as a full frame with every
    // pixel a miss, as it always did); any other frame has both.
    const auto* set_name = header.findTypedAttribute<Imf::StringAttribute>(
        std::string(kExrMetadataPrefix) + "channels");
    const bool display_set = set_name && set_name->value() == name_of(ChannelSet::display);
    const bool depth = !display_set;
    const bool colour = header.channels().findChannel("R") != nullptr;
    for (const char* needed : {"R", "G", "B"}) {
      if ((colour || !depth) && !header.channels().findChannel(needed)) {
        throw Error(std::string("EXR has no '") + needed +
                        "' channel; expected R G B [A Z ...] or Z alone (--channels depth)",
                    {path});
      }
    }
    const ChannelSet set = !depth    ? ChannelSet::display
                           : !colour ? ChannelSet::depth
                                     : ChannelSet::full;
    const Imath::Box2i dw = header.dataWindow();
    const int64_t width = int64_t(dw.max.x) - dw.min.x + 1,
                  height = int64_t(dw.max.y) - dw.min.y + 1;
    // A corrupt header must not make the reader allocate without bound.
    const std::string problem = image_size_problem(width, height);
    if (!problem.empty()) throw Error("EXR data window: " + problem, {path});
    Frame frame{int(width), int(height), set};
    Imf::FrameBuffer fb;
    describe_frame(frame, dw, fb);
    file.setFrameBuffer(fb);
    file.readPixels(dw.min.y, dw.max.y);

    const std::string prefix = kExrMetadataPrefix;
    for (auto it = header.begin(); it != header.end(); ++it) {
      const std::string name = it.name();
      const auto* text = dynamic_cast<const Imf::StringAttribute*>(&it.attribute());
      if (text && name.compare(0, prefix.size(), prefix) == 0) {
        frame.metadata[name.substr(prefix.size())] = text->value();
      }
    }
    return frame;
  } catch (const Error&) {
    throw;
  } catch (const std::exception& e) {
    throw Error(std::string("cannot read EXR: ") + e.what(), {path});
  }
}

}  // namespace isotrace
