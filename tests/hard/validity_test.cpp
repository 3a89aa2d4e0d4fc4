// Hard cases where f changes sign without a root, or is not defined at all: a pole, a jump,
// NaN domains. The marcher must flag a bracket that closes on no root (docs/design.md "Marching":
// |f| grows at a pole, stays put at a jump), never shade it, and march on; a NaN must never
// reach the picture, nor hide a root beside it. Every method on the cpu path against the
// certified reference.
#include <gtest/gtest.h>

#include <cmath>

#include "common/march/geometry.h"
#include "tests/hard/hard_case.h"

namespace isotrace::test {
namespace {

constexpr int kWidth = 120, kHeight = 68;

const Method kAllMethods[] = {sign_bisection(), sign_ridders(), taylor_bisection(),
                              taylor_ridders()};

// Every hit is the reference's first root: nothing invented, nothing later.
void expect_only_first_roots(const Measured& r) {
  EXPECT_EQ(r.accuracy.false_hits, 0u);
  EXPECT_EQ(r.accuracy.early_hits, 0u);
  EXPECT_EQ(r.accuracy.wrong_roots, 0u);
  EXPECT_EQ(r.accuracy.invalid_shaded, 0u);
}

// f = 1/(|p|^2 - 1) + 2: a sign change at the unit sphere with no root; the roots are at
// |p| = sqrt(1/2).
TEST(HardCase, PoleIsFlaggedInvalidOnEveryRayThatCrossesItAndNeverShaded) {
  const HardCase c("scenes/hard/pole.toml", kWidth, kHeight);
  // Where each ray meets the pole: twice when it misses the inner sphere, once (the entry)
  // when the inner sphere's root ends the march.
  size_t crossing = 0, poles_before_root = 0;
  std::vector<bool> crosses(c.pixels(), false);
  for (size_t k = 0; k < c.pixels(); ++k) {
    const core::Ray<double> ray = c.ray(k);
    const double b = core::dot(ray.origin, ray.dir);
    if (b * b - (core::dot(ray.origin, ray.origin) - 1.0) <= 0) continue;
    crosses[k] = true;
    ++crossing;
    poles_before_root += c.reference_at(k).status == RootStatus::root ? 1 : 2;
  }
  ASSERT_GT(crossing, c.pixels() / 10);
  for (const Method& m : kAllMethods) {
    const Measured r = c.measure(m);
    expect_only_first_roots(r);
    EXPECT_EQ(r.accuracy.missed_roots, 0u) << "marching goes on past the pole to the root";
    // Flagged on (nearly) every ray that crosses the pole -- a ray that only grazes the unit
    // sphere may cross it inside one step -- and on no other.
    size_t flagged_elsewhere = 0;
    for (size_t k = 0; k < c.pixels(); ++k) flagged_elsewhere += r.frame.invalid[k] && !crosses[k];
    EXPECT_EQ(flagged_elsewhere, 0u);
    EXPECT_LE(r.accuracy.invalid_flagged, crossing);
    EXPECT_GE(r.accuracy.invalid_flagged, crossing - crossing / 100);
    EXPECT_LE(r.accuracy.invalid_roots, poles_before_root);
    EXPECT_GE(r.accuracy.invalid_roots, poles_before_root - poles_before_root / 100);
  }
}

// f = y - floor(2x)/2 - 1/4: across each riser x = k/2 f jumps by 1/2.
TEST(HardCase, JumpIsFlaggedInvalidAtEveryRiserBeforeTheFirstRootAndNeverShaded) {
  const HardCase c("scenes/hard/jump.toml", kWidth, kHeight);
  const Bounds& box = c.scene().surfaces[0].bounds;
  // The risers each ray crosses before its first root where f changes sign across the jump
  // (the ray passes between the tread below and the tread above).
  std::vector<unsigned> jumps(c.pixels(), 0);
  size_t rays_with_jumps = 0;
  for (size_t k = 0; k < c.pixels(); ++k) {
    const core::Ray<double> ray = c.ray(k);
    const core::Span<double> span =
        core::clip_box(ray.origin, ray.dir, core::Vec3d{box.min[0], box.min[1], box.min[2]},
                       core::Vec3d{box.max[0], box.max[1], box.max[2]});
    for (int riser = -2; riser <= 2 && ray.dir.x != 0; ++riser) {
      const double t = (riser / 2.0 - ray.origin.x) / ray.dir.x;
      if (!(t > span.t0 && t < span.t1) || t >= c.reference_at(k).t) continue;
      const double y = ray.origin.y + t * ray.dir.y;
      jumps[k] += (y - (riser - 1) / 2.0 - 0.25 < 0) != (y - riser / 2.0 - 0.25 < 0);
    }
    rays_with_jumps += jumps[k] > 0;
  }
  ASSERT_GT(rays_with_jumps, c.pixels() / 20);
  for (const Method& m : kAllMethods) {
    const Measured r = c.measure(m);
    expect_only_first_roots(r);
    EXPECT_EQ(r.accuracy.missed_roots, 0u) << "marching goes on past the jump to the tread";
    size_t disagree = 0;
    for (size_t k = 0; k < c.pixels(); ++k) disagree += r.frame.invalid[k] != jumps[k];
    EXPECT_LE(disagree, rays_with_jumps / 100) << "one invalid root per jump crossed";
  }
}

// f = sqrt(x) + sqrt(y) + sqrt(z) - 1.2 is NaN outside the positive octant.
TEST(HardCase, NoMethodShadesTheNanDomainAndAStepIntoItNoLongerHidesTheRootBeforeIt) {
  const HardCase c("scenes/hard/nan-domain.toml", kWidth, kHeight);
  const size_t roots = c.reference_roots();
  ASSERT_GT(roots, c.pixels() / 50);
  EXPECT_EQ(c.uncertain(), 0u) << "undefined points are never roots: the reference certifies";
  for (const Method& m : kAllMethods) {
    const Measured r = c.measure(m);
    expect_only_first_roots(r);
    EXPECT_EQ(r.accuracy.invalid_flagged, 0u) << "the march ends on the patch before any NaN";
    size_t non_finite = 0;
    for (size_t k = 0; k < c.pixels(); ++k) {
      for (int ch = 0; ch < 4; ++ch) non_finite += !std::isfinite(r.frame.rgba[4 * k + size_t(ch)]);
      if (r.frame.hit(k))
        non_finite += !std::isfinite(r.frame.z[k]) + !std::isfinite(r.frame.nx[k]) +
                      !std::isfinite(r.frame.ny[k]) + !std::isfinite(r.frame.nz[k]);
    }
    EXPECT_EQ(non_finite, 0u) << "no NaN in any colour, depth or normal";
  }
  // A step from f > 0 straight into the NaN shows no sign change (a NaN is "not negative").
  // Such a step is now searched towards the domain boundary (march_core.h, search_domain_edge),
  // where the f < 0 layer behind the patch lies: at every step the sign test finds the patch
  // as the Taylor test does. Before, it missed every ray whose layer was thinner than the step:
  // at 0.3 all of them (the thickest is about 0.25), and still some at 0.03.
  for (double step : {0.3, 0.1, 0.03}) {
    for (const Method& m : {sign_bisection(step), taylor_bisection(step)}) {
      const Measured r = c.measure(m);
      EXPECT_LE(r.accuracy.missed_roots, roots / 200) << step;  // seen: 1 of 352
      expect_only_first_roots(r);
    }
  }
}

}  // namespace
}  // namespace isotrace::test
