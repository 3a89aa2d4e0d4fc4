// ---- shade.glsl: step 8 and 9 of common/march/march_core.h with common/march/shade.h:
// ambient plus Lambert + Blinn-Phong per light, shadow rays only where the scene asks for them,
// the invalid-root highlight, and the per-pixel result.

// The normal turned towards the viewer. Frames store the unflipped normal; only shading needs
// the facing side. (GLSL's own faceforward() takes its arguments the other way round.)
real3 face_forward(real3 n, real3 dir) { return dot3(n, dir) > 0.0 ? -n : n; }

real3 blinn_phong(MaterialData mat, real3 light_color, real3 n, real3 l, real3 v) {
  real n_dot_l = dot3(n, l);
  if (!(n_dot_l > 0.0)) return real3(0.0);
  real3 h = normalize_safe(l + v);
  real n_dot_h = max(dot3(n, h), 0.0);
  // GLSL has no double pow: the highlight's power is taken in float in either precision (its
  // colour only; the hit, its depth and its normal are the march's).
  real specular = mat.specular * real(pow(float(n_dot_h), float(mat.shininess)));
  real3 diffuse = (mat.diffuse * n_dot_l) * mat.color;
  return light_color * (diffuse + real3(specular, specular, specular));
}

real3 invalid_highlight() { return real3(1.0, 0.0, 1.0); }

// The colour of a hit at p on surface k, seen along dir, with facing normal n.
real3 shade_hit(int k, real3 p, real3 n, real3 dir, inout Tally tally) {
  MaterialData mat = sc.surfaces[k].material;
  real3 color = sc.ambient * mat.color;
  real3 v = -dir;
  for (int li = 0; li < kLightCount; ++li) {
    LightData light = sc.lights[li];
    real3 to_light = light.position - p;
    real dist = sqrt(dot3(to_light, to_light));
    if (!(dist > 0.0)) continue;
    real3 l = to_light * (1.0 / dist);
    if (!(dot3(n, l) > 0.0)) continue;  // behind the surface: no light, and no shadow ray
    // @splice shadow_test
    color += blinn_phong(mat, light.color, n, l, v);
  }
  return color;
}

struct PixelResult {
  vec4 rgba;
  real t;       // +inf: no hit
  real3 normal;   // unit, unflipped; 0 where no hit
  uint evals;      // evaluations of f (or its slope, or its extension), shadow rays included
  uint invalid;    // invalid roots met
  uint uncertain;  // leaves kept on the suspicion of a tangent root
  uint splits;     // bracket-search splits
};

// Steps 2 to 9 for one ray.
PixelResult render_ray(Ray ray) {
  PixelResult outp;
  Tally tally = Tally(0u, 0u, 0u);
  Hit hit = trace_ray(ray, infinity(), tally);
  outp.t = hit.t;
  outp.invalid = hit.invalid;
  real3 color = sc.background;
  outp.normal = real3(0.0);
  if (hit.surface >= 0) {
    real3 p = along(ray.origin, ray.dir, hit.t);
    bool implicit_hit = surface_kind(hit.surface) == kSurfaceImplicit;
    outp.normal = surface_normal(hit.surface, implicit_hit ? hit.point : p);
    real3 n = face_forward(outp.normal, ray.dir);
    color = shade_hit(hit.surface, p, n, ray.dir, tally);
  }
  outp.evals = tally.evals;
  outp.uncertain = tally.uncertain;
  outp.splits = tally.splits;
  if (sc.highlight_invalid != 0 && hit.first_invalid_t < hit.t) color = invalid_highlight();
  outp.rgba = vec4(vec3(color), 1.0);  // the frame's colour is float in either precision
  return outp;
}

// @splice extra_rays
PixelResult render_pixel(int i, int j) {
  // @splice-begin pixel_rays
  return render_ray(primary_ray(sc.camera, sc.width, sc.height, i, j));
  // @splice-end pixel_rays
}
