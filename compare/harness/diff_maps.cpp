#include "compare/harness/diff_maps.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "common/error.h"
#include "common/image/frame_check.h"
#include "compare/harness/frame_diff.h"

namespace isotrace {

DiffMaps diff_maps(const Frame& a, const Frame& b) {
  check_frame_buffers(a, "frame a");
  check_frame_buffers(b, "frame b");
  if (a.width != b.width || a.height != b.height || a.has_depth() != b.has_depth() ||
      a.has_colour() != b.has_colour()) {
    throw Error("diff maps need two frames of the same size and channel set");
  }
  // A channel the set lacks has no map: NaN (drawn as "no value"), and no hit mask.
  const bool colour = a.has_colour(), depth = a.has_depth();
  DiffMaps m;
  m.width = a.width;
  m.height = a.height;
  const size_t n = a.pixel_count();
  m.colour.assign(n, std::numeric_limits<float>::quiet_NaN());
  m.has_hits = depth;
  m.abs_dz.assign(n, std::numeric_limits<float>::quiet_NaN());
  m.hits.resize(n);
  for (size_t k = 0; k < n; ++k) {
    if (colour) {
      double worst = 0;
      for (int c = 0; c < 3; ++c)
        worst = std::max(worst, clamped_colour_error(a.rgba[4 * k + c], b.rgba[4 * k + c]));
      m.colour[k] = float(worst);
    }
    if (!depth) continue;
    const bool ha = a.hit(k), hb = b.hit(k);
    m.hits[k] = ha ? (hb ? HitAgreement::both_hit : HitAgreement::only_a)
                   : (hb ? HitAgreement::only_b : HitAgreement::both_miss);
    if (ha && hb) m.abs_dz[k] = std::fabs(a.z[k] - b.z[k]);
  }
  return m;
}

}  // namespace isotrace
