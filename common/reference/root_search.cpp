#include "common/reference/root_search.h"

#include <algorithm>

#include "common/interval/directed.h"
#include "common/interval/interval_ops.h"

namespace isotrace::reference {

using interval::sub_down;
using interval::sub_up;

namespace {

// Halving from the bounds' diameter down to 1e-10 of it takes ~34 levels; the stack holds one
// pending right half per level, so this is far more than any search needs.
constexpr int kStackCapacity = 256;
constexpr int kMaxNewtonSteps = 60;

// f is C^1 on the interval as far as the enclosures can tell: what the mean value theorem,
// and so interval Newton and the mean-value form, need.
bool smooth(const IntervalValue& f, const IntervalValue& df) {
  return f.continuous_and_defined() && df.continuous_and_defined() && df.count() == 1 &&
         df.hull().finite();
}

// [x.lo - m, x.hi - m], outward.
Interval offset(Interval x, double m) {
  return {sub_down(x.lo, m), sub_up(x.hi, m)};
}

class Search {
 public:
  Search(RayFunction& fn, const RootSearchOptions& o)
      : fn_(fn), tol_(o.tolerance), budget_end_(fn.evaluations() + o.max_evaluations) {}

  RootSearchResult run(double t0, double t1);

 private:
  enum class Newton { no_root, root, stalled };

  bool budget_spent() const { return fn_.evaluations() >= budget_end_; }
  // Signs at both ends certified opposite: with f continuous on x, a root inside (IVT).
  bool ends_bracket(Interval x) {
    return fn_.f(x.lo).certain_sign() * fn_.f(x.hi).certain_sign() < 0;
  }
  Newton newton(Interval& x, IntervalValue df);
  bool mean_value_excludes(Interval x, const IntervalValue& df);
  bool certify_near(Interval& x, bool continuous);

