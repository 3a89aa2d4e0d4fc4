#include "compare/cli/flags.h"

#include <CLI/CLI.hpp>

#include "common/codegen/target.h"
#include "common/march/method_names.h"
#include "common/size_text.h"
#include "compare/cli/number_flags.h"
#include "compare/harness/bench_matrix.h"
#include "shader_path/glsl_emitter.h"

namespace isotrace {

Overrides MarchFlags::resolved() const {
  Overrides o = overrides;
  if (!size.empty()) {
    const ImageSize s = parse_image_size(size, "--size");
    o.width = s.width;
    o.height = s.height;
  }
  return o;
}

void add_march_flags(CLI::App& cmd, MarchFlags& flags, bool with_size) {
  if (with_size)
    cmd.add_option("--size", flags.size, "image size, WIDTHxHEIGHT (overrides [image])");
  // Checked with the scene's own image.samples rule (apply_overrides), so both say the same.
  // The viewer takes it too: its window sets the size, not the rays per pixel.
  cmd.add_option("--samples", flags.overrides.samples,
                 "rays per pixel, n x n in a fixed rotated grid: 1, 4, 9, ..., 64 "
                 "(overrides image.samples)")
      ->check(whole_number_from(1));
  cmd.add_option("--step", flags.overrides.step, "marching step in t (overrides march.step)")
      ->check(positive_number());
  cmd.add_option("--test", flags.overrides.test, "interval test")
      ->check(CLI::IsMember(interval_test_names()));
  cmd.add_option("--refine", flags.overrides.refine, "root refiner")
      ->check(CLI::IsMember(refiner_names()));
  cmd.add_option("--tolerance", flags.overrides.tolerance, "final bracket width in t")
      ->check(positive_number());
  cmd.add_option("--frame", flags.overrides.frame,
                 "where implicit surfaces are evaluated: local (relative to the centre of "
                 "their bounds, the default) or global (as written; overrides march.frame)")
      ->check(CLI::IsMember(surface_frame_names()));
}

void add_method_list_flags(CLI::App& cmd, std::vector<std::string>& tests,
                           std::vector<std::string>& refiners, std::vector<double>& steps,
                           const std::string& default_note) {
  cmd.add_option("--tests", tests, "interval tests (default: " + default_note + ")")
      ->delimiter(',')
      ->check(CLI::IsMember(interval_test_names()));
  cmd.add_option("--refiners", refiners, "refiners (default: " + default_note + ")")
      ->delimiter(',')
      ->check(CLI::IsMember(refiner_names()));
  cmd.add_option("--steps", steps, "marching steps (default: " + default_note + ")")
      ->delimiter(',')
      ->check(positive_number());
}

void add_path_flags(CLI::App& cmd, PathOptions& options, bool gl_backend) {
  cmd.add_option_function<std::string>(
         "--specialize",
         [&options](const std::string& text) {
           options.specialize = *codegen::parse_specialization(text);
         },
         "GPU paths: runtime (scene values and parameters read at run time) or constants "
         "(compiled in); default " +
             std::string(codegen::name_of(options.specialize)))
      ->check(CLI::IsMember(codegen::specialization_names()));
  if (gl_backend)
    cmd.add_option("--gl", options.gl, "GL context for glsl paths")
        ->check(CLI::IsMember({"auto", "egl", "osmesa"}));
  cmd.add_option("--gl-workgroup", options.gl_workgroup,
                 "glsl-compute: work-group size WIDTHxHEIGHT, at most 1024 invocations")
      ->check(CLI::Validator(
          [](std::string& text) -> std::string {
            return glsl::parse_compute_group(text)
                       ? ""
                       : "expected WIDTHxHEIGHT with at most 1024 invocations, got " + text;
          },
          "WxH"))
      ->capture_default_str();
  cmd.add_option("--cuda-block", options.cuda_block,
                 "cuda: thread block WIDTHxHEIGHT, at most 1024 threads; warps are 32 threads "
                 "of a row of the block")
      ->check(CLI::Validator(
          [](std::string& text) -> std::string {
            return parse_group_size(text)
                       ? ""
                       : "expected WIDTHxHEIGHT with at most 1024 threads, got " + text;
          },
          "WxH"))
      ->capture_default_str();
  CLI::Option* math =
      cmd.add_option_function<std::string>(
             "--cuda-math",
             [&options](const std::string& text) {
               options.cuda_math = *codegen::parse_cuda_math(text);
             },
             "cuda: precise (no FMA contraction, IEEE division and square root), fmad (NVRTC's "
             "default) or fast (--use_fast_math); default " +
                 std::string(codegen::name_of(options.cuda_math)))
          ->check(CLI::IsMember(codegen::cuda_math_names()));
  cmd.add_option_function<std::string>(
         "--cuda-libm",
         [&options](const std::string& text) {
           options.cuda_libm = *codegen::parse_cuda_libm(text);
         },
         "cuda: the large precise functions (sin, cos, tan, pow, atan2) as one out-of-line copy "
         "each (outline: a smaller kernel) or inlined at every call as NVRTC does (inline); "
         "exp, log, atan, asin, acos are inlined either way; no effect under fast math; "
         "default " +
             std::string(codegen::name_of(options.cuda_libm)))
      ->check(CLI::IsMember(codegen::cuda_libm_names()));
  cmd.add_option("--cuda-occupancy", options.cuda_occupancy,
                 "cuda: the warps an SM should hold at least (1 to " +
                     std::to_string(codegen::kMaxCudaOccupancyWarps) +
                     "): the kernel asks for "
                     "enough resident blocks and ptxas caps its registers to fit, spilling if it "
                     "must; 0 leaves the registers to ptxas; default " +
                     std::to_string(options.cuda_occupancy))
      ->check(CLI::Range(0, codegen::kMaxCudaOccupancyWarps));
  cmd.add_flag_callback(
         "--fast-math", [&options]() { options.cuda_math = codegen::CudaMath::fast; },
         "cuda: the same as --cuda-math fast")
      ->excludes(math);
  cmd.add_option("--device", options.device,
                 "GPU paths: the GPU by CUDA ordinal; cuda opens it, EGL takes the device on it "
                 "(default: CUDA device 0, EGL's first that works)")
      ->check(whole_number_from(0));
  cmd.add_flag("--no-cache", options.no_cache, "cuda: bypass the module cache");
  // The viewer (no GL back end to choose) always shows the full set's colour: no --channels.
  if (gl_backend)
    cmd.add_option_function<std::string>(
           "--channels",
           [&options](const std::string& text) { options.channels = *parse_channel_set(text); },
           "every path: the channels a frame writes: full (colour, Z, normal, counters; 48 "
           "bytes a pixel), display (8-bit RGBA; 4) or depth (Z, +inf for a miss; 4); "
           "default full")
        ->check(CLI::IsMember(channel_set_names()));
  cmd.add_option_function<std::string>(
         "--precision",
         [&options](const std::string& text) {
           options.precision = *codegen::parse_precision(text);
         },
         "the scalar of the march: float or double (every path; GLSL refuses, by name, what it "
         "lacks in double: sin and the other transcendentals, tests other than sign and "
         "taylor); default float")
      ->check(CLI::IsMember(codegen::precision_names()));
}

void refuse_accuracy_without_depth(const PathOptions& options, bool accuracy) {
  if (!accuracy || options.channels != ChannelSet::display) return;
  throw Error(
      "accuracy needs Z and the hit mask, which --channels display does not write "
      "(8-bit colour alone): use --channels full or depth, or --no-accuracy",
      {}, "--channels");
}

void add_arithmetic_flags(CLI::App& cmd, std::vector<codegen::Precision>& precisions,
                          std::string& frame) {
  cmd.add_option_function<std::vector<std::string>>(
         "--precisions",
         [&precisions](const std::vector<std::string>& names) {
           precisions.clear();
           for (const std::string& n : names) precisions.push_back(*codegen::parse_precision(n));
         },
         "run the matrix once per scalar, e.g. float,double (a cell a path cannot run in "
         "double is listed as refused, with the reason)")
      ->delimiter(',')
      ->check(CLI::IsMember(codegen::precision_names()));
  cmd.add_option("--frame", frame,
                 "where implicit surfaces are evaluated: local or global (overrides march.frame)")
      ->check(CLI::IsMember(surface_frame_names()));
}

void add_frame_flags(CLI::App& cmd, int& warmup, int& frames) {
  cmd.add_option("--warmup", warmup, "frames rendered and dropped")
      ->check(whole_number_from(0))
      ->capture_default_str();
  cmd.add_option("--frames", frames, "frames timed")
      ->check(whole_number_from(1))
      ->capture_default_str();
}

void add_summary_flags(CLI::App& cmd, SummaryFlags& flags) {
  cmd.add_flag("-q,--quiet", flags.quiet,
               "no progress bar (there is none either when stderr is not a terminal)");
  cmd.add_flag("--json", flags.json,
               "print the summary as one JSON object (the files written, the headline figures)");
}

}  // namespace isotrace
