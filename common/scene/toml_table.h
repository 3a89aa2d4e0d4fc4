// A view of one TOML table while a scene is read. Every read is typed and every failure is an
// isotrace::Error naming file:line:column and the dotted key ("surface[1].bounds.radius"),
// so the section readers only state what they expect, never how to report it.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <toml++/toml.h>

#include "common/error.h"
#include "common/scene/scene.h"
#include "common/text/number_text.h"  // number_text(): how every message here shows a number

namespace isotrace {

class TomlTable {
 public:
  // `path` is the dotted key of this table ("" for the document), `file` the scene's path.
  TomlTable(const toml::table& table, std::string path, const std::string& file);

  const std::string& path() const { return path_; }
  std::string key_path(std::string_view key) const;
  SourceLocation where() const;                          // of the table itself
  SourceLocation where(std::string_view key) const;      // of the value under key, else the table
  SourceLocation key_where(std::string_view key) const;  // of the key itself, else the table
  const toml::node* node(std::string_view key) const;
  bool has(std::string_view key) const { return node(key) != nullptr; }

  // Every key present must be one of `known`. The first unknown one (in file order) is an
  // error naming the known keys and, when one is close, "did you mean".
  void require_known_keys(const std::vector<std::string>& known) const;
  // Keys present that are not in `known`, in file order.
  std::vector<std::string> unknown_keys(const std::vector<std::string>& known) const;

  // Each read leaves `out` as it is when the key is absent and says whether it was present.
  bool read(std::string_view key, double& out) const;  // integers accepted; must be finite
  bool read(std::string_view key, int& out) const;     // integral floats accepted
  bool read(std::string_view key, bool& out) const;
  bool read(std::string_view key, std::string& out) const;
  bool read(std::string_view key, Vec3d& out) const;  // exactly three numbers

  // A sub-table (inline or not); nullopt when absent, an error when present but not a table.
  std::optional<TomlTable> table(std::string_view key) const;
  // The elements of an array of tables ([[light]]); empty when absent. More than `at_most`
  // is an error at the first one too many, saying "at most <at_most> <what> are supported";
  // checked before any element is looked at.
  std::vector<TomlTable> tables(std::string_view key, std::size_t at_most = SIZE_MAX,
                                std::string_view what = {}) const;
  // How many entries the table has.
  std::size_t size() const;

  [[noreturn]] void fail(std::string_view key, const std::string& message) const;
  [[noreturn]] void fail(const std::string& message) const;  // about the table itself

 private:
  const toml::table* table_;
  std::string path_;
  const std::string* file_;
};

// SourceLocation of a toml++ source region's start.
SourceLocation location_of(const toml::source_region& region, const std::string& file);

// "a string", "an integer", ... for "expected X, got Y" messages.
std::string describe_type(const toml::node& node);

}  // namespace isotrace
