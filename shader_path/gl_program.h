// A linked GL program for one plan and variant: its generated source checked by glslang, then
// compiled by the driver. A program specialised on `runtime` reads the scene and the parameters
// from the uniform block IsoData (binding 0), whose buffer this object owns and fills.
#pragma once

#include <glad/gl.h>

#include <string_view>
#include <vector>

#include "common/codegen/program.h"
#include "common/plan.h"
#include "shader_path/block_relocation.h"
#include "shader_path/glsl_emitter.h"

namespace isotrace::glsl {

class GlProgram {
 public:
  // Needs a current GL context. Throws isotrace::Error against the scene (glslang first; the
  // driver's own log, mapped the same way, should glslang pass what the driver refuses).
  GlProgram(const Plan& plan, Variant variant, codegen::ProgramText source);
  ~GlProgram();
  GlProgram(const GlProgram&) = delete;
  GlProgram& operator=(const GlProgram&) = delete;

  GLuint id() const { return program_; }
  Variant variant() const { return variant_; }
  const codegen::ProgramText& source() const { return source_; }
  // The size of the program's uniform block as the driver laid it out (0: none, the program is
  // specialised on constants), and a member's offset in it (-1: no such member).
  GLint uniform_block_size() const;
  GLint uniform_offset(const char* name) const;
  // The compute variant's work-group size as the linked program reports it (what a dispatch
  // must divide the image by); {1, 1} for the fragment variant.
  ComputeGroup work_group() const { return work_group_; }

  // Before a draw: the run-time data of `program` (the description this program was printed
  // from) into the uniform block, bound at its binding. Nothing for a program of constants.
  void bind_data(const codegen::GpuProgram& program);
  // The uniform block's members as the driver placed them against the host's std140 packing,
  // read at the first bind_data (empty before, and for a program of constants).
  const BlockLayout& block_layout() const { return layout_; }

 private:
  BlockLayout read_block_layout(const codegen::GpuProgram& program) const;

  Variant variant_;
  codegen::ProgramText source_;
  GLuint program_ = 0;
  ComputeGroup work_group_{1, 1};
  GLuint data_buffer_ = 0;  // the uniform block's buffer, made at the first bind_data
  GLsizeiptr data_size_ = 0;
  BlockLayout layout_;
};

// "0:12(5): error: ..." (Mesa) and "0(12) : error C1008: ..." (NVIDIA) lines of a driver's log.
std::vector<Diagnostic> parse_driver_log(std::string_view log);

}  // namespace isotrace::glsl
