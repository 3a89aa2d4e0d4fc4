// The agreement of a GLSL frame with the cpu path's, in the three figures issue 4 limits:
// hit-mask mismatches (share of pixels), median |dZ| on common hits, RGB PSNR. Printed so that
// the CI log states the numbers reached, not only that they passed.
#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "compare/frame_diff.h"

namespace isotrace::glsl_test {

// The limits (issue 4 asks for 0.1 %, 1e-4 and 40 dB). The depth limit is tightened to what
// float marching reaches with tolerance 1e-5; the others stay as asked because llvmpipe's
// sin/cos are approximations of their own and a silhouette pixel can flip either way.
struct Limits {
  double hit_mismatch_share = 1e-3;
  double median_dz = 1e-5;
  double psnr_db = 40.0;
};

inline void expect_agreement(const Frame& cpu, const Frame& gl, const std::string& what,
                             const Limits& limits = {}) {
  ASSERT_EQ(gl.width, cpu.width) << what;
  ASSERT_EQ(gl.height, cpu.height) << what;
  const FrameDiff d = diff_frames(cpu, gl);
  const double median_dz = d.abs_dz.n > 0 ? d.abs_dz.p50 : 0.0;
  const double max_dz = d.abs_dz.n > 0 ? d.abs_dz.max : 0.0;
  const double psnr = d.colour_identical() ? INFINITY : d.psnr_db;
  std::printf(
      "%s: hits cpu %zu gl %zu, mismatches %zu (%.4f %%), median |dZ| %.3g, max |dZ| %.3g, "
      "PSNR %.2f dB, RGB max %.3g, invalid-count mismatches %zu\n",
      what.c_str(), d.hits_a, d.hits_b, d.hit_mismatches, 100.0 * d.hit_mismatch_share,
      median_dz, max_dz, psnr, d.rgb_max_abs, d.invalid_mismatches);
  EXPECT_GT(d.hits_a, 0u) << what << ": the cpu frame hits nothing, so nothing is compared";
  EXPECT_LE(d.hit_mismatch_share, limits.hit_mismatch_share) << what;
  EXPECT_LE(median_dz, limits.median_dz) << what;
  EXPECT_GE(psnr, limits.psnr_db) << what;
}

}  // namespace isotrace::glsl_test
