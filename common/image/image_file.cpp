#include "common/image/image_file.h"

#include <algorithm>
#include <cctype>
#include <filesystem>

#include "common/error.h"
#include "common/image/exr.h"
#include "common/image/png.h"

namespace isotrace {

void write_image(const Frame& frame, const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return char(std::tolower(c)); });
  if (ext == ".exr") return write_exr(frame, path);
  if (ext == ".png") return write_png(frame, path);
  const std::string what = ext.empty() ? "no file extension" : "unknown image format '" + ext + "'";
  throw Error(what + ": expected .exr (all channels) or .png (preview)", {path});
}

}  // namespace isotrace
