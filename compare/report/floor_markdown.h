// The floors of a bench as one Markdown section (docs/design.md "Floors"): per row the counted
// work, the floor each peak implies, the one that binds, and the share of it the path reaches;
// with the card's peaks and where they come from above the table, or why there are none.
#pragma once

#include <string>

#include "compare/harness/bench_matrix.h"

namespace isotrace {

std::string floor_markdown(const BenchResult& result);

}  // namespace isotrace
