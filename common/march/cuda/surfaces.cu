// ---- surfaces.cu: the surfaces as the marching core sees them (march_core.h, template
// parameter S): its member functions call the generated dispatch above.
struct SceneSurfaces {
  __device__ float f(int k, Vec3f p) const { return surface_f(k, p); }
// @splice f_dfdt
// @splice f_range
// @splice f_affine
// @splice f_slope_range
// @splice ray_poly
  __device__ Vec3f grad(int k, Vec3f p) const { return surface_grad(k, p); }
};
