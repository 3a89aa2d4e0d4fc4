#include "common/cpu/extension_evaluator.h"

#include <stdexcept>

#include "common/error.h"

namespace isotrace {
namespace {

using core::Affine;
using core::Range;
using expr::Op;

// The operations of one extension, by the names its generated code calls.
template <class R>
struct RangeOps {
  using V = Range<R>;
  static V point(R v) { return core::r_point(v); }
  static V segment(R t0, R t1) { return core::r_segment(t0, t1); }
  static V add(V a, V b) { return core::r_add(a, b); }
  static V mul(V a, V b) { return core::r_mul(a, b); }
  static V apply(Op op, V a, V b) {
    switch (op) {
      case Op::add:
        return core::r_add(a, b);
      case Op::sub:
        return core::r_sub(a, b);
      case Op::mul:
        return core::r_mul(a, b);
      case Op::div:
        return core::r_div(a, b);
      case Op::neg:
        return core::r_neg(a);
      case Op::pow:
        return core::r_pow(a, b);
      case Op::sin:
        return core::r_sin(a);
      case Op::cos:
        return core::r_cos(a);
      case Op::tan:
        return core::r_tan(a);
      case Op::asin:
        return core::r_asin(a);
      case Op::acos:
        return core::r_acos(a);
      case Op::atan:
        return core::r_atan(a);
      case Op::atan2:
        return core::r_atan2(a, b);
      case Op::exp:
        return core::r_exp(a);
      case Op::log:
        return core::r_log(a);
      case Op::sqrt:
        return core::r_sqrt(a);
      case Op::abs:
        return core::r_abs(a);
      case Op::min:
        return core::r_min(a, b);
      case Op::max:
        return core::r_max(a, b);
      case Op::floor:
        return core::r_floor(a);
      case Op::sign:
        return core::r_sign(a);
      case Op::constant:
      case Op::input:
      case Op::param:
        break;
    }
    throw std::logic_error("a leaf has no range operation");
  }
};

template <class R>
struct AffineOps {
  using V = Affine<R>;
  static V point(R v) { return core::a_point(v); }
  static V segment(R t0, R t1) { return core::a_segment(t0, t1); }
  static V add(V a, V b) { return core::a_add(a, b); }
  static V mul(V a, V b) { return core::a_mul(a, b); }
  static V apply(Op op, V a, V b) {
    switch (op) {
      case Op::add:
        return core::a_add(a, b);
      case Op::sub:
        return core::a_sub(a, b);
      case Op::mul:
        return core::a_mul(a, b);
      case Op::div:
        return core::a_div(a, b);
      case Op::neg:
        return core::a_neg(a);
      case Op::pow:
        return core::a_pow(a, b);
      case Op::sin:
        return core::a_sin(a);
      case Op::cos:
        return core::a_cos(a);
      case Op::tan:
        return core::a_tan(a);
      case Op::asin:
        return core::a_asin(a);
      case Op::acos:
        return core::a_acos(a);
      case Op::atan:
        return core::a_atan(a);
      case Op::atan2:
        return core::a_atan2(a, b);
      case Op::exp:
        return core::a_exp(a);
      case Op::log:
        return core::a_log(a);
      case Op::sqrt:
        return core::a_sqrt(a);
      case Op::abs:
        return core::a_abs(a);
      case Op::min:
        return core::a_min(a, b);
      case Op::max:
        return core::a_max(a, b);
      case Op::floor:
        return core::a_floor(a);
      case Op::sign:
        return core::a_sign(a);
      case Op::constant:
      case Op::input:
      case Op::param:
        break;
    }
    throw std::logic_error("a leaf has no affine operation");
  }
};

template <class V>
struct OpsOf;
template <class R>
struct OpsOf<Range<R>> {
  using type = RangeOps<R>;
};
template <class R>
struct OpsOf<Affine<R>> {
  using type = AffineOps<R>;
};

}  // namespace

template <class R, class V>
ExtensionEvaluator<R, V>::ExtensionEvaluator(const expr::Program& program)
    : program_(&program), values_(program.code.size()) {
  if (program.outputs.size() != 1)
    throw Error("the extension of a surface needs a program of one output");
}

template <class R, class V>
V ExtensionEvaluator<R, V>::run(core::Vec3<R> o, core::Vec3<R> d, R t0, R t1, const R* params) {
  using Ops = typename OpsOf<V>::type;
  // As the generated code forms them: x = o.x + t d.x, each component apart.
  const V t = Ops::segment(t0, t1);
  const V point[3] = {Ops::add(Ops::point(o.x), Ops::mul(t, Ops::point(d.x))),
                      Ops::add(Ops::point(o.y), Ops::mul(t, Ops::point(d.y))),
                      Ops::add(Ops::point(o.z), Ops::mul(t, Ops::point(d.z)))};
  const R direction[3] = {d.x, d.y, d.z};
  const std::vector<expr::Instr>& code = program_->code;
  for (size_t i = 0; i < code.size(); ++i) {
    const expr::Instr& in = code[i];
    switch (in.op) {
      case Op::constant:
        values_[i] = Ops::point(R(in.value));
        break;
      case Op::input:
        values_[i] = in.index < 3 ? point[in.index] : Ops::point(direction[in.index - 3]);
        break;
      case Op::param:
        values_[i] = Ops::point(params[in.index]);
        break;
      default:
        values_[i] = Ops::apply(in.op, values_[size_t(in.a)],
                                in.b >= 0 ? values_[size_t(in.b)] : Ops::point(R(0)));
    }
  }
  return values_[size_t(program_->outputs[0])];
}

template class ExtensionEvaluator<float, core::Range<float>>;
template class ExtensionEvaluator<double, core::Range<double>>;
template class ExtensionEvaluator<float, core::Affine<float>>;
template class ExtensionEvaluator<double, core::Affine<double>>;

}  // namespace isotrace
