// The reference over a whole image: every pixel's ray traced by ReferenceTracer, rows spread
// over threads; and the Frame made from it, so that the reference is a Path like the others.
#pragma once

#include <functional>

#include "common/image/frame.h"
#include "common/plan.h"
#include "common/reference/reference_image.h"
#include "common/reference/reference_tracer.h"

namespace isotrace {

using reference::ReferenceOptions;

// Every pixel of the plan's image. Throws isotrace::Error (on the caller's thread) when the
// plan exceeds the marching core's limits.
ReferenceImage render_reference(const Plan& plan, const ReferenceOptions& options = {});

// The Frame of a reference image: z = t of certified roots (+inf for none and for uncertain
// pixels), the normal, steps = interval evaluations, and Lambert shading from the plan's lights
// (no specular, no shadows: the reference's product is t, not the picture). Uncertain pixels
// get the background colour; their count is in the metadata ("reference.uncertain"), their
// places in the ReferenceImage.
Frame reference_frame(const Plan& plan, const ReferenceImage& image);

// "Does any surface have a root with t in [t_lo, t_hi] on the ray of pixel k (top row first)?"
// answered by the reference (ReferenceTracer::probe): the RootProbe of compare/accuracy.h.
// The plan must outlive it; one caller at a time.
std::function<RootStatus(size_t pixel, double t_lo, double t_hi)> reference_probe(
    const Plan& plan, const ReferenceOptions& options = {});

}  // namespace isotrace
