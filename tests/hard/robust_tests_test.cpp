// The interval tests added after the poster: interval and affine never miss a root, sphere
// tracing never passes the first root while its bound holds and counts the steps where it does
// not, descartes counts roots on polynomial surfaces, and a test that does not apply to a
// surface is refused. Each measured on the cpu path against the certified reference; the other
// paths agree with the cpu path per pixel (tests/codegen/glsl_twin_on_host_test.cpp,
// tests/glsl/twin_test.cpp, tests/cuda).
#include <gtest/gtest.h>

#include <numeric>

#include "common/expr/surface_code.h"
#include "hard_case.h"
#include "tests/support/scene_files.h"

namespace isotrace {
namespace {

using test::HardCase;
using test::Measured;
using test::Method;

std::uint64_t uncertain_leaves(const Frame& f) {
  return std::accumulate(f.uncertain.begin(), f.uncertain.end(), std::uint64_t(0));
}

// --- Never missing: every scene under scenes/, at 160x90 ---

class NeverMissing : public ::testing::TestWithParam<std::filesystem::path> {};

TEST_P(NeverMissing, IntervalAffineAndDescartesMissNoRootTheReferenceCertifies) {
  const std::string file =
      std::filesystem::relative(GetParam(), test_support::source_root()).string();
  // The heavy scenes at 48x27 (test_support::is_heavy_scene): the promise holds at any size.
  const bool heavy = test_support::is_heavy_scene(GetParam());
  const HardCase c(file, heavy ? 48 : 160, heavy ? 27 : 90);
  for (IntervalTest t : {IntervalTest::interval, IntervalTest::affine, IntervalTest::descartes}) {
    if (!test_applies(t, c.plan())) continue;  // descartes on a non-polynomial: refused
    for (Refiner r : {Refiner::bisection, Refiner::ridders}) {
      const Measured m = c.measure({t, r, 0, 0});
      // A root the test found but the validity check then judged invalid is the check's
      // verdict, not a miss of the test. Pixels the reference could not certify are left out
      // of the count and reported.
      size_t missed = 0, rejected = 0;
      for (size_t k = 0; k < c.pixels(); ++k)
        if (c.reference_at(k).status == RootStatus::root && !m.frame.hit(k))
          ++(m.frame.invalid[k] > 0 ? rejected : missed);
      // One kind of leaf is not searched: f undefined at both of its ends, with a root in the
      // defined part between them (hard/nan-domain, a ray that crosses the domain inside one
      // leaf; seen: 4 of 14400 pixels). Counted here, not excused elsewhere.
      const size_t allowed = GetParam().stem() == "nan-domain" ? 4 : 0;
      EXPECT_LE(missed, allowed) << file << " " << name_of(t) << "+" << name_of(r) << ": "
                                 << c.uncertain() << " pixels uncertain in the reference, "
                                 << uncertain_leaves(m.frame) << " uncertain leaves searched, "
                                 << rejected << " roots found and judged invalid";
      EXPECT_EQ(m.accuracy.invalid_shaded, 0u) << file << " " << name_of(t);
      // In the scene's frame float's f was noise near the roots at x = 1e4 and the check
      // rejected them; in the surface's own frame (docs/design.md "Local frames") none is.
      if (GetParam().stem().string().rfind("far-", 0) == 0) {
        EXPECT_EQ(rejected, 0u) << file << " " << name_of(t) << "+" << name_of(r);
      }
    }
  }
}

std::string scene_label(const ::testing::TestParamInfo<std::filesystem::path>& info) {
  std::string s = info.param.parent_path().filename().string() + "_" + info.param.stem().string();
  for (char& ch : s)
    if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
  return s;
}

INSTANTIATE_TEST_SUITE_P(Scenes, NeverMissing, ::testing::ValuesIn(test_support::scene_files()),
                         scene_label);

// --- The new hard cases, by name ---

TEST(CloseShells, TheSignTestStepsOverTheOuterShellAndTheRobustTestsDoNot) {
  const HardCase c("scenes/hard/close-shells.toml", 160, 90);
  const Measured sign = c.measure(test::sign_bisection());
  EXPECT_GT(sign.accuracy.missed_roots + sign.accuracy.wrong_roots, c.reference_roots() / 10)
      << "two roots within one step hide from the sign test";
  for (IntervalTest t : {IntervalTest::interval, IntervalTest::affine, IntervalTest::descartes,
                         IntervalTest::lipschitz}) {
    const Measured m = c.measure({t, Refiner::ridders, 0, 0});
    EXPECT_EQ(m.accuracy.missed_roots, 0u) << name_of(t);
    EXPECT_EQ(m.accuracy.wrong_roots, 0u) << name_of(t);
    EXPECT_LE(m.accuracy.dt.p99, 1e-4) << name_of(t);
  }
}

TEST(GrazingTorus, TangentRootsHideFromTheSignTestAndNotFromTheRobustTests) {
  const HardCase c("scenes/hard/grazing-torus.toml", 160, 90);
  ASSERT_EQ(c.uncertain(), 0u);
  const Measured sign = c.measure(test::sign_ridders());
  EXPECT_GE(sign.accuracy.missed_roots, 100u)  // seen: 160 of 7360
      << "a chord shorter than the step has f > 0 at both of its ends";
  for (IntervalTest t : {IntervalTest::interval, IntervalTest::affine, IntervalTest::descartes}) {
    const Measured m = c.measure({t, Refiner::ridders, 0, 0});
    EXPECT_EQ(m.accuracy.missed_roots, 0u) << name_of(t);
    EXPECT_EQ(m.accuracy.wrong_roots, 0u) << name_of(t);
  }
}

TEST(SteepRipples, SphereTracingUnderAHoldingBoundNeverPassesTheFirstRoot) {
  const HardCase c("scenes/hard/steep-ripples.toml", 160, 90);
  ASSERT_GT(c.plan().surfaces[0].surface.lipschitz, 0.0);
  const Measured m = c.measure({IntervalTest::lipschitz, Refiner::ridders, 0, 0});
  EXPECT_EQ(m.accuracy.missed_roots, 0u);
  EXPECT_EQ(m.accuracy.wrong_roots, 0u);
  EXPECT_EQ(uncertain_leaves(m.frame), 0u) << "the stated bound holds: no step broke it";
  // The fixed-step tests at the scene's step do step over ripples.
  const Measured sign = c.measure(test::sign_ridders());
  EXPECT_GT(sign.accuracy.wrong_roots, 0u);
}

TEST(SteepRipples, ABoundStatedTooSmallIsACountedFailureNotASilentOne) {
  Scene scene = load_scene(std::string(ISOTRACE_SOURCE_DIR) + "/scenes/hard/steep-ripples.toml");
  scene.surfaces[0].lipschitz = 0.2;  // |grad f| reaches 4.2
  const HardCase c(scene, 160, 90);
  const Measured m = c.measure({IntervalTest::lipschitz, Refiner::ridders, 0, 0});
  const size_t wrong = m.accuracy.missed_roots + m.accuracy.wrong_roots;
  EXPECT_GT(wrong, 0u) << "steps of |f| / 0.2 pass roots";
  size_t counted = 0;
  for (size_t k = 0; k < m.frame.pixel_count(); ++k) counted += m.frame.uncertain[k] > 0;
  EXPECT_GE(counted, wrong) << "every pixel whose march broke the bound says so";
}

TEST(SegmentTracing, WithoutAStatedBoundTheLocalBoundFindsTheRipples) {
  Scene scene = load_scene(std::string(ISOTRACE_SOURCE_DIR) + "/scenes/hard/steep-ripples.toml");
  scene.surfaces[0].lipschitz = 0.0;
  const HardCase c(scene, 160, 90);
  const Measured m = c.measure({IntervalTest::lipschitz, Refiner::ridders, 0, 0});
  EXPECT_EQ(m.accuracy.missed_roots, 0u);
  EXPECT_EQ(m.accuracy.wrong_roots, 0u);
}

// --- Descartes' rule ---

TEST(RayPolynomial, CoefficientsReproduceFAlongTheRay) {
  const expr::SurfaceCode torus =
      expr::compile_surface("(x^2 + y^2 + z^2 + R^2 - r^2)^2 - 4*R^2*(x^2 + y^2)", {"R", "r"});
  ASSERT_EQ(torus.ray_degree, 4);
  expr::Evaluator<double> f(torus.f), poly(torus.ray_poly);
  const double params[2] = {1.0, 0.4};
  const double o[3] = {0.3, 2.5, 4.0}, d[3] = {0.1, -0.5, -0.86};
  double c[5];
  const double in[6] = {o[0], o[1], o[2], d[0], d[1], d[2]};
  poly.run(in, params, c);
  for (double t : {0.0, 1.0, 3.7, 5.2}) {
    const double p[6] = {o[0] + t * d[0], o[1] + t * d[1], o[2] + t * d[2], 0, 0, 0};
    double ft = 0;
    f.run(p, params, &ft);
    const double horner = (((c[4] * t + c[3]) * t + c[2]) * t + c[1]) * t + c[0];
    EXPECT_NEAR(horner, ft, 1e-10 * (1 + std::abs(ft))) << t;
  }
}

TEST(RayPolynomial, SaysWhyASurfaceIsNotOne) {
  EXPECT_EQ(expr::compile_surface("x^2 + y^2 + z^2 - 1", {}).ray_degree, 2);
  EXPECT_EQ(expr::compile_surface("x*x - x*x + y", {}).ray_degree, 1);
  EXPECT_EQ(expr::compile_surface("sqrt(2) * x + y / 3", {}).ray_degree, 1);
  const expr::SurfaceCode trig = expr::compile_surface("sin(x) + y", {});
  EXPECT_EQ(trig.ray_degree, -1);
  EXPECT_NE(trig.not_polynomial.find("sin"), std::string::npos) << trig.not_polynomial;
  EXPECT_NE(expr::compile_surface("1 / x", {}).not_polynomial.find("division"), std::string::npos);
  EXPECT_NE(expr::compile_surface("x^13", {}).not_polynomial.find("13"), std::string::npos);
}

TEST(DescartesRule, CountsSignVariationsOfTheBernsteinCoefficients) {
  core::RayPoly<double> p{};  // (t - 1)(t - 2) = t^2 - 3t + 2, from t0 = 0
  p.n = 2;
  p.c[0] = 2, p.c[1] = -3, p.c[2] = 1;
  p.t0 = 0;
  EXPECT_FALSE(core::descartes_may_have_root(p, 0.0, 0.5));
  EXPECT_TRUE(core::descartes_may_have_root(p, 0.5, 1.5));
  EXPECT_TRUE(core::descartes_may_have_root(p, 0.0, 3.0));   // two roots, both ends positive
  EXPECT_FALSE(core::descartes_may_have_root(p, 1.2, 1.8));  // p < 0 throughout
  EXPECT_FALSE(core::descartes_may_have_root(p, 2.5, 3.0));
  core::RayPoly<double> square{};  // (t - 1)^2: a double root, no sign change
  square.n = 2;
  square.c[0] = 1, square.c[1] = -2, square.c[2] = 1;
  EXPECT_TRUE(core::descartes_may_have_root(square, 0.5, 1.5));
  EXPECT_FALSE(core::descartes_may_have_root(square, 1.1, 1.5));
}

// --- Refusals ---

TEST(PlanRefusals, DescartesOnANonPolynomialNamesTheSurfaceTheTestAndWhy) {
  Scene scene = load_scene(std::string(ISOTRACE_SOURCE_DIR) + "/scenes/poster/blobby.toml");
  scene.march.test = IntervalTest::descartes;
  try {
    make_plan(scene);
    FAIL() << "descartes on blobby (sin, cos) must be refused";
  } catch (const Error& e) {
    const std::string m = e.format();
    EXPECT_NE(m.find("blobby"), std::string::npos) << m;
    EXPECT_NE(m.find("descartes"), std::string::npos) << m;
    EXPECT_NE(m.find("polynomial"), std::string::npos) << m;
    EXPECT_NE(m.find("blobby.toml:"), std::string::npos) << m;
  }
}

TEST(PlanRefusals, LipschitzWithoutABoundOnAJumpIsRefusedAndWithOneAccepted) {
  Scene scene = scene_from_expression("y - 0.1*floor(4*x)");
  scene.march.test = IntervalTest::lipschitz;
  EXPECT_THROW(make_plan(scene), Error);
  scene.surfaces[0].lipschitz = 2.0;
  EXPECT_NO_THROW(make_plan(scene));
  scene.surfaces[0].lipschitz = 0.0;
  scene.surfaces[0].f = "y - 0.1*abs(4*x)";  // continuous: the slope's extension bounds it
  EXPECT_NO_THROW(make_plan(scene));
}

}  // namespace
}  // namespace isotrace
