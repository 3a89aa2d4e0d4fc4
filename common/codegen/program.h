// One plan's GPU program, described once and printed in either dialect (docs/design.md
// "Generated programs"). The description says what the program holds, not how a language
// spells it:
//   - its data: the scene (core::SceneData) and the parameters, with their layout, read at run
//     time or compiled in as the specialisation policy says (common/codegen/target.h);
//   - the generated functions of each implicit surface (f, f with df/dt, grad f);
//   - the dispatch over surface indices that the marching core calls, with one fallback;
//   - which parts of the marching core it needs (interval test, refiner, shadow rays, the
//     split stack's depth);
//   - the entry point: fragment shader, compute shader or CUDA kernel, with its group size.
// print_program() turns it into source text through the target's Dialect; neither the GLSL
// nor the CUDA path builds any scaffolding of its own.
#pragma once

#include <cstddef>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "common/codegen/data_layout.h"
#include "common/codegen/program_text.h"
#include "common/codegen/target.h"
#include "common/image/channel_set.h"
#include "common/march/extra_rays.h"
#include "common/march/methods.h"
#include "common/march/scene_data.h"
#include "common/plan.h"

namespace isotrace::codegen {

struct ProgramOptions {
  Target target = Target::glsl_compute;
  Specialization specialize = kDefaultSpecialization;
  // The compute shader's work group, or the CUDA kernel's thread block; the fragment shader
  // has none. 8 x 8: a warp covers an 8 x 4 tile of pixels whose rays march alike, so fewer
  // lanes idle at divergent loop exits than with a 32 x 1 row.
  int group_x = 8, group_y = 8;
  bool highlight_invalid = false;  // or the plan's own Shading::highlight_invalid
  // The scalar of the march (--precision): the data's reals, the generated functions, the
  // literals and the core's instantiation (CUDA) or its twin's types (GLSL) are all of it.
  Precision precision = Precision::f32;
  // The channels the entry point writes (--channels; common/image/channel_set.h): `full`
  // prints the entry templates as they are, another set its own outputs (channel_outputs.h).
  ChannelSet channels = ChannelSet::full;
  // The steps output counts the march's samples alone (ISOTRACE_COUNT_SAMPLES_ONLY; Frame's
  // kStepsOfSamples): the counting frame of the floor. Off, the program is what it always was.
  bool count_samples_only = false;
};

// The parts of the marching core the program needs.
struct CoreSelection {
  IntervalTest test = IntervalTest::taylor;
  Refiner refine = Refiner::ridders;
  bool df_dt = false;          // the test or the refiner reads the derivative along the ray
  bool samples_df_dt = false;  // the march's samples carry it: the test reads it
  bool range = false;          // the test reads the interval extension of f over a segment
  bool affine = false;         // the test reads the affine extension of f over a segment
  bool slope_range = false;    // the test reads the interval extension of df/dt
  bool ray_poly = false;       // the test reads f along the ray as a polynomial in t
  bool fixed_step = true;      // every step of the march is the plan's fixed step
  bool shadows = false;        // shadow rays are traced: the scene asks for them and has lights
  int split_depth = 0;         // the split stack's capacity: the plan's max_split
  // Samples or secondary rays (Plan::needs_extra_rays). Without them the program is what it
  // was before they existed, byte for byte (tests/codegen/emitted_source_test.cpp): no extra
  // data, no extra code.
  bool extra_rays = false;
  int bounce_depth = 0;  // the bounce stack's capacity less one: max_bounces, or 0
};

struct SurfaceFunctions {
  int index = 0;  // into Plan::surfaces: the k the dispatch switches on
  const PlannedSurface* surface = nullptr;
};

struct GpuProgram {
  ProgramOptions options;
  std::string scene_name, scene_path;
  // Every option of the plan (Plan::options()), and which of them the text compiles in.
  std::vector<std::pair<std::string, std::string>> compiled_in, at_run_time;
  // The data: types and values (common/codegen/program_data.h). `scene` is the float
  // SceneData, for its counts and flags; scene_value holds the values in the program's
  // precision (made from core::SceneData<double> for a double program, not from `scene`).
  core::SceneData<float> scene{};
  DataValue scene_value;
  DataTypeRef params_type;  // null: the plan has no parameters
  DataValue params_value;
  std::vector<std::string> param_names;
  std::vector<SurfaceFunctions> surfaces;  // implicit surfaces, in scene order
  CoreSelection core;
  // core.extra_rays only: the samples and secondary rays (core::ExtraRaysData; its value in
  // the program's precision).
  core::ExtraRaysData<float> extra_rays{};
  DataValue extra_rays_value;
};

// Throws isotrace::Error against the scene when the plan exceeds the core's fixed limits.
// `plan` must outlive the description (it points at the plan's surfaces).
GpuProgram describe_program(const Plan& plan, const ProgramOptions& options);

// The program's source in its target's dialect. Throws isotrace::Error naming the surface
// (file:line:column of its `f`) when a surface's code cannot be generated.
ProgramText print_program(const GpuProgram& program);

// The GLSL that print_program writes for data types of `precision` (every real of the type in
// that precision): a type's name, a member's declaration ("TYPE NAME[N];"), and the
// declarations of the records `t` holds (itself included), each after those it holds, skipping
// those named in `done` and adding the rest. For code that declares blocks of its own in the
// product's words (tests/glsl/std140_probe.h).
std::string glsl_type_name(const DataType& t, Precision precision);
std::string glsl_member(const DataField& f, Precision precision);
void glsl_declare_records(const DataType& t, Precision precision, std::set<std::string>& done,
                          std::string& out);

// Why `target` cannot have `plan`'s program in `precision`, in the words a render would throw
// (GLSL in double: a transcendental function, an interval test its twin has in float only), or
// nullopt. Prints the program to find out; for bench and check, which list a refusal instead
// of failing a row.
std::optional<std::string> precision_refusal(const Plan& plan, Target target, Precision precision);

// The bytes of the run-time data for a program specialised on `runtime`:
//   GLSL: the std140 uniform block IsoData { ParamData params; ExtraRaysData rays;
//         SceneData sc; } (binding 0), params without parameters and rays without extra rays;
//         sc last, since its lights end it (scene_data.h says why);
//   CUDA: core::SceneData<R> for the __constant__ symbol `sc`, ParamData for `params` and
//         core::ExtraRaysData<R> for `rays`, R the program's precision.
std::vector<std::byte> glsl_uniform_block(const GpuProgram& program);
// The type those GLSL bytes are laid out from (std140): what a driver's offsets are checked
// against before the bytes are uploaded (shader_path/gl_program.cpp).
DataTypeRef glsl_uniform_block_type(const GpuProgram& program);
std::vector<std::byte> cuda_scene_bytes(const GpuProgram& program);
std::vector<std::byte> cuda_param_bytes(const GpuProgram& program);       // empty: no parameters
std::vector<std::byte> cuda_extra_rays_bytes(const GpuProgram& program);  // empty: none

// Names shared by the printed program and the host code that feeds and launches it.
inline constexpr const char* kSceneSymbol = "sc";        // SceneData, in either language
inline constexpr const char* kParamsSymbol = "params";   // ParamData, in either language
inline constexpr const char* kExtraRaysSymbol = "rays";  // ExtraRaysData, in either language
inline constexpr const char* kUniformBlock = "IsoData";  // GLSL: the run-time block
inline constexpr int kUniformBlockBinding = 0;
inline constexpr const char* kKernelName = "isotrace_render";  // CUDA: the extern "C" kernel

}  // namespace isotrace::codegen
