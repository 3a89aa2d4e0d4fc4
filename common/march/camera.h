// Primary rays, exactly as docs/design.md "Camera and pixels" defines them, so that every path
// shoots the same ray through pixel (i, j): i counts columns from the left, j rows from the top.
#pragma once

#include "common/march/scene_data.h"

namespace isotrace::core {

template <class R>
struct Ray {
  Vec3<R> origin;
  Vec3<R> dir;  // unit length; t is distance from the origin
  // A primary ray's direction before normalisation is forward + lateral, of length aim_length
  // (sx right + sy up', below): what a surface's local frame places the ray by
  // (SurfaceData::view_origin, docs/design.md "Local frames"), since lateral is small and
  // exact to float where the sum is not. A ray that does not leave the eye (a shadow ray) has
  // aim_length 0 and is placed by its origin alone.
  Vec3<R> lateral;
  R aim_length;
};

template <class R>
ISOTRACE_HD inline Ray<R> primary_ray(const CameraData<R>& cam, int width, int height, int i,
                                      int j) {
  const R w = R(width);
  const R h = R(height);
  const R sx = (R(2) * (R(i) + R(0.5)) / w - R(1)) * cam.tan_half_fov_y * w / h;
  const R sy = (R(1) - R(2) * (R(j) + R(0.5)) / h) * cam.tan_half_fov_y;
  const Vec3<R> aim = cam.forward + sx * cam.right + sy * cam.up;
  return Ray<R>{cam.eye, normalize(aim), sx * cam.right + sy * cam.up, length(aim)};
}

}  // namespace isotrace::core
