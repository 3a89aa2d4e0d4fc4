#include "cuda_path/kernel_source.h"

namespace isotrace::cuda {

codegen::GpuProgram describe_kernel(const Plan& plan, const KernelOptions& options) {
  codegen::ProgramOptions o;
  o.target = codegen::Target::cuda_kernel;
  o.specialize = options.specialize;
  o.group_x = options.block_x;
  o.group_y = options.block_y;
  o.highlight_invalid = options.highlight_invalid || plan.shading.highlight_invalid;
  o.precision = options.precision;
  o.channels = options.channels;
  o.count_samples_only = options.count_samples_only;
  return codegen::describe_program(plan, o);
}

KernelSource kernel_source_of(const codegen::GpuProgram& program) {
  KernelSource ks;
  ks.text = codegen::print_program(program).text();
  ks.scene_name = program.scene_name;
  ks.scene_path = program.scene_path;
  ks.precision = program.options.precision;
  return ks;
}

KernelSource generate_kernel_source(const Plan& plan, const KernelOptions& options) {
  return kernel_source_of(describe_kernel(plan, options));
}

}  // namespace isotrace::cuda
