// The figures of compare/accuracy.h as a reader and a command line name them: one table, read
// by the reports (which figures, in which order, under which heading) and by `isotrace pareto`
// (which figure is the error axis). A new figure in accuracy_fields() is a new row here.
#pragma once

#include <string_view>
#include <vector>

namespace isotrace {

struct AccuracyFigure {
  const char* field;   // accuracy_fields() name, e.g. "dt.p99"
  const char* metric;  // command-line name, e.g. "dt_p99"
  const char* label;   // column heading, e.g. "|dt| p99"
  bool count;          // a count of pixels (else a depth error in scene units)
};

// The error figures in reading order: what went wrong, how far off the right hits are, what
// the validity check did, what the reference could not certify.
const std::vector<AccuracyFigure>& accuracy_figures();

// The figures that give the error figures their context, in reading order, each with the
// heading a reader sees: how many pixels were compared, how many had a root, how many the
// path hit and got right, how many invalid roots it met. Everything else the accuracy hook
// returns (thresholds, the reference's own time, |dt|'s sample size) is said in a report's
// prose or stays in report.json under its field name.
struct ContextFigure {
  const char* field;  // accuracy_fields() name
  const char* label;  // row heading
};
const std::vector<ContextFigure>& accuracy_context_figures();

// By metric or field name ("dt_p99" or "dt.p99"); null when there is no such figure.
const AccuracyFigure* find_accuracy_figure(std::string_view name);

// "missed_roots, false_hits, ..." for error messages and --help.
std::string_view accuracy_metric_list();

}  // namespace isotrace