  RayFunction& fn_;
  double tol_;
  double t0_ = 0.0, t1_ = 0.0;
  std::uint32_t budget_end_;
};

// Interval Newton on x where f is C^1 and strictly monotone (0 not in df). Every root of f in x
// stays in N(x) = m - f(m) / df, so x shrinks to N(x) n x without losing one; N(x) inside x
// proves a root (f(lo) and f(hi) then have opposite signs, by the mean value theorem). On
// return x holds what is left, also when the iteration stalls.
Search::Newton Search::newton(Interval& x, IntervalValue df) {
  bool proven = false;
  for (int step = 0; step < kMaxNewtonSteps && !budget_spent(); ++step) {
    const double m = x.mid();
    const IntervalValue fm = fn_.f(m);
    if (fm.maybe_undefined()) return Newton::stalled;
    const Interval q = interval::div(fm, df).hull();  // df excludes 0: one piece
    const Interval n{sub_down(m, q.hi), sub_up(m, q.lo)};
    if (n.hi < x.lo || n.lo > x.hi) return Newton::no_root;
    if (x.lo <= n.lo && n.hi <= x.hi) proven = true;
    const Interval next{std::max(x.lo, n.lo), std::min(x.hi, n.hi)};
    const bool progress = next.width() < 0.75 * x.width();
    x = next;
    if (x.width() <= tol_) {
      if (proven) return Newton::root;
      // Monotone: the end signs decide, when they are certain.
      const int sa = fn_.f(x.lo).certain_sign(), sb = fn_.f(x.hi).certain_sign();
      if (sa * sb > 0) return Newton::no_root;
      return certify_near(x, true) ? Newton::root : Newton::stalled;
    }
    if (!progress) return Newton::stalled;
    IntervalValue fx, dfx;
    fn_.f_dfdt(x, fx, dfx);  // a tighter derivative over the smaller interval
    if (!fx.may_contain_zero()) return Newton::no_root;
    if (!smooth(fx, dfx) || dfx.may_contain_zero()) return Newton::stalled;
    df = dfx;
  }
  return Newton::stalled;
}

// f(x) lies in f(m) + df (x - m) by the mean value theorem; near a tangency this is far
// tighter than the natural enclosure (its excess shrinks with width^2, not width).
bool Search::mean_value_excludes(Interval x, const IntervalValue& df) {
  const double m = x.mid();
  const IntervalValue fm = fn_.f(m);
  if (fm.maybe_undefined()) return false;
  const IntervalValue mv = interval::add(fm, interval::mul(df, IntervalValue(offset(x, m))));
  return !mv.may_contain_zero();
}

// Certifies a root in or next to a final interval x; on success x is its enclosure.
//
// The plain certificate is a sign change across x with f continuous on x. It fails when the root
// sits on an end of x within rounding (f(end) is then not of certain sign), which is common:
// bisection points are round numbers, and so are many roots. So x is also inflated by half the
// tolerance on each side (Rump's epsilon-inflation) to y and tried again, by one Newton step
// (N(y) inside y proves a root and encloses every root in y) and by the sign change across y.
// Everything before x.lo is already proven root-free, so the first root lies in y from x.lo on:
// that is the enclosure returned, at most twice the tolerance wide.
bool Search::certify_near(Interval& x, bool continuous) {
  if (continuous && ends_bracket(x)) return true;
  // Never outside the search span: before t0 lies behind the eye or outside the bounds.
  const Interval y{std::max(t0_, x.lo - 0.5 * tol_), std::min(t1_, x.hi + 0.5 * tol_)};
  IntervalValue f, df;
  fn_.f_dfdt(y, f, df);
  if (!f.continuous_and_defined()) return false;
  if (smooth(f, df) && !df.may_contain_zero()) {
    const double m = y.mid();
    const IntervalValue fm = fn_.f(m);
    const Interval q = interval::div(fm, df).hull();
    const Interval n{sub_down(m, q.hi), sub_up(m, q.lo)};
    if (!fm.maybe_undefined() && y.lo <= n.lo && n.hi <= y.hi && x.lo <= n.hi) {
      x = {std::max(x.lo, n.lo), n.hi};
      return true;
    }
  }
  if (ends_bracket(y)) {
    x = {x.lo, y.hi};
    return true;
  }
  return false;
}

RootSearchResult Search::run(double t0, double t1) {
  t0_ = t0;
  t1_ = t1;
  Interval stack[kStackCapacity];
  int top = 0;
  stack[top++] = {t0, t1};
  while (top > 0) {
    Interval x = stack[--top];
    if (budget_spent()) return {RootStatus::uncertain, x.lo, t1};
    IntervalValue f, df;
    fn_.f_dfdt(x, f, df);
    if (!f.may_contain_zero()) continue;
    if (smooth(f, df)) {
      if (!df.may_contain_zero()) {
        const Newton outcome = newton(x, df);
        if (outcome == Newton::no_root) continue;
        if (outcome == Newton::root) return {RootStatus::root, x.lo, x.hi};
        // Stalled: x has shrunk to where the roots can be; go on by bisection there.
      } else if (mean_value_excludes(x, df)) {
        continue;
      }
    }
    const double m = 0.5 * x.lo + 0.5 * x.hi;
    const bool splittable = x.lo < m && m < x.hi && top + 2 <= kStackCapacity;
    if (x.width() <= tol_ || !splittable) {
      const double certain_until = x.lo;
      if (certify_near(x, f.continuous_and_defined())) return {RootStatus::root, x.lo, x.hi};
      return {RootStatus::uncertain, certain_until, t1};
    }
    stack[top++] = {m, x.hi};  // pushed first, popped last: the nearer half goes first
    stack[top++] = {x.lo, m};
  }
  return {RootStatus::none, t1, t1};
}

}  // namespace

RootSearchResult first_root(RayFunction& fn, double t0, double t1,
                            const RootSearchOptions& options) {
  if (!(t0 <= t1)) return {RootStatus::none, t1, t1};
  return Search(fn, options).run(t0, t1);
}

}  // namespace isotrace::reference
