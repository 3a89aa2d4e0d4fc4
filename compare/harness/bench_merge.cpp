#include "compare/harness/bench_merge.h"

#include <algorithm>
#include <map>

#include "common/error.h"

namespace isotrace {
namespace {

std::string slice_name(const Shard& s) {
  return std::to_string(s.index) + "/" + std::to_string(s.count);
}

}  // namespace

BenchResult merge_bench_slices(const std::vector<BenchSlice>& slices) {
  if (slices.empty()) throw Error("no slice to merge", {}, "slices");
  for (const BenchSlice& s : slices)
    if (!s.result.shard)
      throw Error("not a slice: this bench ran unsharded (no --shard)", {s.file}, "shard");
  const BenchSlice& first = slices.front();
  const int count = first.result.shard->count;
  std::map<int, const BenchSlice*> by_index;
  for (const BenchSlice& s : slices) {
    const BenchResult& r = s.result;
    if (r.shard->count != count)
      throw Error("slice " + slice_name(*r.shard) + " is of another split than " + first.file +
                      "'s " + slice_name(*first.result.shard),
                  {s.file}, "shard");
    if (r.matrix_key != first.result.matrix_key || r.matrix_cells != first.result.matrix_cells)
      throw Error("a slice of another matrix than " + first.file +
                      " (scenes, configurations, paths, frames or path options differ: matrix "
                      "key " +
                      r.matrix_key + " against " + first.result.matrix_key + ")",
                  {s.file}, "matrix");
    if (r.baseline != first.result.baseline)
      throw Error("diffed against " + r.baseline + ", " + first.file + " against " +
                      first.result.baseline + ": pass the same --baseline to every slice",
                  {s.file}, "baseline");
    if (auto [it, fresh] = by_index.emplace(r.shard->index, &s); !fresh)
      throw Error(
          "slice " + slice_name(*r.shard) + " is given twice (also " + it->second->file + ")",
          {s.file}, "shard");
    for (const BenchRow& row : r.rows)
      if (int(row.cell % size_t(count)) != r.shard->index - 1 || row.cell >= r.matrix_cells)
        throw Error("row of cell " + std::to_string(row.cell) + " does not belong to slice " +
                        slice_name(*r.shard),
                    {s.file}, "rows");
  }
  std::string missing;
  for (int i = 1; i <= count; ++i)
    if (!by_index.count(i)) missing += (missing.empty() ? "" : ", ") + slice_name({i, count});
  if (!missing.empty()) throw Error("slices missing: " + missing, {}, "slices");

  BenchResult merged = first.result;
  merged.shard.reset();
  merged.rows.clear();
  merged.skipped.clear();
  for (const auto& [index, slice] : by_index) {
    const BenchResult& r = slice->result;
    for (const BenchRow& row : r.rows) merged.rows.push_back(row);
    for (const SkippedPath& p : r.skipped) {
      const bool seen = std::any_of(
          merged.skipped.begin(), merged.skipped.end(),
          [&](const SkippedPath& q) { return q.path == p.path && q.reason == p.reason; });
      if (!seen) merged.skipped.push_back(p);
    }
    if (!merged.peaks.peaks && r.peaks.peaks) merged.peaks = r.peaks;
  }
  // A cell's rows stay in their slice's order (the baseline first); cells in matrix order.
  std::stable_sort(merged.rows.begin(), merged.rows.end(),
                   [](const BenchRow& a, const BenchRow& b) { return a.cell < b.cell; });
  return merged;
}

}  // namespace isotrace
