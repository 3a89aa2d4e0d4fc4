#include "common/cpu/cpu_render.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <mutex>
#include <thread>
#include <vector>

#include "common/cpu/expr_surfaces.h"
#include "common/device_scene.h"
#include "common/march/march_core.h"
#include "common/march/method_dispatch.h"
#include "common/march/supersample.h"
#include "common/path_ids.h"

namespace isotrace {
namespace {

using Clock = std::chrono::steady_clock;

int thread_count(const CpuRenderOptions& options, int rows) {
  int n = options.threads > 0 ? options.threads : int(std::thread::hardware_concurrency());
  return std::clamp(n, 1, std::max(rows, 1));
}

// Writes one core result into the frame's channels.
template <class R>
void store(Frame& frame, size_t k, const core::PixelResult<R>& px, bool samples_only) {
  for (int c = 0; c < 4; ++c) frame.rgba[4 * k + c] = float(px.rgba[c]);
  frame.z[k] = float(px.t);
  frame.nx[k] = float(px.normal.x);
  frame.ny[k] = float(px.normal.y);
  frame.nz[k] = float(px.normal.z);
  frame.steps[k] = samples_only ? px.samples : px.evals;
  frame.invalid[k] = px.invalid;
  frame.uncertain[k] = px.uncertain;
  frame.splits[k] = px.splits;
}

// Rows finished so far; workers signal each one so the watcher wakes the moment the last row
// is done (a plain sleep-and-poll would add up to one poll period to every frame time).
struct RowCounter {
  std::mutex mutex;
  std::condition_variable changed;
  std::atomic<int> done{0};

  void row_finished() {
    {
      std::lock_guard<std::mutex> lock(mutex);
      ++done;
    }
    changed.notify_one();
  }
};

// Waits for the workers to finish the rows, telling `progress` of each change once the frame has
// taken more than a second (short renders stay quiet), and of the last row if it told any.
void watch_progress(RowCounter& rows_done, int rows,
                    const std::function<void(size_t, size_t)>& progress) {
  const auto start = Clock::now();
  int shown = -1;  // the rows last reported, -1 before the first
  while (rows_done.done.load() < rows) {
    {
      std::unique_lock<std::mutex> lock(rows_done.mutex);
      rows_done.changed.wait_for(lock, std::chrono::milliseconds(100),
                                 [&] { return rows_done.done.load() >= rows; });
    }
    const double s = std::chrono::duration<double>(Clock::now() - start).count();
    const int done = rows_done.done.load();
    if (progress && s > 1.0 && done != shown) {
      progress(size_t(done), size_t(rows));
      shown = done;
    }
  }
  if (shown >= 0 && shown < rows) progress(size_t(rows), size_t(rows));
}

}  // namespace

template <class R>
Frame render_frame(const Plan& plan, const CpuRenderOptions& options) {
  const core::SceneData<R> scene =
      make_scene_data<R>(plan, SceneDataOptions{options.highlight_invalid});
  // A plain plan renders through render_pixel, as every GPU program of it does; the extra rays'
  // entry point serves the plans that ask for samples or secondary rays.
  const bool extra_rays = plan.needs_extra_rays();
  const core::ExtraRaysData<R> rays =
      extra_rays ? make_extra_rays_data<R>(plan) : core::ExtraRaysData<R>{};
  const int width = scene.width, height = scene.height;
  Frame frame(width, height);
  frame.metadata = plan.options();
  frame.metadata["path"] = path_name(PathId::cpu);
  frame.metadata["precision"] = sizeof(R) == sizeof(float) ? "float" : "double";
  frame.metadata["highlight_invalid"] = scene.highlight_invalid ? "true" : "false";
  if (options.count_samples_only) frame.metadata[kStepsKey] = kStepsOfSamples;

  // The evaluators are built here, before any thread starts, so that an error is thrown on the
  // caller's thread; each worker then owns one set and allocates nothing per pixel.
  const int n = thread_count(options, height);
  std::vector<ExprSurfaces<R>> surfaces;
  surfaces.reserve(size_t(n));
  for (int t = 0; t < n; ++t) surfaces.emplace_back(plan);

  std::atomic<int> next_row{0};
  RowCounter rows_done;
  with_methods(plan.march.test, plan.march.refine, [&]<IntervalTest T, Refiner F>() {
    auto worker = [&](const ExprSurfaces<R>& s) {
      for (int j = next_row++; j < height; j = next_row++) {
        for (int i = 0; i < width; ++i)
          store(frame, frame.index(i, j),
                extra_rays ? core::render_pixel_rays<T, F>(scene, rays, s, i, j)
                           : core::render_pixel<T, F>(scene, s, i, j),
                options.count_samples_only);
        rows_done.row_finished();
      }
    };
    std::vector<std::thread> threads;
    for (int t = 0; t < n; ++t) threads.emplace_back(worker, std::cref(surfaces[size_t(t)]));
    watch_progress(rows_done, height, options.progress);
    for (auto& th : threads) th.join();
  });
  return frame;
}

template Frame render_frame<float>(const Plan&, const CpuRenderOptions&);
template Frame render_frame<double>(const Plan&, const CpuRenderOptions&);

}  // namespace isotrace
