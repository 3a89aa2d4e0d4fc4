#include "compare/paths.h"

#include "common/cpu/cpu_path.h"

namespace isotrace {

std::vector<std::string> known_paths() { return {"cpu"}; }

std::optional<std::string> unavailable_reason(const std::string& name, const PathOptions&) {
  if (name == "cpu") return std::nullopt;
  return "unknown path '" + name + "'";
}

std::unique_ptr<Path> make_path(const std::string& name, const PathOptions& options) {
  if (auto why = unavailable_reason(name, options)) throw Error(name + ": " + *why, {}, "--path");
  return std::make_unique<CpuPath>();
}

}  // namespace isotrace
