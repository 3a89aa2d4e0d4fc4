// Whether a path's GPU time is the cost of its frame: a figure that means
// nothing is printed as "n/a" with this reason, and the wall time is read instead. One rule,
// read by compare's summary, report.md, report.html and report.json, and by bench's rows.
#pragma once

#include <string>

namespace isotrace {

// Empty when the GPU clock of `path` on `device` brackets the frame's work; else why not, as
// one sentence a report can print beside "n/a".
//
// Known case: the fragment path (glsl) on Mesa's llvmpipe. Measured on this project's CI
// machine: its timer queries give 0.05 ms for a 1280x720 frame whose wall time is 65 ms, while
// the compute path's bracket 90 % of its wall time. llvmpipe bins the draw and runs the
// fragment work at the flush, after the second timestamp, so the query times the binning.
std::string gpu_time_not_meaningful(const std::string& path, const std::string& device);

}  // namespace isotrace
