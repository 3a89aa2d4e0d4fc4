#include "cuda_path/nvrtc_compiler.h"

#include <dlfcn.h>
#include <nvrtc.h>

#include <algorithm>
#include <atomic>
#include <mutex>
#include <regex>
#include <sstream>

#include "common/error.h"
#include "cuda_path/core_source.h"
#include "cuda_path/module_cache.h"

namespace isotrace::cuda {
namespace {

std::atomic<int> compile_count{0};

// Every NVRTC call goes through here: a failure names the call and NVRTC's reason.
void check_nvrtc(nvrtcResult result, const char* call) {
  if (result == NVRTC_SUCCESS) return;
  std::string message = std::string("NVRTC: ") + call + " failed: " + nvrtcGetErrorString(result);
  if (result == NVRTC_ERROR_BUILTIN_OPERATION_FAILURE)
    message += " (is libnvrtc-builtins.so on LD_LIBRARY_PATH or beside libnvrtc?)";
  throw Error(message, {}, "cuda");
}
#define ISOTRACE_NVRTC(call) check_nvrtc((call), #call)

// libnvrtc dlopens libnvrtc-builtins by its soname, searching neither our RUNPATH nor its own
// folder (docs/platform-notes.md "NVRTC"). Loading it first from libnvrtc's own folder makes that
// dlopen find the library already in the process, wherever the bundle or toolkit lives. If this
// fails, NVRTC's own search (LD_LIBRARY_PATH, ld.so.cache) still gets its chance.
void preload_nvrtc_builtins() {
  static std::once_flag once;
  std::call_once(once, [] {
    Dl_info info{};
    if (!dladdr(reinterpret_cast<void*>(&nvrtcVersion), &info) || !info.dli_fname) return;
    int major = 0, minor = 0;
    if (nvrtcVersion(&major, &minor) != NVRTC_SUCCESS) return;
    const std::filesystem::path dir = std::filesystem::path(info.dli_fname).parent_path();
    const std::string name =
        "libnvrtc-builtins.so." + std::to_string(major) + "." + std::to_string(minor);
    dlopen((dir / name).c_str(), RTLD_NOW | RTLD_GLOBAL);  // leaked on purpose: NVRTC keeps it
  });
}

// Owns one nvrtcProgram, so that every throw below releases it.
struct Program {
  nvrtcProgram handle = nullptr;
  Program() = default;
  Program(const Program&) = delete;
  Program& operator=(const Program&) = delete;
  ~Program() {
    if (handle) nvrtcDestroyProgram(&handle);
  }
};

std::string program_log(nvrtcProgram prog) {
  size_t size = 0;
  ISOTRACE_NVRTC(nvrtcGetProgramLogSize(prog, &size));
  std::string log(size, '\0');
  if (size > 0) ISOTRACE_NVRTC(nvrtcGetProgramLog(prog, log.data()));
  while (!log.empty() && (log.back() == '\0' || log.back() == '\n')) log.pop_back();
  return log;
}

// Line `line` (1-based) of `text`, or empty.
std::string line_of(std::string_view text, int line) {
  size_t begin = 0;
  for (int i = 1; i < line; ++i) {
    begin = text.find('\n', begin);
    if (begin == std::string_view::npos) return {};
    ++begin;
  }
  size_t end = text.find('\n', begin);
  return std::string(text.substr(begin, end == std::string_view::npos ? end : end - begin));
}

std::string trimmed(const std::string& s) {
  const size_t a = s.find_first_not_of(" \t");
  if (a == std::string::npos) return {};
  return s.substr(a, s.find_last_not_of(" \t") - a + 1);
}

// NVRTC's log, with every "file(LINE): error" followed by the numbered line it points at
// (generated code or the core's), so the user sees the code without opening anything. NVRTC
// usually echoes the line with a caret itself; then the number is added to its echo instead.
std::string quote_log(const std::string& log, const KernelSource& source) {
  static const std::regex located(R"(^(.+)\((\d+)\): (error|warning))");
  std::vector<std::string> lines;
  {
    std::istringstream in(log);
    std::string line;
    while (lines.size() < 400 && std::getline(in, line)) lines.push_back(line);  // bounded
  }
  std::string out;
  for (size_t n = 0; n < lines.size(); ++n) {
    out += "  " + lines[n] + "\n";
    std::smatch m;
    if (!std::regex_search(lines[n], m, located)) continue;
    const std::string file = m[1];
    const int number = std::stoi(m[2]);
    std::string text;
    if (file == source.file_name) {
      text = line_of(source.text, number);
    } else {
      for (const EmbeddedFile& f : core_source_files())
        if (file == f.name) text = line_of(f.view(), number);
    }
    if (trimmed(text).empty()) continue;
    const std::string numbered = "  " + std::to_string(number) + " | ";
    if (n + 1 < lines.size() && trimmed(lines[n + 1]) == trimmed(text)) {
      // NVRTC's echo and its caret line: prefix both so the caret stays under its column.
      out += numbered + lines[n + 1] + "\n";
      if (n + 2 < lines.size() && trimmed(lines[n + 2]) == "^") {
        out += std::string(numbered.size(), ' ') + lines[n + 2] + "\n";
        ++n;
      }
      ++n;
    } else {
      out += numbered + text + "\n";
    }
  }
  while (!out.empty() && out.back() == '\n') out.pop_back();
  return out;
}

// Creates and compiles `prog` from `source` under `nvrtc_args`; returns NVRTC's log. A compile
// error is an isotrace::Error against the scene quoting the offending generated lines.
std::string run_nvrtc(Program& prog, const KernelSource& source,
                      const std::vector<std::string>& nvrtc_args, const std::string& arch) {
  preload_nvrtc_builtins();
  std::vector<const char*> header_texts, header_names;
  for (const EmbeddedFile& f : core_source_files()) {
    header_texts.push_back(f.text);
    header_names.push_back(f.name);
  }
  ISOTRACE_NVRTC(nvrtcCreateProgram(&prog.handle, source.text.c_str(), source.file_name.c_str(),
                                    int(header_texts.size()), header_texts.data(),
                                    header_names.data()));
  std::vector<const char*> argv;
  for (const std::string& o : nvrtc_args) argv.push_back(o.c_str());
  ++compile_count;
  const nvrtcResult compiled = nvrtcCompileProgram(prog.handle, int(argv.size()), argv.data());
  std::string log = program_log(prog.handle);
  if (compiled == NVRTC_ERROR_COMPILATION)
    throw Error("NVRTC could not compile the generated CUDA kernel of scene '" + source.scene_name +
                    "' (" + arch + "):\n" + quote_log(log, source),
                {source.scene_path, 0, 0}, "cuda");
  ISOTRACE_NVRTC(compiled);
  return log;
}

}  // namespace

int nvrtc_compile_count() {
  return compile_count.load();
}

std::string nvrtc_version() {
  int major = 0, minor = 0;
  ISOTRACE_NVRTC(nvrtcVersion(&major, &minor));
  return std::to_string(major) + "." + std::to_string(minor);
}

std::vector<int> nvrtc_supported_archs() {
  int n = 0;
  ISOTRACE_NVRTC(nvrtcGetNumSupportedArchs(&n));
  std::vector<int> archs(size_t(n > 0 ? n : 0));
  if (n > 0) ISOTRACE_NVRTC(nvrtcGetSupportedArchs(archs.data()));
  return archs;
}

std::string arch_for(int cc_major, int cc_minor) {
  return "sm_" + std::to_string(cc_major) + std::to_string(cc_minor);
}

std::vector<std::string> nvrtc_options(const CompileOptions& options) {
  std::vector<std::string> o = {"--gpu-architecture=" + options.arch, "-std=c++17",
                                "-default-device"};
  switch (options.math) {
    case codegen::CudaMath::precise:
      o.insert(o.end(), {"--fmad=false", "--prec-div=true", "--prec-sqrt=true", "--ftz=false"});
      break;
    case codegen::CudaMath::fmad:
      break;
    case codegen::CudaMath::fast:
      o.push_back("--use_fast_math");
      break;
  }
  // Fast math's functions are SFU intrinsics: a call to an out-of-line copy would only cost.
  if (options.libm == codegen::CudaLibm::outline && options.math != codegen::CudaMath::fast)
    o.push_back("-DISOTRACE_OUTLINE_LIBM");
  if (options.min_blocks > 0)
    o.push_back("-DISOTRACE_MIN_BLOCKS=" + std::to_string(options.min_blocks));
  if (options.line_info) o.push_back("-lineinfo");
  // ptxas reports registers, stack frame and spills into the program log: what the bench keeps
  // of every kernel, and what CI checks for sm_90 (kernel_resources.h).
  o.push_back("-Xptxas=-v");
  // NVRTC 12.9+ keeps its own cache in the driver's compute cache where a driver is loaded (the
  // GPU host, not a machine without one), and a hit there returns the CUBIN with an empty log:
  // no ptxas report, so rows without registers. ModuleCache is the one cache of this path.
  o.push_back("--no-cache");
  return o;
}

std::string cache_key(const KernelSource& source, const CompileOptions& options) {
  std::vector<std::string_view> parts;
  const std::string version = nvrtc_version();
  const std::vector<std::string> opts = nvrtc_options(options);
  parts.push_back("isotrace-cuda-module-v1");
  parts.push_back(version);
  for (const std::string& o : opts) parts.push_back(o);
  // The precision, though the text says it too, so that no two precisions can ever share a
  // module; a part of a double module's key only, so a float key is what it was for its text.
  if (source.precision != codegen::Precision::f32)
    parts.push_back(codegen::name_of(source.precision));
  parts.push_back(source.file_name);
  parts.push_back(source.text);
  for (const EmbeddedFile& f : core_source_files()) {
    parts.push_back(f.name);
    parts.push_back(f.view());
  }
  return content_hash(parts);
}

CompiledKernel compile_kernel(const KernelSource& source, const CompileOptions& options) {
  // Check the architecture first: NVRTC's own message for a bad one is an opaque option error.
  const std::vector<int> archs = nvrtc_supported_archs();
  bool supported = false;
  std::string names;
  for (int a : archs) {
    supported |= options.arch == "sm_" + std::to_string(a);
    names += (names.empty() ? "sm_" : ", sm_") + std::to_string(a);
  }
  if (!supported)
    throw Error("NVRTC " + nvrtc_version() + " cannot target '" + options.arch +
                    "' (expected one of: " + names + ")",
                {}, "--arch");

  CompiledKernel result;
  result.options = nvrtc_options(options);
  result.cache_key = cache_key(source, options);
  const ModuleCache cache(options.cache_dir.empty() ? ModuleCache::default_directory()
                                                    : options.cache_dir);
  if (!options.no_cache) {
    if (auto cubin = cache.load(result.cache_key)) {
      result.cubin = std::move(*cubin);
      result.from_cache = true;
      if (auto log = cache.load_ptxas_log(result.cache_key))
        result.resources = parse_ptxas_log(*log, kKernelName);
      return result;
    }
  }

  Program prog;
  result.log = run_nvrtc(prog, source, result.options, options.arch);
  size_t size = 0;
  ISOTRACE_NVRTC(nvrtcGetCUBINSize(prog.handle, &size));
  if (size == 0)
    throw Error("NVRTC produced no CUBIN for '" + options.arch + "' (a virtual architecture?)", {},
                "--arch");
  result.cubin.resize(size);
  ISOTRACE_NVRTC(nvrtcGetCUBIN(prog.handle, result.cubin.data()));
  // ptxas ignores a minimum of blocks the architecture cannot hold (more blocks or threads an SM
  // than it has) with a warning only: refuse it, so that no run claims an occupancy it lacks.
  if (options.min_blocks > 0) {
    const size_t at = result.log.find("minnctapersm");
    if (at != std::string::npos) {
      const size_t begin = result.log.rfind('\n', at);
      const size_t end = result.log.find('\n', at);
      const size_t from = begin == std::string::npos ? 0 : begin + 1;
      const size_t count = end == std::string::npos ? std::string::npos : end - from;
      throw Error("--cuda-occupancy asks for " + std::to_string(options.min_blocks) +
                      " resident blocks an SM, more than " + options.arch +
                      " holds (fewer warps, or a larger --cuda-block); ptxas: " +
                      trimmed(result.log.substr(from, count)),
                  {}, "--cuda-occupancy");
    }
  }
  result.resources = parse_ptxas_log(result.log, kKernelName);
  if (!options.no_cache) {
    cache.store_ptxas_log(result.cache_key, result.log);
    cache.store(result.cache_key, result.cubin);
  }
  return result;
}

std::string kernel_ptx(const KernelSource& source, const CompileOptions& options) {
  if (options.arch.rfind("sm_", 0) != 0)
    throw Error("kernel_ptx: expected a real architecture sm_XX, got '" + options.arch + "'", {},
                "--arch");
  CompileOptions virtual_arch = options;
  virtual_arch.arch = "compute_" + options.arch.substr(3);
  std::vector<std::string> args = nvrtc_options(virtual_arch);
  args.erase(std::remove(args.begin(), args.end(), std::string("-Xptxas=-v")), args.end());
  Program prog;
  run_nvrtc(prog, source, args, virtual_arch.arch);
  size_t size = 0;
  ISOTRACE_NVRTC(nvrtcGetPTXSize(prog.handle, &size));
  std::string ptx(size, '\0');
  if (size > 0) ISOTRACE_NVRTC(nvrtcGetPTX(prog.handle, ptx.data()));
  while (!ptx.empty() && ptx.back() == '\0') ptx.pop_back();
  return ptx;
}

}  // namespace isotrace::cuda
