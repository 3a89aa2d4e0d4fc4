// ---- supersample.glsl: common/march/supersample.h, the pixel's n x n samples in the pattern
// documented there (sample s = a n + b at x = (a n + b + 1/2) / n^2, y = ((n - 1 - b) n + a +
// 1/2) / n^2 within the pixel), each with its tree of secondary rays. The colour is their mean;
// t, the normal and the invalid roots are the pixel centre's (the middle sample for odd n,
// traced once more for even n).

Ray sample_ray(CameraData cam, int width, int height, int i, int j, int s, int n) {
  int a = s / n;
  int b = s - a * n;
  real count = real(n * n);
  real x = (real(a * n + b) + 0.5) / count;
  real y = (real((n - 1 - b) * n + a) + 0.5) / count;
  real w = real(width);
  real h = real(height);
  real sx = (2.0 * (real(i) + x) / w - 1.0) * cam.tan_half_fov_y * w / h;
  real sy = (1.0 - 2.0 * (real(j) + y) / h) * cam.tan_half_fov_y;
  // Built as primary_ray builds its ray (core.glsl; docs/design.md "Local frames").
  real3 aim = cam.forward + sx * cam.right + sy * cam.up;
  return Ray(cam.eye, normalize_safe(aim), sx * cam.right + sy * cam.up, sqrt(dot3(aim, aim)));
}

PixelResult render_pixel_rays(int i, int j) {
  int n = clamp(rays.samples_per_side, 1, kMaxSamplesPerSide);
  int count = n * n;
  int centre = n % 2 == 1 ? count / 2 : -1;
  PixelResult outp;
  outp.t = infinity();
  outp.normal = real3(0.0);
  outp.invalid = 0u;
  outp.evals = 0u;
  outp.uncertain = 0u;
  outp.splits = 0u;
  real3 sum = real3(0.0);
  // The samples, and for even n the centre after them (k == count), unshaded.
  int ray_count = centre < 0 ? count + 1 : count;
  for (int k = 0; k < ray_count; ++k) {
    bool shaded = k < count;
    Ray ray = shaded ? sample_ray(sc.camera, sc.width, sc.height, i, j, k, n)
                     : primary_ray(sc.camera, sc.width, sc.height, i, j);
    PixelResult px = render_ray_bounced(ray, shaded);
    if (shaded) sum += real3(px.rgba.x, px.rgba.y, px.rgba.z);
    outp.evals += px.evals;
    outp.uncertain += px.uncertain;
    outp.splits += px.splits;
    if (k == centre || !shaded) {
      outp.t = px.t;
      outp.normal = px.normal;
      outp.invalid = px.invalid;
    }
  }
  real scale = 1.0 / real(count);
  outp.rgba = vec4(vec3(sum.x * scale, sum.y * scale, sum.z * scale), 1.0);
  return outp;
}
