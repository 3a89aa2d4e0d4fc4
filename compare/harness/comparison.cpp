#include "compare/harness/comparison.h"

#include "compare/harness/gpu_clock.h"

namespace isotrace {
namespace {

// Summarises one sample; a non-finite time is a broken path, reported as its failure.
stats::Distribution summarize_times(const std::vector<double>& ms, const std::string& what) {
  try {
    return stats::summarize(ms);
  } catch (const Error& e) {
    throw Error(what + " times: " + e.message());
  }
}

std::optional<stats::RatioEstimate> ratio_or_note(const std::vector<double>& a,
                                                  const std::vector<double>& b,
                                                  const std::string& what, std::string& note) {
  try {
    return stats::median_ratio(a, b);
  } catch (const Error& e) {
    note += (note.empty() ? "" : "; ") + what + ": " + e.message();
    return std::nullopt;
  }
}

// The one line a failed path is reported in already starts with its name ("cuda: failed
// (...)"), so the error's own "cuda: " prefixes (its key, the path's message) are dropped.
std::string failure_reason(const Error& e, const std::string& path) {
  std::string reason = e.format();
  const std::string prefix = path + ": ";
  while (reason.compare(0, prefix.size(), prefix) == 0) reason.erase(0, prefix.size());
  return reason;
}

}  // namespace

size_t count_hits(const Frame& frame) {
  size_t n = 0;
  if (!frame.has_depth()) return 0;  // --channels display: no Z, so no hit mask to count
  for (size_t k = 0; k < frame.pixel_count(); ++k) n += frame.hit(k);
  return n;
}

size_t count_invalid(const Frame& frame) {
  size_t n = 0;
  for (uint32_t v : frame.invalid) n += v != 0;
  return n;
}

Comparison run_comparison(const Plan& plan, const CompareSpec& spec) {
  Comparison c{plan, spec.request, spec.path_options, {}, {}, {}};
  const PathSelection selection = select_paths(spec.paths, spec.path_options, spec.registry);
  c.skipped = selection.unavailable;
  if (spec.log)
    for (const SkippedPath& s : c.skipped) *spec.log << skipped_line(s) << "\n";

  const size_t total = selection.runnable.size();
  size_t done = 0;
  for (const PathChoice& choice : selection.runnable) {
    if (spec.progress) spec.progress(done++, total, "rendering " + choice.label);
    PathRun run;
    run.label = choice.label;
    run.path = choice.path;
    try {
      // Each path is made, used and released in turn: two GL contexts or a GL context and a
      // CUDA context need never be alive at once, and a path's setup is never timed.
      std::unique_ptr<Path> path = spec.registry.make(choice.path, spec.path_options);
      run.device = path->device();
      run.result = path->render(plan, spec.request);
      run.gpu_ms = summarize_times(run.result.times.gpu_ms, "gpu");
      run.wall_ms = summarize_times(run.result.times.wall_ms, "wall");
    } catch (const Error& e) {
      SkippedPath failed{choice.label, failure_reason(e, choice.path), true};
      c.skipped.push_back(failed);
      if (spec.log) *spec.log << skipped_line(failed) << "\n";
      continue;
    }
    run.result.frame.metadata["path"] = run.path;
    run.result.frame.metadata["device"] = run.device;
    run.gpu_time_na = gpu_time_not_meaningful(run.path, run.device);
    run.hit_pixels = count_hits(run.result.frame);
    run.invalid_pixels = count_invalid(run.result.frame);
    if (spec.accuracy) run.accuracy = spec.accuracy(plan, run.result.frame);
    c.runs.push_back(std::move(run));
  }
  if (spec.progress) spec.progress(total, total, "diffing the pairs");
  if (c.runs.empty()) {
    std::string why;
    for (const SkippedPath& s : c.skipped) why += (why.empty() ? "" : "; ") + skipped_line(s);
    throw Error("no path could render the scene" + (why.empty() ? "" : ": " + why), {}, "--paths");
  }

  for (size_t a = 0; a < c.runs.size(); ++a) {
    for (size_t b = a + 1; b < c.runs.size(); ++b) {
      PairComparison pair;
      pair.a = a;
      pair.b = b;
      pair.diff = diff_frames(c.runs[a].result.frame, c.runs[b].result.frame);
      const FrameTimes& ta = c.runs[a].result.times;
      const FrameTimes& tb = c.runs[b].result.times;
      for (const PathRun* r : {&c.runs[a], &c.runs[b]})
        if (!r->gpu_time_na.empty() && pair.gpu_ratio_na.empty())
          pair.gpu_ratio_na = r->label + ": " + r->gpu_time_na;
      if (pair.gpu_ratio_na.empty())
        pair.gpu_ratio = ratio_or_note(ta.gpu_ms, tb.gpu_ms, "gpu", pair.ratio_note);
      pair.wall_ratio = ratio_or_note(ta.wall_ms, tb.wall_ms, "wall", pair.ratio_note);
      c.pairs.push_back(std::move(pair));
    }
  }
  return c;
}

}  // namespace isotrace
