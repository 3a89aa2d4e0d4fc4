// Everything the later stages need of one implicit surface's expression: the simplified
// expression, its symbolic derivatives, and its SSA programs (f; f with df/dt; grad f; the
// coefficients of f along a ray, where f is a polynomial).
#pragma once

#include <array>
#include <string>
#include <string_view>
#include <vector>

#include "common/error.h"
#include "common/expr/program.h"

namespace isotrace::expr {

struct SurfaceCode {
  std::string source;                      // as written in the scene
  std::string simplified;                  // f after constant folding and algebraic simplification
  std::string df_dx, df_dy, df_dz, df_dt;  // simplified derivatives, printed
  Program f;                               // outputs {"f"}; reads x y z
  Program f_dfdt;  // outputs {"f", "df_dt"}; reads x y z dx dy dz; df/dt = grad f . d
  Program grad;    // outputs {"gx", "gy", "gz"}
  // f(o + t d) as a polynomial in t (ray_polynomial.h): its degree, or -1 and why not.
  int ray_degree = -1;
  std::string not_polynomial;
  Program ray_poly;  // outputs {"c0", ..., "c<degree>"}; reads x y z as o, dx dy dz as d
};

// Parses, simplifies and differentiates `text`. `params` are the names an expression may use
// besides x, y, z (their index in this list is Instr::index). Errors are isotrace::Error whose
// message shows the expression with a caret under the offending column; `where` locates the
// expression's text in its file (the column is added to it).
// df/dt alone (outputs {"df_dt"}): the second output of `code.f_dfdt`, whose interval
// extension bounds the slope along a ray segment (segment tracing, the `lipschitz` test).
// Throws isotrace::Error if no program of df/dt was compiled.
Program slope_program(const SurfaceCode& code);

//
// `origin` is the origin of the frame the programs are written in: they compute f(origin + p)
// for the p they read, the substitution x -> origin.x + x made symbolically before the graph
// simplifies, so that f written around a far centre ((x - 10000)^2) folds to small
// coordinates (x^2) and loses nothing to float (docs/design.md "Local frames").
SurfaceCode compile_surface(std::string_view text, const std::vector<std::string>& params,
                            const SourceLocation& where = {},
                            const std::array<double, 3>& origin = {0.0, 0.0, 0.0});

}  // namespace isotrace::expr
