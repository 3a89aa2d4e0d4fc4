#include "shader_path/block_relocation.h"

#include <algorithm>
#include <cstring>

#include "common/error.h"

namespace isotrace::glsl {
namespace {

size_t leaf_bytes(codegen::DataType::Kind kind) {
  switch (kind) {
    case codegen::DataType::Kind::f32:
    case codegen::DataType::Kind::i32:
      return 4;
    case codegen::DataType::Kind::vec3:
      return 12;
    case codegen::DataType::Kind::f64:
      return 8;
    case codegen::DataType::Kind::dvec3:
      return 24;
    case codegen::DataType::Kind::record:
    case codegen::DataType::Kind::array:
      break;
  }
  throw Error("internal: a uniform block leaf that is a record or an array");
}

}  // namespace

BlockLayout block_layout(const codegen::DataType& block,
                         const std::function<long(const std::string& path)>& driver_offset,
                         size_t driver_block_size) {
  BlockLayout layout;
  layout.driver_size = driver_block_size;
  for (const codegen::LeafOffset& leaf :
       codegen::leaf_offsets(block, codegen::LayoutRule::std140)) {
    const long at = driver_offset(leaf.path);
    if (at < 0) continue;
    BlockMove m{leaf.path, leaf.offset, size_t(at), leaf_bytes(leaf.kind)};
    layout.moved += m.host != m.driver;
    layout.driver_size = std::max(layout.driver_size, m.driver + m.bytes);
    layout.members.push_back(std::move(m));
  }
  if (layout.identity()) return layout;
  // Where the driver's reading would have two members share bytes, no copy serves both.
  std::vector<const BlockMove*> by_driver;
  for (const BlockMove& m : layout.members) by_driver.push_back(&m);
  std::sort(by_driver.begin(), by_driver.end(),
            [](const BlockMove* a, const BlockMove* b) { return a->driver < b->driver; });
  for (size_t i = 1; i < by_driver.size(); ++i)
    if (by_driver[i]->driver < by_driver[i - 1]->driver + by_driver[i - 1]->bytes)
      throw Error("the GL driver places uniform block members " + by_driver[i - 1]->path +
                  " (byte " + std::to_string(by_driver[i - 1]->driver) + ") and " +
                  by_driver[i]->path + " (byte " + std::to_string(by_driver[i]->driver) +
                  ") on the same bytes; no upload can serve both");
  if (driver_block_size != 0 && layout.driver_size > driver_block_size)
    throw Error("the GL driver places uniform block member " + by_driver.back()->path +
                " past the end of its " + std::to_string(driver_block_size) + "-byte block");
  return layout;
}

std::vector<std::byte> relocate(const std::vector<std::byte>& host, const BlockLayout& layout) {
  if (layout.identity()) return host;
  std::vector<std::byte> out(layout.driver_size, std::byte{0});
  for (const BlockMove& m : layout.members) {
    if (m.host + m.bytes > host.size())
      throw Error("internal: uniform block member " + m.path + " beyond the host's packing");
    std::memcpy(out.data() + m.driver, host.data() + m.host, m.bytes);
  }
  return out;
}

}  // namespace isotrace::glsl
