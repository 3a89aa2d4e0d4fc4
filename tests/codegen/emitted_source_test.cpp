// A scene that asks for neither secondary rays nor supersampling compiles to the program it
// compiled to before they existed: the text of every target, byte for byte, against
// tests/golden/emitted/, which the isotrace of commit 277858b (the last without them) printed
// with `isotrace check SCENE --emit PATH --specialize POLICY`, regenerated since by the changes
// meant to change every program (local frames; --precision, which spells the float programs'
// scalar real/real3 in GLSL and Real in CUDA: the same arithmetic, the same tokens once the
// #defines and aliases are read; the order of each function's statements, chosen since for few
// live values by common/expr/schedule.cpp: the same statements; the elementary functions spelled
// through the core's overloads in CUDA, core_sin for sinf). The files cover every entry
// point, both policies, parameters and shadow rays. A change to the marcher that is meant to
// change the programs regenerates them (scripts/regen-golden.sh), and the diff shows what
// changed; and a scene that does ask gets code that the plain one lacks.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "common/codegen/program.h"
#include "common/scene/scene_loader.h"
#include "tests/support/scene_files.h"

namespace isotrace::codegen {
namespace {

struct EmittedCase {
  std::string scene;  // relative to the repository root, as the golden's header names it
  std::string path;   // glsl, glsl-compute, cuda
  Specialization policy;
};

std::string golden_name(const EmittedCase& c) {
  const std::string stem = std::filesystem::path(c.scene).stem().string();
  return "tests/golden/emitted/" + stem + "." + c.path + "." + std::string(name_of(c.policy)) +
         ".txt";
}

Target target_of(const std::string& path) {
  if (path == "glsl") return Target::glsl_fragment;
  if (path == "glsl-compute") return Target::glsl_compute;
  return Target::cuda_kernel;
}

std::string program_text(const Plan& plan, const std::string& path, Specialization policy) {
  ProgramOptions options;
  options.target = target_of(path);
  options.specialize = policy;
  return print_program(describe_program(plan, options)).text();
}

// The first line where two texts part, for the failure message.
std::string first_difference(const std::string& a, const std::string& b) {
  std::istringstream sa(a), sb(b);
  std::string la, lb;
  for (int line = 1;; ++line) {
    const bool more_a = bool(std::getline(sa, la)), more_b = bool(std::getline(sb, lb));
    if (!more_a && !more_b) return "none";
    if (la != lb || more_a != more_b)
      return "line " + std::to_string(line) + ":\n  now:    " + (more_a ? la : "(end)") +
             "\n  golden: " + (more_b ? lb : "(end)");
  }
}

class EmittedSource : public ::testing::TestWithParam<EmittedCase> {};

TEST_P(EmittedSource, PlainSceneCompilesToTheProgramItHadBeforeExtraRays) {
  const EmittedCase& c = GetParam();
  const Plan plan = make_plan(load_scene(c.scene));
  ASSERT_FALSE(plan.needs_extra_rays()) << c.scene << " is meant to be a plain scene";
  std::ifstream in(golden_name(c), std::ios::binary);
  ASSERT_TRUE(in) << golden_name(c) << " is missing";
  std::stringstream golden;
  golden << in.rdbuf();
  const std::string now = program_text(plan, c.path, c.policy);
  EXPECT_TRUE(now == golden.str()) << golden_name(c) << " differs from the program printed now, "
                                   << first_difference(now, golden.str());
}

INSTANTIATE_TEST_SUITE_P(
    PlainScenes, EmittedSource,
    ::testing::Values(
        EmittedCase{"scenes/poster/torus.toml", "glsl", Specialization::runtime},
        EmittedCase{"scenes/poster/torus.toml", "glsl-compute", Specialization::constants},
        EmittedCase{"scenes/poster/torus.toml", "cuda", Specialization::runtime},
        EmittedCase{"scenes/poster/torus.toml", "cuda", Specialization::constants},
        EmittedCase{"scenes/poster/blobby.toml", "glsl-compute", Specialization::runtime},
        EmittedCase{"scenes/examples/rounded-cube-shadows.toml", "glsl-compute",
                    Specialization::runtime},
        EmittedCase{"scenes/examples/rounded-cube-shadows.toml", "cuda", Specialization::runtime}),
    [](const ::testing::TestParamInfo<EmittedCase>& info) {
      std::string n = std::filesystem::path(info.param.scene).stem().string() + "_" +
                      info.param.path + "_" + std::string(name_of(info.param.policy));
      for (char& ch : n)
        if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
      return n;
    });

// The other half: the same scene asking for a mirror or for samples gets the extra rays' code
// and data, and only then.
TEST(EmittedSource, AMirrorOrSamplesBringTheExtraRaysCodeAndData) {
  for (const std::string path : {"glsl", "glsl-compute", "cuda"}) {
    Scene scene = load_scene("scenes/poster/torus.toml");
    const std::string plain = program_text(make_plan(scene), path, Specialization::runtime);
    EXPECT_EQ(plain.find("render_pixel_rays"), std::string::npos) << path;
    EXPECT_EQ(plain.find("ExtraRaysData"), std::string::npos) << path;

    Scene mirror = scene;
    mirror.surfaces[0].material.reflect = 0.5;
    const std::string with_mirror = program_text(make_plan(mirror), path, Specialization::runtime);
    EXPECT_NE(with_mirror.find("render_pixel_rays"), std::string::npos) << path;
    EXPECT_NE(with_mirror.find("ExtraRaysData"), std::string::npos) << path;
    EXPECT_NE(with_mirror.find(path == "cuda" ? "ISOTRACE_BOUNCE_STACK_DEPTH 3"
                                              : "const int kBounceStackDepth = 3;"),
              std::string::npos)
        << path;

    Scene sampled = scene;
    sampled.image.samples = 4;
    const std::string with_samples =
        program_text(make_plan(sampled), path, Specialization::runtime);
    EXPECT_NE(with_samples.find("render_pixel_rays"), std::string::npos) << path;
    EXPECT_NE(with_samples.find(path == "cuda" ? "ISOTRACE_BOUNCE_STACK_DEPTH 0"
                                               : "const int kBounceStackDepth = 0;"),
              std::string::npos)
        << path;

    // A mirror that max_bounces = 0 forbids is no secondary ray: the plain program.
    mirror.shading.max_bounces = 0;
    EXPECT_TRUE(program_text(make_plan(mirror), path, Specialization::runtime) == plain) << path;
  }
}

}  // namespace
}  // namespace isotrace::codegen
