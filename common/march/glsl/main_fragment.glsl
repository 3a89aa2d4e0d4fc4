// ---- main_fragment.glsl: the `glsl` path, one fragment per pixel over a full-screen triangle
// (Singh style). Every Frame channel has its own float (or uint) render target.

// @splice-begin frame_outputs
layout(location = 0) out vec4 o_rgba;      // linear shaded colour, alpha 1
layout(location = 1) out vec4 o_normal_t;  // unit normal (unflipped) and t of the hit
layout(location = 2) out uvec4 o_counts;   // evaluations, invalid roots, uncertain leaves, splits
// @splice-end frame_outputs

void main() {
  // Texel row r holds image row j = r (docs/design.md: j counts rows from the top), so the
  // readback copies straight into a Frame with no flip; a window that shows the texture flips v.
  ivec2 px = ivec2(gl_FragCoord.xy);
  PixelResult r = render_pixel(px.x, px.y);
  // @splice-begin frame_writes
  o_rgba = r.rgba;
  o_normal_t = vec4(vec3(r.normal), float(r.t));  // float in either precision
  o_counts = uvec4(r.evals, r.invalid, r.uncertain, r.splits);
  // @splice-end frame_writes
}
