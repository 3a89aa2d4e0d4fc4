// The bench matrix as files: CSV for spreadsheets and scripts (one line per row, a fixed set of
// columns, then the accuracy columns by name), JSON with every figure.
#pragma once

#include <string>
#include <vector>

#include "compare/harness/bench_matrix.h"

namespace isotrace {

// The fixed CSV columns, in order; accuracy columns follow as "acc.<name>", sorted.
const std::vector<std::string>& bench_csv_columns();

// A header line and one line per row. A failed row keeps its identity columns and the error,
// its figures empty; psnr_db is "inf" for identical colour; numbers with six significant digits.
std::string bench_csv(const BenchResult& result);

// {"isotrace", "date", "baseline", "request", "unavailable", "rows": [...]}; each row has the
// CSV's figures plus the full gpu_ms / wall_ms distributions and the diff.
std::string bench_json(const BenchResult& result, const std::string& date);

// Where the per-SM rates of the peaks come from, as every report cites it.
inline constexpr const char* kPeaksSource =
    "SM count, clocks and memory bus from cuDeviceGetAttribute; FP32 lanes and SFU results per "
    "SM and clock from the CUDA C++ Programming Guide, Arithmetic Instructions, for the compute "
    "capability";

// Writes <prefix>.csv and <prefix>.json atomically; returns their names.
std::vector<std::string> write_bench_files(const BenchResult& result, const std::string& prefix);

}  // namespace isotrace
