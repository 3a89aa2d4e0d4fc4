// f along a ray as a polynomial in t: where f is a polynomial in x, y, z, f(o + t d) is one in t
// of the same or lower degree, and its coefficients are polynomials in o, d and the parameters.
// They are generated here symbolically, per surface, as one SSA program that a ray evaluates
// once (the `descartes` test, interval_tests.h). A surface that is not a polynomial in x, y, z
// gets the reason instead.
#pragma once

#include <string>

#include "common/expr/graph.h"
#include "common/expr/program.h"
#include "common/march/ray_poly.h"

namespace isotrace::expr {

// The highest degree in t the `descartes` test takes (its core's array size): Bernstein
// coefficients of degree n cost O(n^2) per interval, and in float their cancellation grows
// with n.
inline constexpr int kMaxRayDegree = core::kMaxRayDegree;

struct RayPolynomial {
  int degree = -1;             // in t; -1: f is not a polynomial in x, y, z (or above the cap)
  std::string not_polynomial;  // why, when degree is -1: "sqrt of x, y, z", "degree 14 > 12"
  // Outputs c0 ... c<degree>, with f(o + t d) = sum c_i t^i. Reads x, y, z as the ray's origin
  // o and dx, dy, dz as its direction; empty when degree is -1.
  Program coefficients;
};

// Expands the node `root` of `g` (adding the coefficients' nodes to g). Iterative over the DAG;
// gives up, with the reason, past kMaxRayDegree or when the expansion grows past a node budget.
RayPolynomial ray_polynomial(Graph& g, NodeId root);

}  // namespace isotrace::expr
