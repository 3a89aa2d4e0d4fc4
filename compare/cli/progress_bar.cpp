#include "compare/cli/progress_bar.h"

#include <cmath>
#include <cstdio>
#include <iostream>

#include <unistd.h>

namespace isotrace {

std::string time_left_text(double seconds) {
  if (!std::isfinite(seconds) || seconds < 0) return "";
  const long s = std::lround(seconds);
  char buf[48];
  if (s < 60)
    std::snprintf(buf, sizeof buf, "about %ld s left", s);
  else
    std::snprintf(buf, sizeof buf, "about %ld min %02ld s left", s / 60, s % 60);
  return buf;
}

void ProgressBar::update(size_t done, size_t total, const std::string& what) {
  if (!interactive_) return;
  const Clock::time_point now = Clock::now();
  if (total != last_total_ || done < last_done_ || phase_start_ == Clock::time_point{})
    phase_start_ = now;
  last_done_ = done;
  last_total_ = total;
  // A redraw costs a write to the terminal; ten a second is smooth enough.
  if (done < total && now - last_draw_ < std::chrono::milliseconds(100)) return;
  last_draw_ = now;
  constexpr size_t kWidth = 30;
  const size_t filled = total ? std::min(done, total) * kWidth / total : kWidth;
  const double elapsed = std::chrono::duration<double>(now - phase_start_).count();
  // The pace of this phase so far; no estimate until a step is done and a second has passed.
  const std::string left =
      done > 0 && done < total && elapsed > 1
          ? ", " + time_left_text(elapsed / double(done) * double(total - done))
          : "";
  // \r returns to the start of the line, \033[K clears what a longer label left behind.
  out_ << "\r[" << std::string(filled, '#') << std::string(kWidth - filled, '.') << "] " << done
       << "/" << total << " " << what << left << "\033[K" << std::flush;
  open_line_ = true;
}

void ProgressBar::finish() {
  if (open_line_) out_ << "\r\033[K" << std::flush;  // the results follow on a clean line
  open_line_ = false;
}

bool stderr_is_terminal() {
  return ::isatty(STDERR_FILENO) == 1;
}

std::unique_ptr<ProgressBar> attach_progress_bar(std::ostream* progress,
                                                 ProgressCallback& callback) {
  if (!progress || !(progress == &std::cerr && stderr_is_terminal())) return nullptr;
  auto bar = std::make_unique<ProgressBar>(*progress, true);
  callback = [b = bar.get()](size_t done, size_t total, const std::string& what) {
    b->update(done, total, what);
  };
  return bar;
}

}  // namespace isotrace
