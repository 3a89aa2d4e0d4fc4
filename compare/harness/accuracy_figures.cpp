#include "compare/harness/accuracy_figures.h"

#include <string>

namespace isotrace {

const std::vector<AccuracyFigure>& accuracy_figures() {
  static const std::vector<AccuracyFigure> figures = {
      {"wrong_pixels", "wrong_pixels", "wrong pixels", true},
      {"missed_roots", "missed_roots", "missed roots", true},
      {"false_hits", "false_hits", "false hits", true},
      {"wrong_roots", "wrong_roots", "wrong roots", true},
      {"early_hits", "early_hits", "early hits", true},
      {"dt.median", "dt_median", "|dt| median", false},
      {"dt.p99", "dt_p99", "|dt| p99", false},
      {"dt.max", "dt_max", "|dt| max", false},
      {"dt.mean", "dt_mean", "|dt| mean", false},
      {"invalid_flagged", "invalid_flagged", "invalid flagged", true},
      {"invalid_shaded", "invalid_shaded", "invalid shaded", true},
      {"uncertain", "uncertain", "uncertain pixels", true},
  };
  return figures;
}

const std::vector<ContextFigure>& accuracy_context_figures() {
  static const std::vector<ContextFigure> figures = {
      {"compared", "pixels compared (certified by the reference)"},
      {"reference_roots", "pixels with a certified root"},
      {"path_hits", "pixels the path hit"},
      {"correct_hits", "correct hits"},
      {"invalid_roots", "invalid roots met (all pixels)"},
  };
  return figures;
}

const AccuracyFigure* find_accuracy_figure(std::string_view name) {
  for (const AccuracyFigure& f : accuracy_figures())
    if (name == f.metric || name == f.field) return &f;
  return nullptr;
}

std::string_view accuracy_metric_list() {
  static const std::string list = [] {
    std::string s;
    for (const AccuracyFigure& f : accuracy_figures())
      s += (s.empty() ? "" : ", ") + std::string(f.metric);
    return s;
  }();
  return list;
}

}  // namespace isotrace
