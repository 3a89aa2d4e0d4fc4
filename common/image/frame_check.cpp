#include "common/image/frame_check.h"

#include "common/error.h"

namespace isotrace {

namespace {

template <typename T>
void check_channel(const std::vector<T>& v, size_t n, const char* name, const std::string& file) {
  if (!v.empty() && v.size() != n) {
    throw Error("frame channel '" + std::string(name) + "' holds " + std::to_string(v.size()) +
                    " values, expected " + std::to_string(n) + " (one a pixel) or none",
                {file});
  }
}

}  // namespace

void check_frame_buffers(const Frame& frame, const std::string& file) {
  if (frame.width <= 0 || frame.height <= 0) {
    throw Error("frame has no pixels (" + std::to_string(frame.width) + "x" +
                    std::to_string(frame.height) + ")",
                {file});
  }
  const size_t n = frame.pixel_count();
  // Colour is absent only in a frame of the depth set (channel_set.h).
  if (!frame.rgba.empty() && frame.rgba.size() != 4 * n) {
    throw Error("frame colour holds " + std::to_string(frame.rgba.size()) + " floats, expected " +
                    std::to_string(4 * n) + " (RGBA for " + std::to_string(frame.width) + "x" +
                    std::to_string(frame.height) + ") or none",
                {file});
  }
  check_channel(frame.z, n, "Z", file);
  check_channel(frame.nx, n, "N.X", file);
  check_channel(frame.ny, n, "N.Y", file);
  check_channel(frame.nz, n, "N.Z", file);
  check_channel(frame.steps, n, "steps", file);
  check_channel(frame.invalid, n, "invalid", file);
  check_channel(frame.uncertain, n, "uncertain", file);
  check_channel(frame.splits, n, "splits", file);
}

}  // namespace isotrace
