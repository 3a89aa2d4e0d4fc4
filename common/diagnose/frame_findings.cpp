// After a render: an image with no hit pixel is never returned in silence. The frame says
// only that nothing was hit; the probe (march_probe.cpp) says why, where it can.
#include "common/diagnose/findings.h"

namespace isotrace {

std::vector<Warning> frame_warnings(const Plan& plan, const Frame& frame, const std::string& path) {
  // A frame without Z (--channels display) has no hit mask to find empty.
  if (!frame.has_depth()) return {};
  for (size_t k = 0; k < frame.pixel_count(); ++k)
    if (frame.hit(k)) return {};
  const SourceLocation file{plan.scene_path, 0, 0};
  const std::string pixels = std::to_string(frame.width) + "x" + std::to_string(frame.height);
  std::vector<Warning> out;
  if (!plan.has_implicit()) {
    out.push_back({"empty-image",
                   "the " + path + " image (" + pixels +
                       ") has no hit pixel: no sphere or plane of the scene is in view",
                   file, "image"});
    return out;
  }
  const ProbeCounts probe = probe_march(plan);
  const std::string of_rays = " of " + std::to_string(probe.rays) + " probe rays";
  if (probe.rays_in_bounds == 0) {
    out.push_back({"probe-outside-bounds",
                   "none" + of_rays +
                       " spread over the image met the bounds of an implicit surface: the "
                       "bounds are out of view",
                   file, "camera"});
  } else if (probe.samples > 0 && probe.samples_not_finite == probe.samples) {
    out.push_back({"probe-not-finite",
                   "every one of the " + std::to_string(probe.samples) + " samples of f taken by " +
                       std::to_string(probe.rays_in_bounds) + of_rays +
                       " that met the bounds was NaN or infinite (in float, as the paths "
                       "compute): there is no sign change to find",
                   file, "surface"});
  }
  if (probe.rays_cut_short > 0)
    out.push_back({"probe-max-steps",
                   std::to_string(probe.rays_cut_short) + " of the " +
                       std::to_string(probe.rays_in_bounds) +
                       " probe rays that met the bounds "
                       "stopped at max_steps = " +
                       std::to_string(plan.march.max_steps) +
                       " before leaving them: the step is too short to cross the bounds",
                   file, "march.step"});
  std::string summary = "the " + path + " image (" + pixels + ") has no hit pixel";
  if (out.empty())
    summary +=
        ": the probe found no march cut short and no sample that was not finite, so f "
        "has no root the march can see in the part of its bounds in view";
  out.insert(out.begin(), Warning{"empty-image", summary, file, "image"});
  return out;
}

}  // namespace isotrace
