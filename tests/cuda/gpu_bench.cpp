// isotrace_gpu_bench: frame-time distributions of the GPU paths on the poster scenes, for the
// GPU host (scripts/gpu-run.sh runs it). A stand-in until `isotrace bench` exists: it renders
// through the same Path interface, drops warm-up frames, and prints median and std of the GPU
// time and of the wall time (readback included) per scene, size, path and CUDA math mode.
//
//   isotrace_gpu_bench [--sizes 1920x1080,3840x2160] [--paths
//   cuda,cuda-fast-math,glsl,glsl-compute]
//                      [--scenes DIR_OR_FILES] [--warmup 5] [--frames 30] [--tsv FILE]
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "common/stats/distribution.h"
#include "compare/paths/path_table.h"
#include "cuda_path/cuda_path.h"
#include "cuda_test_support.h"

namespace {

using namespace isotrace;

std::vector<std::string> split(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream in(s);
  for (std::string item; std::getline(in, item, ',');)
    if (!item.empty()) out.push_back(item);
  return out;
}

struct Args {
  std::vector<std::string> sizes = {"1920x1080", "3840x2160"};
  std::vector<std::string> paths = {"cuda", "cuda-fast-math", "glsl", "glsl-compute"};
  std::vector<std::string> scenes;
  int warmup = 5, frames = 30;
  std::string tsv;
};

Args parse(int argc, char** argv) {
  Args a;
  for (int i = 1; i < argc; ++i) {
    const std::string k = argv[i];
    if (i + 1 >= argc) throw Error("missing value after " + k, {}, k);
    const std::string v = argv[++i];
    if (k == "--sizes")
      a.sizes = split(v);
    else if (k == "--paths")
      a.paths = split(v);
    else if (k == "--scenes")
      a.scenes = split(v);
    else if (k == "--warmup")
      a.warmup = std::atoi(v.c_str());
    else if (k == "--frames")
      a.frames = std::atoi(v.c_str());
    else if (k == "--tsv")
      a.tsv = v;
    else
      throw Error("unknown option (expected --sizes, --paths, --scenes, --warmup, --frames, --tsv)",
                  {}, k);
  }
  if (a.scenes.empty())
    for (const char* s : {"torus", "blobby", "three-spheres"})
      a.scenes.push_back(
          (cuda_test::source_root() / "scenes/poster" / (std::string(s) + ".toml")).string());
  if (a.frames < 1) a.frames = 1;
  return a;
}

// "cuda-fast-math" is the cuda path with --use_fast_math; others go through the registry.
std::unique_ptr<Path> make_bench_path(const std::string& name, std::string& why) {
  if (name == "cuda" || name == "cuda-fast-math") {
    if (auto r = cuda::CudaPath::unavailable_reason()) {
      why = *r;
      return nullptr;
    }
    cuda::CudaOptions o;
    o.math = name == "cuda-fast-math" ? codegen::CudaMath::fast : codegen::CudaMath::fmad;
    return std::make_unique<cuda::CudaPath>(o);
  }
  PathOptions options;
  if (auto r = unavailable_reason(name, options)) {
    why = *r;
    return nullptr;
  }
  return make_path(name, options);
}

std::string fixed(double v, int digits = 3) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    const Args args = parse(argc, argv);
    std::ofstream tsv;
    if (!args.tsv.empty()) tsv.open(args.tsv);
    const std::string header =
        "scene\tsize\tpath\tdevice\tn\tgpu_median_ms\tgpu_std_ms\tgpu_p95_ms\twall_median_ms\twall_"
        "std_ms\tstatus";
    std::cout << header << "\n";
    if (tsv) tsv << header << "\n";
    for (const std::string& path_name : args.paths) {
      std::string why;
      std::unique_ptr<Path> path;
      try {
        path = make_bench_path(path_name, why);
      } catch (const Error& e) {
        why = e.format();
      }
      for (const std::string& scene_file : args.scenes)
        for (const std::string& size : args.sizes) {
          std::string row;
          const std::string scene_name = std::filesystem::path(scene_file).stem().string();
          if (!path) {
            row = scene_name + "\t" + size + "\t" + path_name +
                  "\t-\t0\t\t\t\t\t\tunavailable: " + why;
          } else {
            try {
              Scene scene = load_scene(scene_file);
              int w = 0, h = 0;
              if (std::sscanf(size.c_str(), "%dx%d", &w, &h) != 2 || w <= 0 || h <= 0)
                throw Error("expected WIDTHxHEIGHT, got '" + size + "'", {}, "--sizes");
              scene.image = {w, h};
              const Plan plan = make_plan(scene);
              const RenderResult r = path->render(plan, RenderRequest{args.warmup, args.frames});
              const stats::Distribution g = stats::summarize(r.times.gpu_ms);
              const stats::Distribution wall = stats::summarize(r.times.wall_ms);
              row = scene_name + "\t" + size + "\t" + path_name + "\t" + path->device() + "\t" +
                    std::to_string(g.n) + "\t" + fixed(g.p50) + "\t" + fixed(g.std) + "\t" +
                    fixed(g.p95) + "\t" + fixed(wall.p50) + "\t" + fixed(wall.std) + "\tok";
            } catch (const Error& e) {
              std::string m = e.format();
              for (char& c : m)
                if (c == '\n' || c == '\t') c = ' ';
              row = scene_name + "\t" + size + "\t" + path_name + "\t" + path->device() +
                    "\t0\t\t\t\t\t\tfailed: " + m.substr(0, 300);
            }
          }
          std::cout << row << std::endl;
          if (tsv) tsv << row << "\n";
        }
    }
    return 0;
  } catch (const Error& e) {
    std::cerr << "isotrace_gpu_bench: " << e.format() << "\n";
    return 2;
  }
}
