#include "common/scene/toml_table.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "common/scene/key_suggestion.h"

namespace isotrace {
namespace {

[[noreturn]] void fail_at(const toml::node& node, const std::string& file, const std::string& key,
                          const std::string& message) {
  throw Error(message, location_of(node.source(), file), key);
}

// A number wherever docs/design.md says a number: TOML integers count, NaN and infinities do not,
// because no camera, step or colour means anything with them and they poison every later sum.
double number_of(const toml::node& node, const std::string& file, const std::string& key) {
  double value = 0.0;
  if (auto i = node.as_integer())
    value = double(i->get());
  else if (auto f = node.as_floating_point())
    value = f->get();
  else
    fail_at(node, file, key, "expected a number, got " + describe_type(node));
  if (!std::isfinite(value))
    fail_at(node, file, key, "expected a finite number, got " + number_text(value));
  return value;
}

bool before(const toml::source_region& a, const toml::source_region& b) {
  if (a.begin.line != b.begin.line) return a.begin.line < b.begin.line;
  return a.begin.column < b.begin.column;
}

}  // namespace

SourceLocation location_of(const toml::source_region& region, const std::string& file) {
  return SourceLocation{file, int(region.begin.line), int(region.begin.column)};
}

std::string describe_type(const toml::node& node) {
  switch (node.type()) {
    case toml::node_type::table:
      return "a table";
    case toml::node_type::array:
      return "an array";
    case toml::node_type::string:
      return "a string";
    case toml::node_type::integer:
      return "an integer";
    case toml::node_type::floating_point:
      return "a floating-point number";
    case toml::node_type::boolean:
      return "a boolean";
    case toml::node_type::date:
      return "a date";
    case toml::node_type::time:
      return "a time";
    case toml::node_type::date_time:
      return "a date-time";
    default:
      return "nothing";
  }
}

TomlTable::TomlTable(const toml::table& table, std::string path, const std::string& file)
    : table_(&table), path_(std::move(path)), file_(&file) {}

std::string TomlTable::key_path(std::string_view key) const {
  return path_.empty() ? std::string(key) : path_ + "." + std::string(key);
}

SourceLocation TomlTable::where() const {
  return location_of(table_->source(), *file_);
}

SourceLocation TomlTable::where(std::string_view key) const {
  const toml::node* n = node(key);
  return n ? location_of(n->source(), *file_) : where();
}

SourceLocation TomlTable::key_where(std::string_view key) const {
  for (auto&& [k, v] : *table_) {
    (void)v;
    if (k.str() == key) return location_of(k.source(), *file_);
  }
  return where();
}

const toml::node* TomlTable::node(std::string_view key) const {
  return table_->get(key);
}

std::vector<std::string> TomlTable::unknown_keys(const std::vector<std::string>& known) const {
  std::vector<const toml::key*> found;
  for (auto&& [key, value] : *table_) {
    (void)value;
    if (std::find(known.begin(), known.end(), key.str()) == known.end()) found.push_back(&key);
  }
  // toml::table is ordered by name; report in file order so the first error is the first line.
  std::sort(found.begin(), found.end(), [](const toml::key* a, const toml::key* b) {
    return before(a->source(), b->source());
  });
  std::vector<std::string> names;
  for (const toml::key* key : found) names.emplace_back(key->str());
  return names;
}

void TomlTable::require_known_keys(const std::vector<std::string>& known) const {
  const std::vector<std::string> unknown = unknown_keys(known);
  if (unknown.empty()) return;
  const std::string& name = unknown.front();
  // "[march]" for a table of the file, the dotted path for one inside a surface.
  const bool section = path_.find_first_of(".[") == std::string::npos;
  const std::string where_in = path_.empty() ? "at the top level"
                               : section     ? "in [" + path_ + "]"
                                             : "in " + path_;
  std::string message = "unknown key '" + name + "' " + where_in;
  const std::string suggestion = did_you_mean(name, known);
  message += suggestion.empty() ? "; known keys: " + join_names(known) : suggestion;
  // Point at the key itself, which is where the typo is.
  throw Error(message, key_where(name), key_path(name));
}

bool TomlTable::read(std::string_view key, double& out) const {
  const toml::node* n = node(key);
  if (!n) return false;
  out = number_of(*n, *file_, key_path(key));
  return true;
}

bool TomlTable::read(std::string_view key, int& out) const {
  const toml::node* n = node(key);
  if (!n) return false;
  double value = 0.0;
  if (auto i = n->as_integer())
    value = double(i->get());
  else if (auto f = n->as_floating_point(); f && std::isfinite(f->get()))
    value = f->get();
  else
    fail(key, "expected an integer, got " + describe_type(*n));
  if (value != std::floor(value)) fail(key, "expected an integer, got " + number_text(value));
  if (value < double(std::numeric_limits<int>::min()) ||
      value > double(std::numeric_limits<int>::max()))
    fail(key, "integer " + number_text(value) + " is out of range");
  out = int(value);
  return true;
}

bool TomlTable::read(std::string_view key, bool& out) const {
  const toml::node* n = node(key);
  if (!n) return false;
  auto b = n->as_boolean();
  if (!b) fail(key, "expected true or false, got " + describe_type(*n));
  out = b->get();
  return true;
}

bool TomlTable::read(std::string_view key, std::string& out) const {
  const toml::node* n = node(key);
  if (!n) return false;
  auto s = n->as_string();
  if (!s) fail(key, "expected a string, got " + describe_type(*n));
  out = s->get();
  return true;
}

bool TomlTable::read(std::string_view key, Vec3d& out) const {
  const toml::node* n = node(key);
  if (!n) return false;
  auto array = n->as_array();
  if (!array) fail(key, "expected an array of 3 numbers, got " + describe_type(*n));
  if (array->size() != 3)
    fail(key, "expected an array of 3 numbers, got " + std::to_string(array->size()));
  for (size_t i = 0; i < 3; ++i)
    out[i] = number_of(*array->get(i), *file_, key_path(key) + "[" + std::to_string(i) + "]");
  return true;
}

std::optional<TomlTable> TomlTable::table(std::string_view key) const {
  const toml::node* n = node(key);
  if (!n) return std::nullopt;
  auto t = n->as_table();
  if (!t) fail(key, "expected a table, got " + describe_type(*n));
  return TomlTable(*t, key_path(key), *file_);
}

std::size_t TomlTable::size() const {
  return table_->size();
}

std::vector<TomlTable> TomlTable::tables(std::string_view key, std::size_t at_most,
                                         std::string_view what) const {
  std::vector<TomlTable> out;
  const toml::node* n = node(key);
  if (!n) return out;
  auto array = n->as_array();
  if (!array)
    fail(key,
         "expected an array of tables ([[" + std::string(key) + "]]), got " + describe_type(*n));
  if (array->size() > at_most) {
    fail_at(*array->get(at_most), *file_, key_path(key) + "[" + std::to_string(at_most) + "]",
            "at most " + std::to_string(at_most) + " " + std::string(what) +
                " are supported, the scene has " + std::to_string(array->size()));
  }
  for (size_t i = 0; i < array->size(); ++i) {
    const std::string element = key_path(key) + "[" + std::to_string(i) + "]";
    auto t = array->get(i)->as_table();
    if (!t)
      fail_at(*array->get(i), *file_, element,
              "expected a table, got " + describe_type(*array->get(i)));
    out.emplace_back(*t, element, *file_);
  }
  return out;
}

void TomlTable::fail(std::string_view key, const std::string& message) const {
  throw Error(message, where(key), key_path(key));
}

void TomlTable::fail(const std::string& message) const {
  throw Error(message, where(), path_);
}

}  // namespace isotrace
