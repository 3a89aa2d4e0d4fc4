#include "compare/harness/accuracy.h"

#include "common/image/frame_channels.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <list>
#include <memory>
#include <mutex>
#include <vector>

#include "common/error.h"
#include "common/reference/reference_render.h"
#include "common/stats/percentile.h"

namespace isotrace {

namespace {

DtStats summarise(std::vector<double> v) {
  DtStats s;
  s.n = v.size();
  if (v.empty()) return s;
  std::sort(v.begin(), v.end());
  double sum = 0;
  for (double x : v) sum += x;
  s.mean = sum / double(v.size());
  // The percentiles every report uses (common/stats: linear between closest ranks).
  s.median = stats::percentile_sorted(v, 0.5);
  s.p99 = stats::percentile_sorted(v, 0.99);
  s.max = v.back();
  return s;
}

// What the reference depends on: everything of the plan but its march and shading options,
// and the bounds (which Plan::options() does not print).
std::string geometry_key(const Plan& plan) {
  std::string key;
  for (const auto& [name, value] : plan.options())
    if (name.rfind("march.", 0) != 0 && name.rfind("shading.", 0) != 0)
      key += name + "=" + value + "\n";
  char buf[256];
  for (const PlannedSurface& s : plan.surfaces) {
    const Bounds& b = s.surface.bounds;
    std::snprintf(buf, sizeof buf,
                  "bounds %d %.17g %.17g %.17g %.17g %.17g %.17g %.17g %.17g %.17g %.17g\n",
                  int(b.kind), b.center[0], b.center[1], b.center[2], b.radius, b.min[0], b.min[1],
                  b.min[2], b.max[0], b.max[1], b.max[2]);
    key += buf;
  }
  return key;
}

}  // namespace

double AccuracyOptions::threshold(double t_ref) const {
  return std::max(tolerance_factor * tolerance, relative * std::fabs(t_ref));
}

AccuracyOptions accuracy_options_for(const Plan& plan) {
  AccuracyOptions o;
  o.tolerance = plan.march.tolerance;
  return o;
}

AccuracyReport measure_accuracy(const Frame& path, const ReferenceImage& reference,
                                const AccuracyOptions& options, const RootProbe& probe) {
  if (path.width != reference.width || path.height != reference.height)
    throw Error("accuracy: the path's frame is " + std::to_string(path.width) + "x" +
                    std::to_string(path.height) + " but the reference is " +
                    std::to_string(reference.width) + "x" + std::to_string(reference.height),
                {}, "accuracy");
  // Accuracy reads Z and the hit mask: --channels full or depth, never display.
  require_depth(path, "accuracy");
  AccuracyReport r;
  r.options = options;
  r.pixels = path.pixel_count();
  std::vector<double> dts;
  for (size_t k = 0; k < r.pixels; ++k) {
    const RayRoot& ref = reference.pixels[k];
    if (ref.status == RootStatus::uncertain) {
      ++r.uncertain;
      continue;
    }
    const bool hit = path.hit(k);
    const double z = path.z[k];
    const bool has_root = ref.status == RootStatus::root;
    const double thr = options.threshold(has_root ? ref.t : z);
    r.reference_roots += has_root;
    r.path_hits += hit;
    bool correct = false;
    if (has_root && !hit) ++r.missed_roots;
    if (!has_root && hit) ++r.false_hits;
    if (has_root && hit) {
      const double dt = z - ref.t;
      if (std::fabs(dt) <= thr) {
        correct = true;
        ++r.correct_hits;
        dts.push_back(std::fabs(dt));
      } else if (dt > 0) {
        ++r.wrong_roots;
      } else {
        ++r.early_hits;
      }
    }
    const std::uint32_t invalid = k < path.invalid.size() ? path.invalid[k] : 0;
    if (invalid == 0) continue;
    ++r.invalid_flagged;
    r.invalid_roots += invalid;
    if (!hit || correct) continue;
    // A hit the path shaded, on a ray where it also met an invalid root, and not the first
    // root: is it a root at all? Before the first root (or on a ray with none) the reference
    // has already certified not; after it, the probe can tell.
    const bool after_first = has_root && z > ref.t;
    const bool is_root = after_first && probe && probe(k, z - thr, z + thr) == RootStatus::root;
    if (!is_root) ++r.invalid_shaded;
  }
  r.compared = r.pixels - r.uncertain;
  r.dt = summarise(std::move(dts));
  return r;
}

std::map<std::string, double> accuracy_fields(const AccuracyReport& r) {
  return {
      {"pixels", double(r.pixels)},
      {"uncertain", double(r.uncertain)},
      {"compared", double(r.compared)},
      {"reference_roots", double(r.reference_roots)},
      {"path_hits", double(r.path_hits)},
      {"correct_hits", double(r.correct_hits)},
      {"missed_roots", double(r.missed_roots)},
      {"false_hits", double(r.false_hits)},
      {"early_hits", double(r.early_hits)},
      {"wrong_roots", double(r.wrong_roots)},
      {"wrong_pixels", double(r.missed_roots + r.false_hits + r.early_hits + r.wrong_roots)},
      {"invalid_flagged", double(r.invalid_flagged)},
      {"invalid_roots", double(r.invalid_roots)},
      {"invalid_shaded", double(r.invalid_shaded)},
      {"dt.n", double(r.dt.n)},
      {"dt.mean", r.dt.mean},
      {"dt.median", r.dt.median},
      {"dt.p99", r.dt.p99},
      {"dt.max", r.dt.max},
      {"threshold.absolute", r.options.tolerance_factor * r.options.tolerance},
      {"threshold.relative", r.options.relative},
  };
}

ReferenceAccuracyHook reference_accuracy_hook(const reference::ReferenceOptions& options,
                                              size_t cache_pixels) {
  // A few references, most recently used first. One entry would do for a single cell, but the
  // bench matrix visits sizes innermost (scene, test, refiner, step, size): with two sizes a
  // one-entry cache would render the reference again for every (test, refiner, step) row.
  struct Entry {
    std::string key;
    std::shared_ptr<const ReferenceImage> image;
  };
  struct Cache {
    std::mutex mutex;
    std::list<Entry> entries;
  };
  auto cache = std::make_shared<Cache>();
  return [cache, options, cache_pixels](const Plan& plan, const Frame& frame) {
    const std::string key = geometry_key(plan);
    std::shared_ptr<const ReferenceImage> image;
    double ms = 0.0;
    {
      // One reference at a time: it uses every core already, and a second caller with the
      // same geometry should wait for it rather than render it again.
      std::lock_guard<std::mutex> lock(cache->mutex);
      auto& entries = cache->entries;
      auto it = std::find_if(entries.begin(), entries.end(),
                             [&](const Entry& e) { return e.key == key; });
      if (it != entries.end()) {
        entries.splice(entries.begin(), entries, it);
        image = it->image;
      } else {
        const auto start = std::chrono::steady_clock::now();
        image = std::make_shared<const ReferenceImage>(render_reference(plan, options));
        ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
                 .count();
        entries.push_front(Entry{key, image});
        // Evict the least recently used beyond the budget, always keeping the newest.
        size_t kept = 0;
        for (auto e = entries.begin(); e != entries.end();) {
          kept += e->image->pixel_count();
          if (e != entries.begin() && kept > cache_pixels)
            e = entries.erase(e);
          else
            ++e;
        }
      }
    }
    std::map<std::string, double> fields = accuracy_fields(measure_accuracy(
        frame, *image, accuracy_options_for(plan), reference_probe(plan, options)));
    fields["reference.ms"] = ms;
    fields["reference.uncertain"] = double(image->count(RootStatus::uncertain));
    return fields;
  };
}

}  // namespace isotrace
