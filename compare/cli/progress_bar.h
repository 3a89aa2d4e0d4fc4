// Progress of a long run (compare, bench, pareto, the reference): one line redrawn in place on
// a terminal, with the time left estimated from the pace so far; nothing at all when the
// stream is not a terminal (a log, a pipe, CI) or with --quiet, so that logs hold results only.
#pragma once

#include <chrono>
#include <functional>
#include <memory>
#include <ostream>
#include <string>

namespace isotrace {

class ProgressBar {
 public:
  ProgressBar(std::ostream& out, bool interactive) : out_(out), interactive_(interactive) {}
  ~ProgressBar() { finish(); }

  // `done` of `total` steps of the phase `what`; a new phase (another total, or fewer steps
  // done than last time) restarts the estimate. Redraws at most ten times a second.
  void update(size_t done, size_t total, const std::string& what);
  void finish();  // ends the redrawn line (idempotent)

 private:
  using Clock = std::chrono::steady_clock;
  std::ostream& out_;
  bool interactive_;
  bool open_line_ = false;
  size_t last_done_ = 0, last_total_ = 0;
  Clock::time_point phase_start_{}, last_draw_{};
};

// "about 1 min 05 s left" for an estimate in seconds; "" before there is one.
std::string time_left_text(double seconds);

// True when stderr is a terminal.
bool stderr_is_terminal();

// The bar's label while a path renders one frame row by row (PathOptions::row_progress).
inline constexpr const char* kFrameRows = "rendering the frame, rows";

using ProgressCallback = std::function<void(size_t done, size_t total, const std::string& row)>;

// A bar on `progress` when it is a terminal's stderr (none otherwise, or when it is null), and
// `callback` set to drive it. The bar must outlive the run that calls the callback.
std::unique_ptr<ProgressBar> attach_progress_bar(std::ostream* progress,
                                                 ProgressCallback& callback);

}  // namespace isotrace
