// ---- main_compute.glsl: the `glsl-compute` path, the same marcher as a compute shader writing
// the same textures as the fragment path's render targets (as images), so both read back alike.
// Tiles of the program's work group (8x8 unless asked otherwise): neighbouring rays take nearly
// the same march, which keeps a tile's invocations in step; the grid covers the image and the
// invocations past its edge return at once. The printer writes the layout line here.

// @splice work_group
// @splice-begin frame_outputs
layout(binding = 0, rgba32f) uniform writeonly image2D o_rgba;
layout(binding = 1, rgba32f) uniform writeonly image2D o_normal_t;
layout(binding = 2, rgba32ui) uniform writeonly uimage2D o_counts;
// @splice-end frame_outputs

void main() {
  ivec2 px = ivec2(gl_GlobalInvocationID.xy);
  if (px.x >= sc.width || px.y >= sc.height) return;
  // Texel row r holds image row j = r (top first), as in the fragment path.
  PixelResult r = render_pixel(px.x, px.y);
  // @splice-begin frame_writes
  imageStore(o_rgba, px, r.rgba);
  imageStore(o_normal_t, px, vec4(vec3(r.normal), float(r.t)));  // float in either precision
  imageStore(o_counts, px, uvec4(r.evals, r.invalid, r.uncertain, r.splits));
  // @splice-end frame_writes
}
