#include "compare/report/stale_report_files.h"

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

namespace isotrace {
namespace {

bool is_report_file_name(const std::string& name) {
  if (name.empty() || name.find('/') != std::string::npos || name.find('\\') != std::string::npos ||
      name == "." || name == "..")
    return false;
  const std::string ext = std::filesystem::path(name).extension().string();
  return ext == ".exr" || ext == ".png" || ext == ".svg" || ext == ".md" || ext == ".json";
}

void collect(const nlohmann::json& j, std::vector<std::string>& out) {
  if (j.is_string()) {
    const std::string s = j.get<std::string>();
    if (is_report_file_name(s)) out.push_back(s);
  } else if (j.is_object() || j.is_array()) {
    for (const auto& item : j) collect(item, out);
  }
}

}  // namespace

std::vector<std::string> files_listed_by_report(const std::string& dir) {
  std::ifstream in(std::filesystem::path(dir) / "report.json");
  if (!in) return {};
  const nlohmann::json j = nlohmann::json::parse(in, nullptr, /*allow_exceptions=*/false);
  if (j.is_discarded()) return {};
  std::vector<std::string> out;
  collect(j, out);
  out.push_back("report.json");
  return out;
}

}  // namespace isotrace
