// The `reference` path (docs/design.md "Paths"): the certified solver behind the Path interface,
// so that the harness renders it like any other path. Its ReferenceImage (per-pixel status:
// root, none, uncertain) stays available for the accuracy metrics (compare/accuracy.h).
#pragma once

#include "common/path.h"
#include "common/reference/reference_render.h"

namespace isotrace {

class ReferencePath : public Path {
 public:
  // `channels`: the run's channel set (--channels); the reference certifies every ray all the
  // same and keeps only the set's channels of its frame, as the other paths write them.
  explicit ReferencePath(ReferenceOptions options = {}, ChannelSet channels = ChannelSet::full)
      : options_(options), channels_(channels) {}

  std::string name() const override { return path_name(PathId::reference); }
  // e.g. "Intel(R) Xeon(R) ... x 2 threads (double, interval arithmetic)"
  std::string device() const override;
  // gpu_ms and wall_ms are both the render's own time per frame.
  RenderResult render(const Plan& plan, const RenderRequest& request) override;

  // The reference image of the last render (empty before the first).
  const ReferenceImage& last_image() const { return last_; }

 private:
  ReferenceOptions options_;
  ChannelSet channels_;
  ReferenceImage last_;
};

}  // namespace isotrace
