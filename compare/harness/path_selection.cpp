#include "compare/harness/path_selection.h"

#include <algorithm>

#include "common/error.h"
#include "common/path_ids.h"

namespace isotrace {
namespace {

std::string trimmed(const std::string& s) {
  const size_t b = s.find_first_not_of(" \t");
  if (b == std::string::npos) return "";
  const size_t e = s.find_last_not_of(" \t");
  return s.substr(b, e - b + 1);
}

std::string joined(const std::vector<std::string>& names) {
  std::string out;
  for (const std::string& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

bool in_all(const std::string& name) {
  const std::optional<PathId> id = parse_path_id(name);
  return !id || path_info(*id).in_all;
}

}  // namespace

std::vector<std::string> split_list(const std::string& text) {
  std::vector<std::string> items;
  size_t start = 0;
  while (start <= text.size()) {
    size_t comma = text.find(',', start);
    if (comma == std::string::npos) comma = text.size();
    const std::string item = trimmed(text.substr(start, comma - start));
    if (!item.empty()) items.push_back(item);
    start = comma + 1;
  }
  return items;
}

PathSelection select_paths(const std::vector<std::string>& requested, const PathOptions& options,
                           const PathRegistry& registry, bool unique) {
  const std::vector<std::string> known = registry.known();
  std::vector<std::string> names;
  for (const std::string& name : requested) {
    if (name != "all") {
      // A misspelt name is refused before anything runs: skipped with a line in the log, it
      // left a report without the path the user asked for and an exit code of 0.
      if (std::find(known.begin(), known.end(), name) == known.end())
        throw Error("unknown path '" + name + "' (known: " + joined(known) + ", or all)", {},
                    "--paths");
      names.push_back(name);
      continue;
    }
    for (const std::string& k : known)
      if (in_all(k)) names.push_back(k);
  }

  PathSelection selection;
  std::vector<std::string> seen;  // every name met, runnable or not, to label repeats
  for (const std::string& name : names) {
    const long repeats = std::count(seen.begin(), seen.end(), name);
    seen.push_back(name);
    if (repeats > 0 && unique) continue;
    bool already_unavailable = false;
    for (const auto& u : selection.unavailable) already_unavailable |= u.path == name;
    if (already_unavailable) continue;

    const std::optional<std::string> why = registry.unavailable(name, options);
    if (why) {
      selection.unavailable.push_back({name, *why, false});
      continue;
    }
    const std::string label = repeats == 0 ? name : name + "-" + std::to_string(repeats + 1);
    selection.runnable.push_back({label, name});
  }
  return selection;
}

std::string skipped_line(const SkippedPath& skipped) {
  return skipped.path + (skipped.failed ? ": failed (" : ": unavailable (") + skipped.reason + ")";
}

}  // namespace isotrace
