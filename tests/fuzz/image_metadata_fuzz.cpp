// Bytes -> a small Frame with metadata -> write_exr and write_png -> read back. The first
// three bytes choose the size (1 to 8 a side) and the pixel values (NaN, infinities, negative
// and huge ones included); the rest is metadata, one "key=value" a line, any bytes allowed.
// Checked: the writers either succeed or throw an isotrace::Error and leave no file behind;
// what they write reads back with the same pixels and the same metadata.
#include <unistd.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <limits>

#include "common/image/exr.h"
#include "common/image/png.h"
#include "tests/fuzz/fuzz_support.h"

namespace {

// A folder of this process's own, removed at exit.
const std::string& scratch_dir() {
  static const std::string dir = [] {
    std::string pattern =
        (std::filesystem::temp_directory_path() / "isotrace-fuzz-XXXXXX").string();
    if (!::mkdtemp(pattern.data())) isotrace::fuzz::finding("cannot make a scratch folder");
    return pattern;
  }();
  static const struct Cleanup {
    ~Cleanup() {
      std::error_code ignored;
      std::filesystem::remove_all(dir, ignored);
    }
  } cleanup;
  return dir;
}

float pixel_value(unsigned pattern, std::size_t k) {
  static const float kValues[] = {0.0f,
                                  0.5f,
                                  1.0f,
                                  -1.0f,
                                  1e30f,
                                  -0.0f,
                                  std::numeric_limits<float>::infinity(),
                                  -std::numeric_limits<float>::infinity(),
                                  std::numeric_limits<float>::quiet_NaN(),
                                  1e-40f,
                                  2.0f,
                                  0.25f};
  return kValues[(pattern + 7 * k) % (sizeof kValues / sizeof kValues[0])];
}

bool same_bits(const std::vector<float>& a, const std::vector<float>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(float)) == 0;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace isotrace;
  if (size < 3) return 0;
  Frame frame(1 + data[0] % 8, 1 + data[1] % 8);
  const unsigned pattern = data[2];
  for (std::size_t k = 0; k < frame.rgba.size(); ++k) frame.rgba[k] = pixel_value(pattern, k);
  for (std::size_t k = 0; k < frame.pixel_count(); ++k) {
    frame.z[k] = pixel_value(pattern + 1, k);
    frame.nx[k] = pixel_value(pattern + 2, k);
    frame.steps[k] = std::uint32_t(pattern * 2654435761u + k);
    frame.invalid[k] = std::uint32_t(k % 2);
  }
  const std::string_view text = fuzz::as_text(data + 3, size - 3);
  for (std::size_t start = 0; start < text.size();) {
    std::size_t end = text.find('\n', start);
    if (end == std::string_view::npos) end = text.size();
    const std::string_view line = text.substr(start, end - start);
    const std::size_t eq = line.find('=');
    if (eq != std::string_view::npos)
      frame.metadata[std::string(line.substr(0, eq))] = std::string(line.substr(eq + 1));
    start = end + 1;
  }

  const std::string exr = scratch_dir() + "/frame.exr";
  std::error_code ignored;
  std::filesystem::remove(exr, ignored);
  bool written = false;
  try {
    write_exr(frame, exr);
    written = true;
  } catch (const Error& e) {
    if (e.where().file != exr) fuzz::finding("EXR error names another file: " + e.format());
    if (std::filesystem::exists(exr)) fuzz::finding("a failed EXR write left a file behind");
  }
  if (written) {
    Frame back;
    try {
      back = read_exr(exr);
    } catch (const Error& e) {
      fuzz::finding("a written EXR does not read back: " + e.format());
    }
    if (back.width != frame.width || back.height != frame.height)
      fuzz::finding("EXR size changed on the way");
    if (!same_bits(back.rgba, frame.rgba) || !same_bits(back.z, frame.z) ||
        !same_bits(back.nx, frame.nx) || back.steps != frame.steps || back.invalid != frame.invalid)
      fuzz::finding("EXR pixels changed on the way");
    if (back.metadata != frame.metadata) {
      std::string diff;
      for (const auto& [key, value] : frame.metadata) {
        auto it = back.metadata.find(key);
        if (it == back.metadata.end())
          diff += " lost key of " + std::to_string(key.size()) + " bytes;";
        else if (it->second != value)
          diff += " changed value of " + std::to_string(value.size()) + " bytes;";
      }
      fuzz::finding("EXR metadata changed on the way:" + diff);
    }
  }

  const std::string png = scratch_dir() + "/frame.png";
  try {
    write_png(frame, png);
    const Rgb8Image back = read_png_rgb8(png);
    if (back.pixels != srgb_preview(frame).pixels) fuzz::finding("PNG pixels changed on the way");
  } catch (const Error& e) {
    fuzz::finding("PNG of a valid frame failed: " + e.format());
  }
  return 0;
}
