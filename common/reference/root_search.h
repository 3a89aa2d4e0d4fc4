// The certified first root of f(o + t d) on [t0, t1], by depth-first interval bisection (left
// half first, so the first root is the first one certified) with interval Newton where f is
// monotone.
//
// Over each sub-interval T, with F and F' the enclosures of f and df/dt:
//   0 not in F                          no root in T (a point where f is undefined is no root)
//   f is C^1 on T and 0 not in F'       f is monotone: interval Newton N = m - f(m) / F'
//                                       either empties T (no root) or, once N lies inside T,
//                                       proves exactly one root there and narrows it to the
//                                       tolerance
//   f is C^1 on T, 0 in F'              mean-value form f(m) + F' (T - m): excludes roots
//                                       near a tangency, where F itself is too wide
//   width(T) <= tolerance               a root if f is continuous and defined on T and its
//                                       signs at the ends are certified opposite (IVT);
//                                       otherwise UNCERTAIN: a double root, a tangent ray, a
//                                       pole or jump that the enclosures cannot tell apart
//                                       from a root
//   otherwise                           split T in halves
// "C^1 on T": f and df/dt are both defined and free of jumps on T (their enclosures say so),
// and df/dt is bounded.
//
// Uncertain stops the search: a root after it could not be called the first one. The budget
// of evaluations (each interval or point evaluation counts one) makes every search finite.
#pragma once

#include <cstdint>

#include "common/reference/ray_function.h"
#include "common/reference/reference_image.h"

namespace isotrace::reference {

struct RootSearchOptions {
  double tolerance = 1e-10;                // final width of a root's enclosure, in t
  std::uint32_t max_evaluations = 100000;  // of fn, counted from its current count
};

struct RootSearchResult {
  RootStatus status = RootStatus::none;
  // root: the enclosure of the first root; uncertain: t_lo is where certainty ends (no root
  // before it), t_hi the end of the search.
  double t_lo = 0.0, t_hi = 0.0;
};

RootSearchResult first_root(RayFunction& fn, double t0, double t1,
                            const RootSearchOptions& options);

}  // namespace isotrace::reference
