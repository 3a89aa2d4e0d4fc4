// The static findings of common/diagnose: what `isotrace check` says of a scene that is valid
// but will render nothing, before anything renders.
#include <gtest/gtest.h>

#include <filesystem>

#include "common/diagnose/findings.h"
#include "tests/diagnose/scene_text.h"

namespace isotrace {
namespace {

using testing_scenes::implicit_plan;

std::vector<std::string> causes(const std::vector<Warning>& warnings) {
  std::vector<std::string> out;
  for (const Warning& w : warnings) out.push_back(w.cause);
  return out;
}

using Causes = std::vector<std::string>;

TEST(PlanWarnings, AConstantInfinityIsNowhereFiniteAndPointsAtTheSurfacesF) {
  const std::vector<Warning> w = plan_warnings(implicit_plan("1/0"));
  ASSERT_EQ(causes(w), Causes{"f-not-finite"});
  EXPECT_EQ(w[0].key, "surface[0].f");
  EXPECT_EQ(w[0].where.file, "s.toml");
  EXPECT_GT(w[0].where.line, 0);
  EXPECT_NE(w[0].message.find("f is infinite at every one of"), std::string::npos) << w[0].message;
}

TEST(PlanWarnings, ZeroOverZeroIsNaNEverywhere) {
  const std::vector<Warning> w = plan_warnings(implicit_plan("0/0"));
  ASSERT_EQ(causes(w), Causes{"f-not-finite"});
  EXPECT_NE(w[0].message.find("f is NaN at every one of"), std::string::npos) << w[0].message;
}

TEST(PlanWarnings, NaNOnlyOnPartOfTheBoundsIsNoWarning) {
  // sqrt of a negative number is NaN on half of the bounds: the other half still renders.
  EXPECT_TRUE(plan_warnings(implicit_plan("sqrt(x) - 0.5")).empty());
}

TEST(PlanWarnings, AParameterBeyondFloatIsNamedAndMakesFInfinite) {
  const std::vector<Warning> w =
      plan_warnings(implicit_plan("x^2+y^2+z^2-R", "[params]\nR = 1e308\n"));
  ASSERT_EQ(causes(w), (Causes{"param-not-float", "f-not-finite"}));
  EXPECT_EQ(w[0].key, "params.R");
  EXPECT_NE(w[0].message.find("1e+308 is beyond float's range"), std::string::npos) << w[0].message;
}

TEST(PlanWarnings, AProductOfFloatParametersThatOverflowsIsFoundBySampling) {
  const std::vector<Warning> w =
      plan_warnings(implicit_plan("x^2+y^2+z^2-R*R", "[params]\nR = 1e30\n"));
  EXPECT_EQ(causes(w), Causes{"f-not-finite"});
}

TEST(PlanWarnings, AStepThatIsZeroInFloatCannotAdvance) {
  const std::vector<Warning> w =
      plan_warnings(implicit_plan("x^2+y^2+z^2-1", "[march]\nstep = 1e-300\n"));
  ASSERT_EQ(causes(w), Causes{"step-not-float"});
  EXPECT_EQ(w[0].key, "march.step");
}

TEST(PlanWarnings, AStepBelowFloatResolutionAtTheBoundsStallsTheMarch) {
  // The bounds lie about 3.2 to 6.2 from the eye, where half an ulp of float is about 2.4e-7.
  const std::vector<Warning> w =
      plan_warnings(implicit_plan("x^2+y^2+z^2-1", "[march]\nstep = 1e-9\n"));
  EXPECT_EQ(causes(w), Causes{"step-below-resolution"});
}

TEST(PlanWarnings, MaxStepsOfAShortStepCannotCrossTheBounds) {
  const std::vector<Warning> w =
      plan_warnings(implicit_plan("x^2+y^2+z^2-1", "[march]\nstep = 1e-4\n"));
  ASSERT_EQ(causes(w), Causes{"march-cannot-cross"});
  EXPECT_NE(w[0].message.find("a step of at least 0.000732422 or max_steps of at least 30000"),
            std::string::npos)
      << w[0].message;
  // Enough steps, the same step: no warning.
  EXPECT_TRUE(
      plan_warnings(implicit_plan("x^2+y^2+z^2-1", "[march]\nstep = 1e-4\nmax_steps = 30000\n"))
          .empty());
}

TEST(PlanWarnings, ABoxIsJudgedByItsDiagonal) {
  // A 2 x 2 x 2 box is 3.46 across its diagonal: 3000 steps of 1e-3 do not cross it, 4096 do.
  const std::string box = "min = [-1.0, -1.0, -1.0], max = [1.0, 1.0, 1.0]";
  EXPECT_EQ(causes(plan_warnings(
                implicit_plan("x^2+y^2+z^2-1", "[march]\nstep = 1e-3\nmax_steps = 3000\n", box))),
            Causes{"march-cannot-cross"});
  EXPECT_TRUE(plan_warnings(implicit_plan("x^2+y^2+z^2-1", "[march]\nstep = 1e-3\n", box)).empty());
}

TEST(PlanWarnings, TestsThatChooseTheirOwnStepAreNotJudgedByTheFixedOne) {
  for (const char* test : {"lipschitz", "amp"}) {
    const std::string march = std::string("[march]\nstep = 1e-4\ntest = \"") + test + "\"\n";
    EXPECT_TRUE(march_warnings(implicit_plan("x^2+y^2+z^2-1", march)).empty()) << test;
  }
}

TEST(PlanWarnings, NoSceneOfTheRepositoryHasAWarning) {
  // The sampling and the march checks must not cry wolf on the scenes people render.
  size_t scenes = 0;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(
           std::string(ISOTRACE_SOURCE_DIR) + "/scenes")) {
    if (entry.path().extension() != ".toml") continue;
    ++scenes;
    const Plan plan = make_plan(load_scene(entry.path().string()));
    for (const Warning& w : plan_warnings(plan)) ADD_FAILURE() << w.format();
  }
  EXPECT_GE(scenes, 15u);
}

}  // namespace
}  // namespace isotrace
