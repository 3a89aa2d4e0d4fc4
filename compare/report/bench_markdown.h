// The bench matrix for a reader: <prefix>.md and <prefix>.html beside the CSV and JSON. One
// section per path (named with its device), one row per cell with the times, the frame rate,
// the cost in evaluations and the agreement with the baseline and the reference. `--poster`
// writes the poster's own table instead (poster_table.h).
#pragma once

#include <string>

#include "compare/harness/bench_matrix.h"

namespace isotrace {

std::string bench_markdown(const BenchResult& result, const std::string& date);

}  // namespace isotrace
