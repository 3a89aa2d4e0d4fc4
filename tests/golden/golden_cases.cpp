#include "golden_cases.h"

#include <toml++/toml.h>

#include "common/error.h"

namespace isotrace::golden {

namespace {

SourceLocation where(const std::string& file, const toml::node& n) {
  return {file, int(n.source().begin.line), int(n.source().begin.column)};
}

double number(const toml::table& t, const std::string& key, const std::string& file,
              double fallback) {
  const toml::node* n = t.get(key);
  if (!n) return fallback;
  if (auto v = n->value<double>()) {
    if (*v >= 0) return *v;
  }
  throw Error("expected a non-negative number", where(file, *n), key);
}

Tolerance read_tolerance(const toml::table& t, const std::string& file, const Tolerance& base) {
  Tolerance tol;
  tol.max_abs_dz = number(t, "max_abs_dz", file, base.max_abs_dz);
  tol.max_hit_mismatches =
      size_t(number(t, "max_hit_mismatches", file, double(base.max_hit_mismatches)));
  tol.max_rgb_rmse = number(t, "max_rgb_rmse", file, base.max_rgb_rmse);
  return tol;
}

}  // namespace

std::vector<GoldenCase> load_golden_cases(const std::string& file) {
  toml::table root;
  try {
    root = toml::parse_file(file);
  } catch (const toml::parse_error& e) {
    throw Error(std::string(e.description()),
                {file, int(e.source().begin.line), int(e.source().begin.column)});
  }
  const int width = int(root["width"].value_or(int64_t(320)));
  const int height = int(root["height"].value_or(int64_t(180)));
  std::vector<GoldenCase> cases;
  for (auto&& [key, node] : root) {
    const toml::table* t = node.as_table();
    if (!t) continue;
    GoldenCase c;
    c.name = std::string(key.str());
    c.width = width;
    c.height = height;
    const auto scene = (*t)["scene"].value<std::string>();
    if (!scene) throw Error("expected scene = \"<file>\"", where(file, node), c.name + ".scene");
    c.scene = *scene;
    c.tolerance = read_tolerance(*t, file, Tolerance{});
    if (const toml::array* paths = (*t)["paths"].as_array()) {
      for (const toml::node& p : *paths) {
        if (auto s = p.value<std::string>()) c.paths.push_back(*s);
      }
    } else {
      c.paths = {"cpu"};
    }
    for (auto&& [sub, sub_node] : *t) {
      if (const toml::table* override_table = sub_node.as_table()) {
        c.path_tolerance[std::string(sub.str())] =
            read_tolerance(*override_table, file, c.tolerance);
      }
    }
    cases.push_back(std::move(c));
  }
  if (cases.empty()) throw Error("no golden cases ([<scene>] tables) found", {file});
  return cases;
}

}  // namespace isotrace::golden
