// The summaries `compare`, `bench` and `pareto` print, as one JSON object for scripts (--json):
// the files written and the headline figures, under the keys of the commands' JSON files.
// Where a GPU time means nothing (gpu_clock.h) its figure is null and "gpu_time_na" says why.
#pragma once

#include <string>
#include <vector>

#include "compare/harness/bench_matrix.h"
#include "compare/harness/pareto.h"
#include "compare/report/compare_report.h"

namespace isotrace {

std::string compare_summary_json(const Comparison& c, const std::string& dir,
                                 const ReportFiles& files);
std::string bench_summary_json(const BenchResult& result, const std::vector<std::string>& files);
std::string pareto_summary_json(const ParetoResult& result, const std::vector<std::string>& files);

}  // namespace isotrace
