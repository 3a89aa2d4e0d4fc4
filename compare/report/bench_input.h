// A bench's JSON (bench_output.h) read back into the BenchResult it was written from, so that
// `isotrace bench-merge` can join the slices of a sharded bench and write the same CSV, JSON
// and report as one run would. Everything the writers print is read back exactly (nlohmann
// prints a double with the digits that read back as the same double).
#pragma once

#include <string>

#include "compare/harness/bench_matrix.h"

namespace isotrace {

// Throws isotrace::Error naming `file` and the key that is missing or of the wrong kind.
BenchResult bench_result_from_json(const std::string& text, const std::string& file);

// The same for a file on disk; a name that is not a regular file is refused before reading.
BenchResult read_bench_json(const std::string& file);

}  // namespace isotrace
