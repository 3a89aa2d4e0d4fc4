#include "common/codegen/target.h"

namespace isotrace::codegen {

std::string_view name_of(Target target) {
  switch (target) {
    case Target::glsl_fragment:
      return "glsl-fragment";
    case Target::glsl_compute:
      return "glsl-compute";
    case Target::cuda_kernel:
      return "cuda";
  }
  return "?";
}

std::string_view name_of(Specialization s) {
  return s == Specialization::runtime ? "runtime" : "constants";
}

std::optional<Specialization> parse_specialization(std::string_view name) {
  if (name == "runtime") return Specialization::runtime;
  if (name == "constants") return Specialization::constants;
  return std::nullopt;
}

std::string_view name_of(CudaMath m) {
  switch (m) {
    case CudaMath::precise:
      return "precise";
    case CudaMath::fmad:
      return "fmad";
    case CudaMath::fast:
      return "fast";
  }
  return "?";
}

std::optional<CudaMath> parse_cuda_math(std::string_view name) {
  if (name == "precise") return CudaMath::precise;
  if (name == "fmad") return CudaMath::fmad;
  if (name == "fast") return CudaMath::fast;
  return std::nullopt;
}

const std::vector<std::string>& cuda_math_names() {
  static const std::vector<std::string> names = {"precise", "fmad", "fast"};
  return names;
}

std::string_view name_of(CudaLibm l) {
  return l == CudaLibm::outline ? "outline" : "inline";
}

std::optional<CudaLibm> parse_cuda_libm(std::string_view name) {
  if (name == "inline") return CudaLibm::inline_calls;
  if (name == "outline") return CudaLibm::outline;
  return std::nullopt;
}

const std::vector<std::string>& cuda_libm_names() {
  static const std::vector<std::string> names = {"inline", "outline"};
  return names;
}

std::string_view name_of(Precision p) {
  return p == Precision::f32 ? "float" : "double";
}

std::optional<Precision> parse_precision(std::string_view name) {
  if (name == "float") return Precision::f32;
  if (name == "double") return Precision::f64;
  return std::nullopt;
}

const std::vector<std::string>& precision_names() {
  static const std::vector<std::string> names = {"float", "double"};
  return names;
}

const std::vector<std::string>& specialization_names() {
  static const std::vector<std::string> names = {"runtime", "constants"};
  return names;
}

}  // namespace isotrace::codegen
