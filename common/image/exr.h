// Frames as multi-channel OpenEXR (docs/design.md "Images"): R G B A Z N.X N.Y N.Z as 32-bit
// float, steps, invalid, uncertain and splits as 32-bit unsigned int, ZIP compression
// (lossless, so a read-back frame equals the written one bit for bit). Every Frame::metadata entry
// becomes a string attribute named "isotrace/<key>", so the scene, the path and every march option
// travel with the picture; the prefix keeps our keys clear of OpenEXR's own ("name", "type",
// "version", ...).
#pragma once

#include <string>

#include "common/image/frame.h"

namespace isotrace {

inline constexpr const char* kExrMetadataPrefix = "isotrace/";

// Written atomically (common/image/atomic_file.h). Throws isotrace::Error naming `path`.
void write_exr(const Frame& frame, const std::string& path);

// Reads any EXR with at least R, G, B. A channel the file lacks gets the value a renderer
// would assume: A = 1 (opaque), Z = +inf (no hit), normals and the counts 0. Channels
// stored as half or float are converted by OpenEXR. Metadata comes back from the
// "isotrace/" string attributes, prefix removed. Throws isotrace::Error naming `path`.
Frame read_exr(const std::string& path);

}  // namespace isotrace
