#include "compare/paths/path_table.h"

#include <algorithm>

#include "common/cpu/cpu_path.h"
#include "common/error.h"
#include "common/reference/reference_path.h"
#include "shader_path/glsl_path.h"
#ifdef ISOTRACE_HAVE_CUDA
#include "compare/paths/cuda_options.h"
#include "cuda_path/cuda_path.h"
#include "cuda_path/device_peaks_query.h"
#endif

namespace isotrace {
namespace {

gl::Backend backend_of(const PathOptions& options) {
  auto backend = gl::parse_backend(options.gl);
  if (!backend)
    throw Error("unknown GL back end '" + options.gl + "' (auto, egl, osmesa)", {}, "--gl");
  return *backend;
}

std::optional<std::string> always_available(const PathOptions&) {
  return std::nullopt;
}

// Every path marches in either precision (--precision; common/codegen/target.h). What the
// GLSL paths lack in double (transcendental functions, the interval tests other than sign and
// taylor, a context without fp64) depends on the scene and the context, so it is refused when
// the program is printed or the context is asked (common/codegen/dialect_glsl.cpp), by name.
std::optional<std::string> gl_unavailable(const PathOptions& options) {
  return glsl_unavailable_reason(backend_of(options), options.device);
}

std::optional<std::string> cuda_unavailable(const PathOptions& options) {
#ifdef ISOTRACE_HAVE_CUDA
  if (auto why = cuda::CudaPath::unavailable_reason()) return why;
  return cuda::device_missing(std::max(options.device, 0));
#else
  return std::string("this build has no CUDA path (NVRTC or cuda.h not found at configure time)");
#endif
}

std::unique_ptr<Path> make_cpu(const PathOptions& options) {
  CpuRenderOptions o;
  o.double_precision = options.precision == codegen::Precision::f64;
  o.channels = options.channels;
  o.count_samples_only = options.count_samples_only;
  o.progress = options.row_progress;
  return std::make_unique<CpuPath>(o);
}

std::unique_ptr<Path> make_reference(const PathOptions& options) {
  return std::make_unique<ReferencePath>(ReferenceOptions{}, options.channels);
}

GlslPathOptions glsl_options(glsl::Variant variant, const PathOptions& options) {
  GlslPathOptions o;
  o.variant = variant;
  o.backend = backend_of(options);
  o.specialize = options.specialize;
  o.precision = options.precision;
  o.device = options.device;
  o.channels = options.channels;
  o.count_samples_only = options.count_samples_only;
  const auto group = glsl::parse_compute_group(options.gl_workgroup);
  if (!group)
    throw Error("--gl-workgroup: expected WIDTHxHEIGHT with at most 1024 invocations, got '" +
                    options.gl_workgroup + "'",
                {}, "--gl-workgroup");
  o.group = *group;
  return o;
}

std::unique_ptr<Path> make_glsl(const PathOptions& options) {
  return std::make_unique<GlslPath>(glsl_options(glsl::Variant::fragment, options));
}

std::unique_ptr<Path> make_glsl_compute(const PathOptions& options) {
  return std::make_unique<GlslPath>(glsl_options(glsl::Variant::compute, options));
}

std::unique_ptr<Path> make_cuda([[maybe_unused]] const PathOptions& options) {
#ifdef ISOTRACE_HAVE_CUDA
  return std::make_unique<cuda::CudaPath>(cuda_options_of(options));
#else
  throw Error("cuda: unavailable (this build has no CUDA path)", {}, "--path");
#endif
}

// In the order of ISOTRACE_PATHS (checked in path_entries()).
const PathEntry kEntries[] = {
    {PathId::cpu, always_available, make_cpu},
    {PathId::glsl, gl_unavailable, make_glsl},
    {PathId::glsl_compute, gl_unavailable, make_glsl_compute},
    {PathId::cuda, cuda_unavailable, make_cuda},
    {PathId::reference, always_available, make_reference},
};

const PathEntry* entry_named(const std::string& name) {
  const std::optional<PathId> id = parse_path_id(name);
  if (!id) return nullptr;
  for (const PathEntry& e : kEntries)
    if (e.id == *id) return &e;
  return nullptr;
}

}  // namespace

std::span<const PathEntry> path_entries() {
  static const bool in_table_order = [] {
    const std::span<const PathInfo> infos = path_infos();
    if (infos.size() != std::size(kEntries)) return false;
    for (size_t i = 0; i < infos.size(); ++i)
      if (infos[i].id != kEntries[i].id) return false;
    return true;
  }();
  if (!in_table_order)
    throw std::logic_error("compare/paths/path_table.cpp lacks an entry of ISOTRACE_PATHS");
  return kEntries;
}

std::vector<std::string> known_paths() {
  std::vector<std::string> out;
  for (const PathEntry& e : path_entries()) out.push_back(path_name(e.id));
  return out;
}

std::optional<std::string> unavailable_reason(const std::string& name, const PathOptions& options) {
  const PathEntry* e = entry_named(name);
  if (!e) return "unknown path '" + name + "' (known: " + path_name_list() + ")";
  return e->unavailable(options);
}

std::unique_ptr<Path> make_path(const std::string& name, const PathOptions& options) {
  if (auto why = unavailable_reason(name, options))
    throw Error(name + ": unavailable (" + *why + ")", {}, "--path");
  return entry_named(name)->make(options);
}

DevicePeaksOrWhy device_peaks([[maybe_unused]] const PathOptions& options) {
#ifdef ISOTRACE_HAVE_CUDA
  return cuda::read_device_peaks(std::max(options.device, 0));
#else
  return {std::nullopt, "this build has no CUDA path, which reads the card's peaks"};
#endif
}

PathRegistry path_table_registry() {
  PathRegistry r;
  r.known = known_paths;
  r.unavailable = unavailable_reason;
  r.make = make_path;
  r.device_peaks = device_peaks;
  return r;
}

}  // namespace isotrace
