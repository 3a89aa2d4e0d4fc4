// Supersampling: the pixel entry point of a program for a scene that asks for more than one
// ray per pixel (image.samples > 1, or secondary rays). The one place where the C++ core makes
// the rays of a pixel's samples; the GLSL twin is common/march/glsl/supersample.glsl.
//
// The pattern (docs/design.md "Secondary rays and supersampling"): samples = n^2, and sample
// s = a n + b (a = s / n, b = s mod n) lies at
//     x = (a n + b + 1/2) / n^2,   y = ((n - 1 - b) n + a + 1/2) / n^2
// within the pixel, x from its left edge and y from its top edge. Every row and every column of
// the n^2 x n^2 sub-grid holds one sample (a rotated grid); n = 2 is the classic rotated-grid
// pattern (offsets +-1/8, +-3/8 from the centre), n = 1 the centre. The offsets are multiples
// of 1/(2 n^2), exact in float, so every path shoots the same rays.
//
// The colour is the mean of the samples. t, the normal and the invalid roots are the pixel
// centre's, the ray primary_ray gives and the reference certifies: for odd n the centre is the
// pattern's middle sample, for even n it is traced once more (no shading). Evaluations,
// splits and uncertain leaves add up over every ray the pixel traced.
#pragma once

#include "common/march/secondary.h"

namespace isotrace::core {

// The ray of sample s (of n x n) of pixel (i, j): primary_ray's formula at (i + x, j + y).
template <class R>
ISOTRACE_HD inline Ray<R> sample_ray(const CameraData<R>& cam, int width, int height, int i, int j,
                                     int s, int n) {
  const int a = s / n;
  const int b = s - a * n;
  const R count = R(n * n);
  const R x = (R(a * n + b) + R(0.5)) / count;
  const R y = (R((n - 1 - b) * n + a) + R(0.5)) / count;
  const R w = R(width);
  const R h = R(height);
  const R sx = (R(2) * (R(i) + x) / w - R(1)) * cam.tan_half_fov_y * w / h;
  const R sy = (R(1) - R(2) * (R(j) + y) / h) * cam.tan_half_fov_y;
  // Built as primary_ray builds its ray (camera.h): the local frames place a ray from the eye
  // by its lateral part and aim length (docs/design.md "Local frames").
  const Vec3<R> aim = cam.forward + sx * cam.right + sy * cam.up;
  return Ray<R>{cam.eye, normalize(aim), sx * cam.right + sy * cam.up, length(aim)};
}

// Every sample of pixel (i, j), each with its tree of secondary rays.
template <IntervalTest TEST, Refiner REFINE, class R, class S>
ISOTRACE_HD inline PixelResult<R> render_pixel_rays(const SceneData<R>& sc,
                                                    const ExtraRaysData<R>& xr, const S& s, int i,
                                                    int j) {
  const int n = core_clamp(xr.samples_per_side, 1, kMaxSamplesPerSide);
  const int count = n * n;
  const int centre = n % 2 == 1 ? count / 2 : -1;
  PixelResult<R> out;
  out.t = infinity<R>();
  out.normal = Vec3<R>{R(0), R(0), R(0)};
  out.invalid = 0u;
  out.evals = 0u;
#if ISOTRACE_HOST_TALLY
  out.samples = 0u;
#endif
  out.uncertain = 0u;
  out.splits = 0u;
  Vec3<R> sum{R(0), R(0), R(0)};
  // The samples, and for even n the centre after them (k == count), unshaded.
  const int rays = centre < 0 ? count + 1 : count;
  for (int k = 0; k < rays; ++k) {
    const bool shaded = k < count;
    const Ray<R> ray = shaded ? sample_ray(sc.camera, sc.width, sc.height, i, j, k, n)
                              : primary_ray(sc.camera, sc.width, sc.height, i, j);
    const PixelResult<R> px = render_ray_bounced<TEST, REFINE>(sc, xr, s, ray, shaded);
    if (shaded) sum += Vec3<R>{px.rgba[0], px.rgba[1], px.rgba[2]};
    out.evals += px.evals;
#if ISOTRACE_HOST_TALLY
    out.samples += px.samples;
#endif
    out.uncertain += px.uncertain;
    out.splits += px.splits;
    if (k == centre || !shaded) {
      out.t = px.t;
      out.normal = px.normal;
      out.invalid = px.invalid;
    }
  }
  const R scale = R(1) / R(count);
  out.rgba[0] = sum.x * scale;
  out.rgba[1] = sum.y * scale;
  out.rgba[2] = sum.z * scale;
  out.rgba[3] = R(1);
  return out;
}

}  // namespace isotrace::core
