// One hard case of scenes/hard/ at a test-sized image: its certified reference, rendered once,
// and the cpu path's frame under any interval test, refiner, step and tolerance, measured
// against it with compare/accuracy.h -- the same figures `isotrace bench` reports.
#pragma once

#include <cstdio>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "common/cpu/cpu_render.h"
#include "common/march/method_names.h"
#include "common/reference/reference_render.h"
#include "common/scene/scene_loader.h"
#include "compare/harness/accuracy.h"

namespace isotrace::test {

// What one method did on the case.
struct Measured {
  Frame frame;
  AccuracyReport accuracy;
  double evals_per_pixel = 0;  // mean of Frame::steps over the whole image

  // The reference's roots the path found: correct hits.
  size_t found() const { return accuracy.correct_hits; }
};

struct Method {
  IntervalTest test = IntervalTest::taylor;
  Refiner refine = Refiner::ridders;
  double step = 0;       // 0: the scene's
  double tolerance = 0;  // 0: the scene's
  int max_split = 0;     // 0: the scene's
};

inline Method sign_bisection(double step = 0) {
  return {IntervalTest::sign, Refiner::bisection, step, 0};
}
inline Method sign_ridders(double step = 0) {
  return {IntervalTest::sign, Refiner::ridders, step, 0};
}
inline Method taylor_bisection(double step = 0) {
  return {IntervalTest::taylor, Refiner::bisection, step, 0};
}
inline Method taylor_ridders(double step = 0) {
  return {IntervalTest::taylor, Refiner::ridders, step, 0};
}

// Every refiner of the method table, in its order.
inline std::vector<Refiner> all_refiners() {
  std::vector<Refiner> out;
  for (const std::string& name : refiner_names()) out.push_back(*parse_refiner(name));
  return out;
}

class HardCase {
 public:
  // `file` relative to the repository root, e.g. "scenes/hard/thin-sheet.toml". Small sizes
  // keep a case under a second on 2 cores: the reference costs about 1 s per 320x180.
  HardCase(const std::string& file, int width, int height)
      : HardCase(load_scene(std::string(ISOTRACE_SOURCE_DIR) + "/" + file), width, height) {}
  HardCase(Scene scene, int width, int height) : scene_(std::move(scene)) {
    scene_.image = {width, height};
    plan_ = std::make_unique<Plan>(make_plan(scene_));
    reference_ = render_reference(*plan_, reference_options());
    tracer_ = std::make_unique<reference::ReferenceTracer>(*plan_, reference_options());
  }

  // The ray of pixel k (top row first), in double: what the reference traced.
  core::Ray<double> ray(size_t k) const {
    return tracer_->pixel_ray(int(k % size_t(reference_.width)), int(k / size_t(reference_.width)));
  }
  const RayRoot& reference_at(size_t k) const { return reference_.pixels[k]; }
  // Certified: does pixel k's ray have a root with t in [t_lo, t_hi]?
  RootStatus probe(size_t k, double t_lo, double t_hi) const {
    return tracer_->probe(ray(k), t_lo, t_hi);
  }
  // Of the roots the reference certified that `m` missed, how many have no second root within
  // `step` behind them (certified none)? A step whose ends agree in sign holds an even number
  // of roots, so a miss by the sign test needs a second root less than a step behind the first.
  size_t misses_without_a_close_second_root(const Measured& m, double step) const {
    size_t n = 0;
    for (size_t k = 0; k < pixels(); ++k) {
      const RayRoot& ref = reference_at(k);
      if (ref.status != RootStatus::root || m.frame.hit(k)) continue;
      n += probe(k, ref.t_hi + 1e-9, ref.t_lo + step) == RootStatus::none;
    }
    return n;
  }
  size_t pixels() const { return reference_.pixel_count(); }

  const Scene& scene() const { return scene_; }
  const Plan& plan() const { return *plan_; }
  const ReferenceImage& reference() const { return reference_; }
  size_t reference_roots() const { return reference_.count(RootStatus::root); }
  size_t uncertain() const { return reference_.count(RootStatus::uncertain); }

  Measured measure(const Method& m) const {
    Scene scene = scene_;
    scene.march.test = m.test;
    scene.march.refine = m.refine;
    if (m.step > 0) scene.march.step = m.step;
    if (m.tolerance > 0) scene.march.tolerance = m.tolerance;
    if (m.max_split > 0) scene.march.max_split = m.max_split;
    const Plan plan = make_plan(scene);
    CpuRenderOptions cpu;
    cpu.threads = 2;
    Measured out;
    out.frame = render_frame<float>(plan, cpu);
    out.accuracy = measure_accuracy(out.frame, reference_, accuracy_options_for(plan),
                                    reference_probe(plan, reference_options()));
    double sum = 0;
    for (std::uint32_t n : out.frame.steps) sum += double(n);
    out.evals_per_pixel = sum / double(out.frame.steps.size());
    print(scene, out);
    return out;
  }

 private:
  static reference::ReferenceOptions reference_options() {
    reference::ReferenceOptions o;
    o.threads = 2;
    return o;
  }

  // One line per measurement in the test log: the numbers behind every assertion.
  static void print(const Scene& scene, const Measured& m) {
    const AccuracyReport& r = m.accuracy;
    std::printf(
        "  %s %s+%s step %g tol %g: %zu of %zu roots found, %zu missed, %zu false, %zu wrong, "
        "%zu early, %zu uncertain; |dt| median %.3g p99 %.3g max %.3g; invalid %zu flagged "
        "%zu shaded; %.2f evals/pixel\n",
        scene.name.c_str(), std::string(name_of(scene.march.test)).c_str(),
        std::string(name_of(scene.march.refine)).c_str(), scene.march.step, scene.march.tolerance,
        r.correct_hits, r.reference_roots, r.missed_roots, r.false_hits, r.wrong_roots,
        r.early_hits, r.uncertain, r.dt.median, r.dt.p99, r.dt.max, r.invalid_flagged,
        r.invalid_shaded, m.evals_per_pixel);
  }

  Scene scene_;
  std::unique_ptr<Plan> plan_;  // the tracer keeps a reference to it: a stable address
  ReferenceImage reference_;
  std::unique_ptr<reference::ReferenceTracer> tracer_;
};

}  // namespace isotrace::test
