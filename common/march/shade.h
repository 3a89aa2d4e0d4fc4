// Local shading: Lambert diffuse plus Blinn-Phong specular from one light. The loop over the
// lights, and the shadow rays, live in march_core.h because a shadow ray is a trace.
#pragma once

#include "common/march/scene_data.h"

namespace isotrace::core {

// The normal turned towards the viewer. Frames store the normal as the gradient gives it
// (unflipped), so that paths can be compared on it; only shading needs the facing side.
template <class R>
ISOTRACE_HD inline Vec3<R> face_forward(Vec3<R> n, Vec3<R> dir) {
  return dot(n, dir) > R(0) ? -n : n;
}

// The light's contribution at a point with facing normal n, unit direction to the light l and
// unit direction to the eye v. Zero when the light is behind the surface.
template <class R>
ISOTRACE_HD inline Vec3<R> blinn_phong(const MaterialData<R>& mat, Vec3<R> light_color, Vec3<R> n,
                                       Vec3<R> l, Vec3<R> v) {
  const R n_dot_l = dot(n, l);
  if (!(n_dot_l > R(0))) return Vec3<R>{R(0), R(0), R(0)};
  const Vec3<R> h = normalize(l + v);
  const R n_dot_h = core_max(dot(n, h), R(0));
  const R specular = mat.specular * core_pow(n_dot_h, mat.shininess);
  const Vec3<R> diffuse = (mat.diffuse * n_dot_l) * mat.color;
  return light_color * (diffuse + Vec3<R>{specular, specular, specular});
}

// Painted over a pixel whose ray met an invalid root before its first valid hit (the poster's
// figure c, middle), when SceneData::highlight_invalid is set.
template <class R>
ISOTRACE_HD inline Vec3<R> invalid_highlight() {
  return Vec3<R>{R(1), R(0), R(1)};
}

}  // namespace isotrace::core
