// The run-time data's std140 layout as the GL driver current on this thread lays it out: every
// member's offset the driver reports is the one the host packs at (common/codegen/data_layout.h),
// so the bytes uploaded are the scene the shader reads. Used with llvmpipe (CI) and with the
// NVIDIA driver (the GPU host). In double too: the block of doubles and dvec3s (32-aligned)
// that a --precision double program reads.
#pragma once

#include <gtest/gtest.h>

#include "common/codegen/program.h"
#include "common/codegen/program_data.h"
#include "glsl_test_support.h"
#include "shader_path/gl_program.h"

namespace isotrace::glsl_test {

// The torus's uniform block as the host packs it: the type the GL path uploads from.
inline codegen::DataTypeRef torus_block(const Plan& plan, codegen::Precision precision) {
  codegen::ProgramOptions o;
  o.target = codegen::Target::glsl_compute;
  o.specialize = codegen::Specialization::runtime;
  o.precision = precision;
  return codegen::glsl_uniform_block_type(codegen::describe_program(plan, o));
}

inline glsl::EmitOptions runtime_options(codegen::Precision precision) {
  glsl::EmitOptions options;
  options.specialize = codegen::Specialization::runtime;
  options.precision = precision;
  return options;
}

inline void expect_driver_std140_offsets_are_the_hosts(
    const std::string& driver, codegen::Precision precision = codegen::Precision::f32) {
  const Plan plan = plan_of("scenes/poster/torus.toml", 64, 36);
  const glsl::EmitOptions options = runtime_options(precision);
  const codegen::DataTypeRef block = torus_block(plan, precision);
  const size_t host_size = codegen::size_of(*block, codegen::LayoutRule::std140);
  for (glsl::Variant variant : {glsl::Variant::fragment, glsl::Variant::compute}) {
    glsl::GlProgram program(plan, variant, glsl::emit_shader(plan, variant, options));
    size_t checked = 0;
    for (const codegen::LeafOffset& leaf :
         codegen::leaf_offsets(*block, codegen::LayoutRule::std140)) {
      const GLint offset = program.uniform_offset(leaf.path.c_str());
      // std140 members are active whether or not the code reads them (GL 4.5, 7.6.2.2).
      ASSERT_GE(offset, 0) << driver << ": " << leaf.path << " is not in the driver's block";
      EXPECT_EQ(size_t(offset), leaf.offset) << driver << ": " << leaf.path;
      ++checked;
    }
    EXPECT_EQ(checked, 326u) << driver;  // SceneData's 324 leaves and the torus's R and r
    // The driver may leave off the last record's padding, never need more than the host packs.
    EXPECT_GE(size_t(program.uniform_block_size()) + 16, host_size) << driver;
    EXPECT_LE(size_t(program.uniform_block_size()), host_size) << driver;
  }
}

// How many members of the torus's block (runtime, compute) the driver current on this thread
// places elsewhere than the host's std140 packing.
inline size_t driver_std140_mismatches(codegen::Precision precision) {
  const Plan plan = plan_of("scenes/poster/torus.toml", 64, 36);
  const codegen::DataTypeRef block = torus_block(plan, precision);
  glsl::GlProgram program(
      plan, glsl::Variant::compute,
      glsl::emit_shader(plan, glsl::Variant::compute, runtime_options(precision)));
  size_t mismatches = 0;
  for (const codegen::LeafOffset& leaf :
       codegen::leaf_offsets(*block, codegen::LayoutRule::std140)) {
    const GLint offset = program.uniform_offset(leaf.path.c_str());
    mismatches += offset >= 0 && size_t(offset) != leaf.offset;
  }
  return mismatches;
}

}  // namespace isotrace::glsl_test
