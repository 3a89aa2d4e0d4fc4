// The counting frame on the cpu path (CpuRenderOptions::count_samples_only; Frame's
// kStepsOfSamples): its steps are the interval test's samples alone, every other channel is the
// plain frame's (the march is the same), and the samples are a part of the evaluations, all of
// them where nothing else is evaluated: a sign-test ray that misses takes samples only, and a
// ray that hits also refines. The floor prices samples by this frame (counted_work.h).
#include <gtest/gtest.h>

#include <cstring>
#include <string>

#include "common/cpu/cpu_path.h"
#include "common/march/method_names.h"
#include "common/scene/scene_loader.h"
#include "tests/support/scene_files.h"

namespace isotrace {
namespace {

Plan plan_of(const std::string& scene, IntervalTest test, Refiner refine) {
  Scene s = load_scene((test_support::source_root() / "scenes" / (scene + ".toml")).string());
  s.image = {48, 27};
  s.march.test = test;
  s.march.refine = refine;
  return make_plan(s);
}

Frame render(const Plan& plan, bool count_samples_only) {
  CpuRenderOptions o;
  o.threads = 2;
  o.count_samples_only = count_samples_only;
  return CpuPath(o).render(plan, {}).frame;
}

bool same_bits(const std::vector<float>& a, const std::vector<float>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(float)) == 0;
}

struct Totals {
  double evaluations = 0, samples = 0;
  size_t hits = 0;
};

// The counting frame of `plan` against its plain frame: every channel but the steps bit for
// bit, the steps a part of the evaluations at each pixel. Returns the totals.
Totals compare(const Plan& plan) {
  const Frame plain = render(plan, false), counting = render(plan, true);
  EXPECT_EQ(counting.metadata.at(kStepsKey), kStepsOfSamples);
  EXPECT_EQ(plain.metadata.count(kStepsKey), 0u) << "a plain frame says nothing of its steps";
  EXPECT_TRUE(same_bits(plain.rgba, counting.rgba));
  EXPECT_TRUE(same_bits(plain.z, counting.z));
  EXPECT_TRUE(same_bits(plain.nx, counting.nx) && same_bits(plain.ny, counting.ny) &&
              same_bits(plain.nz, counting.nz));
  EXPECT_EQ(plain.invalid, counting.invalid);
  EXPECT_EQ(plain.uncertain, counting.uncertain);
  EXPECT_EQ(plain.splits, counting.splits);
  Totals t;
  size_t more = 0;
  for (size_t k = 0; k < plain.pixel_count(); ++k) {
    more += counting.steps[k] > plain.steps[k];
    t.evaluations += plain.steps[k];
    t.samples += counting.steps[k];
    t.hits += plain.hit(k);
  }
  EXPECT_EQ(more, 0u) << "pixels with more samples than evaluations";
  return t;
}

TEST(SampleCount, ASignTestRayThatMissesTakesSamplesOnlyAndOneThatHitsAlsoRefines) {
  const Plan plan = plan_of("poster/torus", IntervalTest::sign, Refiner::bisection);
  const Frame plain = render(plan, false), counting = render(plan, true);
  size_t misses = 0, hits = 0;
  for (size_t k = 0; k < plain.pixel_count(); ++k) {
    if (plain.hit(k)) {
      ++hits;
      // A sign change, then bisection to the tolerance: at least one evaluation more.
      EXPECT_LT(counting.steps[k], plain.steps[k]) << "pixel " << k;
    } else {
      ++misses;
      EXPECT_EQ(counting.steps[k], plain.steps[k]) << "pixel " << k;
    }
  }
  EXPECT_GT(misses, 0u);
  EXPECT_GT(hits, plain.pixel_count() / 10);
  compare(plan);
}

// Every interval test (its extensions over a segment, its ray polynomial, its distance steps
// are not samples) and the refiner that reads the slope: the counting frame is the plain one
// but for the steps, and the samples are a proper part of the evaluations.
TEST(SampleCount, EveryTestAndRefinerCountsItsSamplesApartAndMarchesTheSame) {
  for (IntervalTest test :
       {IntervalTest::sign, IntervalTest::taylor, IntervalTest::interval, IntervalTest::affine,
        IntervalTest::lipschitz, IntervalTest::amp, IntervalTest::descartes}) {
    SCOPED_TRACE(std::string(name_of(test)));
    const Totals t = compare(plan_of("poster/torus", test, Refiner::ridders));
    EXPECT_GT(t.hits, 0u);
    EXPECT_GT(t.samples, 0);
    EXPECT_LT(t.samples, t.evaluations);
  }
  const Totals newton = compare(plan_of("poster/blobby", IntervalTest::taylor, Refiner::newton));
  EXPECT_LT(newton.samples, newton.evaluations);
}

// Shadow rays sample as primary rays do, and samples of several rays a pixel add up.
TEST(SampleCount, ShadowRaysAndSupersamplesAreCountedToo) {
  const Totals shadows =
      compare(plan_of("examples/rounded-cube-shadows", IntervalTest::taylor, Refiner::ridders));
  EXPECT_GT(shadows.samples, 0);
  Scene s = load_scene((test_support::source_root() / "scenes/poster/torus.toml").string());
  s.image = {24, 14};
  const Plan one = make_plan(s);
  s.image.samples = 4;
  const Plan four = make_plan(s);
  double samples_one = 0, samples_four = 0;
  for (std::uint32_t n : render(one, true).steps) samples_one += n;
  for (std::uint32_t n : render(four, true).steps) samples_four += n;
  EXPECT_GT(samples_four, 3 * samples_one) << "four rays a pixel sample about four times over";
  compare(four);
}

}  // namespace
}  // namespace isotrace
