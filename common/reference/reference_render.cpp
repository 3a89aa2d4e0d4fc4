#include "common/reference/reference_render.h"

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <thread>
#include <vector>

#include "common/device_scene.h"
#include "common/path_ids.h"

namespace isotrace {

namespace {

int thread_count(const ReferenceOptions& options, int rows) {
  int n = options.threads > 0 ? options.threads : int(std::thread::hardware_concurrency());
  return std::clamp(n, 1, std::max(rows, 1));
}

std::string number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.9g", v);
  return buf;
}

core::Vec3d vec(const Vec3d& v) {
  return {v[0], v[1], v[2]};
}

// ambient * colour + sum over lights of Lambert's diffuse term, with the normal turned to the
// eye (Frames store it unflipped).
core::Vec3d lambert(const Plan& plan, const Material& m, core::Vec3d p, core::Vec3d n,
                    core::Vec3d dir) {
  const core::Vec3d color = vec(m.color);
  const core::Vec3d nf = core::dot(n, dir) > 0.0 ? -n : n;
  core::Vec3d c = plan.shading.ambient * color;
  for (const Light& light : plan.lights) {
    const core::Vec3d l = core::normalize(vec(light.position) - p);
    const double n_dot_l = core::dot(nf, l);
    if (n_dot_l > 0.0) c += (m.diffuse * n_dot_l) * (vec(light.color) * color);
  }
  return c;
}

}  // namespace

ReferenceImage render_reference(const Plan& plan, const ReferenceOptions& options) {
  const int width = plan.image.width, height = plan.image.height;
  ReferenceImage image;
  image.width = width;
  image.height = height;
  image.pixels.assign(image.pixel_count(), RayRoot{});
  const int n = thread_count(options, height);
  // One tracer per thread, all built here so that a bad plan throws on the caller's thread.
  std::vector<std::unique_ptr<reference::ReferenceTracer>> tracers;
  for (int t = 0; t < n; ++t)
    tracers.push_back(std::make_unique<reference::ReferenceTracer>(plan, options));
  std::atomic<int> next_row{0}, rows_done{0};
  // Only the caller's own worker reports progress, so the callback never runs on two threads.
  auto worker = [&](reference::ReferenceTracer& tracer, bool reports) {
    for (int j = next_row++; j < height; j = next_row++) {
      for (int i = 0; i < width; ++i) image.pixels[image.index(i, j)] = tracer.trace_pixel(i, j);
      const int done = ++rows_done;
      if (reports && options.progress) options.progress(size_t(done), size_t(height));
    }
  };
  std::vector<std::thread> threads;
  for (int t = 1; t < n; ++t) threads.emplace_back(worker, std::ref(*tracers[size_t(t)]), false);
  worker(*tracers[0], true);
  for (auto& th : threads) th.join();

  std::uint64_t total = 0, most = 0;
  for (const RayRoot& p : image.pixels) {
    total += p.evaluations;
    most = std::max<std::uint64_t>(most, p.evaluations);
  }
  image.metadata = plan.options();
  image.metadata["path"] = path_name(PathId::reference);
  image.metadata["reference.relative_tolerance"] = number(options.relative_tolerance);
  image.metadata["reference.max_evaluations"] = std::to_string(options.max_evaluations);
  image.metadata["reference.roots"] = std::to_string(image.count(RootStatus::root));
  image.metadata["reference.none"] = std::to_string(image.count(RootStatus::none));
  image.metadata["reference.uncertain"] = std::to_string(image.count(RootStatus::uncertain));
  image.metadata["reference.evaluations.total"] = std::to_string(total);
  image.metadata["reference.evaluations.max"] = std::to_string(most);
  return image;
}

Frame reference_frame(const Plan& plan, const ReferenceImage& image) {
  Frame frame(image.width, image.height);
  frame.metadata = image.metadata;
  const core::CameraData<double> cam = make_scene_data<double>(plan).camera;
  const Vec3d bg = plan.shading.background;
  for (int j = 0; j < image.height; ++j)
    for (int i = 0; i < image.width; ++i) {
      const size_t k = image.index(i, j);
      const RayRoot& p = image.pixels[k];
      frame.steps[k] = p.evaluations;
      core::Vec3d c{bg[0], bg[1], bg[2]};
      if (p.status == RootStatus::root) {
        const core::Ray<double> ray = core::primary_ray(cam, image.width, image.height, i, j);
        const core::Vec3d n{p.normal[0], p.normal[1], p.normal[2]};
        frame.z[k] = float(p.t);
        frame.nx[k] = float(n.x);
        frame.ny[k] = float(n.y);
        frame.nz[k] = float(n.z);
        c = lambert(plan, plan.surfaces[size_t(p.surface)].surface.material,
                    core::along(ray.origin, ray.dir, p.t), n, ray.dir);
      }
      frame.rgba[4 * k + 0] = float(c.x);
      frame.rgba[4 * k + 1] = float(c.y);
      frame.rgba[4 * k + 2] = float(c.z);
      frame.rgba[4 * k + 3] = 1.0f;
    }
  return frame;
}

std::function<RootStatus(size_t, double, double)> reference_probe(const Plan& plan,
                                                                  const ReferenceOptions& options) {
  auto tracer = std::make_shared<reference::ReferenceTracer>(plan, options);
  return [tracer](size_t k, double t_lo, double t_hi) {
    const int w = tracer->scene().width;
    return tracer->probe(tracer->pixel_ray(int(k % size_t(w)), int(k / size_t(w))), t_lo, t_hi);
  };
}

}  // namespace isotrace
