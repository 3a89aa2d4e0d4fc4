#include "fake_paths.h"

#include <memory>

#include "common/cpu/cpu_path.h"
#include "common/error.h"

namespace isotrace::testing {
namespace {

// The cpu path's options for a run of `options`: the counting frame's, as the real paths
// honour it (the bench prices samples by it); every other option is the real paths' business.
CpuRenderOptions cpu_options(const PathOptions& options) {
  CpuRenderOptions o;
  o.count_samples_only = options.count_samples_only;
  return o;
}

class FakePath : public Path {
 public:
  FakePath(std::string name, FakePathSpec spec, const PathOptions& options)
      : name_(std::move(name)), spec_(std::move(spec)), options_(cpu_options(options)) {}
  std::string name() const override { return name_; }
  std::string device() const override { return spec_.device; }
  RenderResult render(const Plan& plan, const RenderRequest& request) override {
    if (spec_.fails) throw Error("simulated failure while rendering", {}, name_);
    RenderResult r = CpuPath(options_).render(plan, request);
    for (const auto& [k, v] : spec_.metadata) r.frame.metadata[k] = v;
    return r;
  }

 private:
  std::string name_;
  FakePathSpec spec_;
  CpuRenderOptions options_;
};

}  // namespace

PathRegistry fake_registry(const std::map<std::string, FakePathSpec>& fakes) {
  std::map<std::string, FakePathSpec> all = fakes;
  all.emplace("reference", FakePathSpec{"Fake reference", {}, false});
  PathRegistry registry;
  registry.known = [all] {
    std::vector<std::string> names{"cpu"};
    for (const auto& kv : all) names.push_back(kv.first);
    names.push_back("broken");
    return names;
  };
  registry.unavailable = [all](const std::string& name,
                               const PathOptions&) -> std::optional<std::string> {
    if (name == "cpu" || all.count(name)) return std::nullopt;
    if (name == "broken") return "no such device (simulated)";
    return "unknown path '" + name + "'";
  };
  registry.make = [all](const std::string& name,
                        const PathOptions& options) -> std::unique_ptr<Path> {
    if (name == "cpu") return std::make_unique<CpuPath>(cpu_options(options));
    auto it = all.find(name);
    if (it == all.end()) throw Error(name + ": unavailable", {}, "--paths");
    return std::make_unique<FakePath>(name, it->second, options);
  };
  return registry;
}

}  // namespace isotrace::testing
