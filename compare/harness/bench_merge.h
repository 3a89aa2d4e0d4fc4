// `isotrace bench-merge`: the slices of one sharded bench (bench --shard i/n, each run by its
// own process, on its own GPU or node) joined into the result one unsliced run would have had:
// the same rows in the same order, so that the CSV, JSON and report written from it match an
// unsliced run's but for the times.
#pragma once

#include <string>
#include <vector>

#include "compare/harness/bench_matrix.h"

namespace isotrace {

struct BenchSlice {
  std::string file;  // where it was read from, for messages
  BenchResult result;
};

// Refused, with the files named: a result that is not a slice, slices of different matrices
// (another scene, option, frame count or path list: the matrix key differs) or of different
// slice counts, a slice given twice, a slice missing, a row outside its slice's cells, or
// slices that chose different baselines. Unavailable paths are the union of the slices'.
BenchResult merge_bench_slices(const std::vector<BenchSlice>& slices);

}  // namespace isotrace
