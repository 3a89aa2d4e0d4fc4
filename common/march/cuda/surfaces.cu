// ---- surfaces.cu: the surfaces as the marching core sees them (march_core.h, template
// parameter S): its member functions call the generated dispatch above, in the march's scalar
// Real and its vector (the preamble's aliases).
struct SceneSurfaces {
  // @splice shape
  __device__ Real f(int k, isotrace::core::Vec3<Real> p) const { return surface_f(k, p); }
  // @splice f_dfdt
  // @splice f_range
  // @splice f_affine
  // @splice f_slope_range
  // @splice ray_poly
  __device__ isotrace::core::Vec3<Real> grad(int k, isotrace::core::Vec3<Real> p) const {
    return surface_grad(k, p);
  }
};
