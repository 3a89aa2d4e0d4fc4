// The agreement of a GLSL frame with the cpu path's, in the three figures the agreement limits
// bound: hit-mask mismatches (share of pixels), median |dZ| on common hits, RGB PSNR. Printed so
// that the CI log states the numbers reached, not only that they passed.
#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "compare/harness/frame_diff.h"

namespace isotrace::glsl_test {

// The agreement limits: 0.1 % of pixels, median |dZ| 1e-4, 40 dB. They hold for the
// NVIDIA driver, whose sin/cos are fast approximations, so a grazing ray may flip there.
struct Limits {
  double hit_mismatch_share = 1e-3;
  double median_dz = 1e-4;
  double psnr_db = 40.0;
  double invalid_mismatch_share = 1e-3;  // pixels whose count of invalid roots differs
  double evaluations_rel = 0.05;         // |total evaluations gl - cpu| / cpu
  double steps_mismatch_share = 1.0;     // pixels whose evaluation count differs
};

// On llvmpipe the shader's float arithmetic is the cpu path's, nearly to the bit (seen: no
// mismatched pixel, median |dZ| 0 to 1 ulp, PSNR > 118 dB on the poster scenes), so CI holds
// it much tighter; the margin is for another CPU's vector width and FMA use in LLVM.
inline Limits llvmpipe_limits() {
  Limits l;
  l.hit_mismatch_share = 1e-4;
  l.median_dz = 2e-6;
  l.psnr_db = 90.0;
  l.invalid_mismatch_share = 1e-4;
  l.evaluations_rel = 0.01;
  return l;
}

inline void expect_agreement(const Frame& cpu, const Frame& gl, const std::string& what,
                             const Limits& limits = {}) {
  ASSERT_EQ(gl.width, cpu.width) << what;
  ASSERT_EQ(gl.height, cpu.height) << what;
  const FrameDiff d = diff_frames(cpu, gl);
  const double median_dz = d.abs_dz.n > 0 ? d.abs_dz.p50 : 0.0;
  const double max_dz = d.abs_dz.n > 0 ? d.abs_dz.max : 0.0;
  const double psnr = d.colour_identical() ? INFINITY : d.psnr_db;
  // Evaluation counts: the same algorithm spends the same evaluations, pixel for pixel, unless
  // rounding sends a ray down another branch. Ridders' method is the sensitive part: an ulp in
  // f_m / s (GL drivers divide as a * (1 / b)) can cost or save one iteration on a pixel.
  size_t steps_differ = 0;
  double evals_cpu = 0, evals_gl = 0;
  for (size_t k = 0; k < cpu.pixel_count(); ++k) {
    steps_differ += cpu.steps[k] != gl.steps[k];
    evals_cpu += cpu.steps[k];
    evals_gl += gl.steps[k];
  }
  const double evals_rel = evals_cpu > 0 ? std::abs(evals_gl - evals_cpu) / evals_cpu : 0.0;
  std::printf(
      "%s: hits cpu %zu gl %zu, mismatches %zu (%.4f %%), median |dZ| %.3g, max |dZ| %.3g, "
      "PSNR %.2f dB, RGB max %.3g, invalid-count mismatches %zu, evaluations cpu %.0f gl %.0f "
      "(%.3f %% apart; per pixel differ on %zu)\n",
      what.c_str(), d.hits_a, d.hits_b, d.hit_mismatches, 100.0 * d.hit_mismatch_share, median_dz,
      max_dz, psnr, d.rgb_max_abs, d.invalid_mismatches, evals_cpu, evals_gl, 100.0 * evals_rel,
      steps_differ);
  EXPECT_GT(d.hits_a, 0u) << what << ": the cpu frame hits nothing, so nothing is compared";
  EXPECT_LE(d.hit_mismatch_share, limits.hit_mismatch_share) << what;
  EXPECT_LE(median_dz, limits.median_dz) << what;
  EXPECT_GE(psnr, limits.psnr_db) << what;
  EXPECT_LE(double(d.invalid_mismatches), limits.invalid_mismatch_share * double(d.pixels)) << what;
  EXPECT_LE(evals_rel, limits.evaluations_rel) << what;
  EXPECT_LE(double(steps_differ), limits.steps_mismatch_share * double(d.pixels)) << what;
}

}  // namespace isotrace::glsl_test
