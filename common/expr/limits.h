// The bounds every expression is held to. The parser checks them while it reads, before any
// structure that grows with the input exists, so that no text can make a later pass (simplifier,
// derivative, printers, emitters, the GPU compilers) spend unbounded time or memory.
//
// Nothing after the parser recurses over the expression: every pass walks the tree or the DAG
// with an explicit stack, so a long flat chain (x + x + ... + x) costs its length in heap, never
// in call stack. The depth bound is only for real nesting (brackets, call arguments, signs,
// exponents), which is where the parser itself recurses.
#pragma once

#include <cstddef>

namespace isotrace::expr {

// Longest expression text. The scene file cap (common/scene/scene_limits.h) is the same size, so
// an expression read from a file can never exceed it; --expr text is held to it too.
inline constexpr std::size_t kMaxExpressionBytes = std::size_t(1) << 20;  // 1 MiB

// Most nodes (operations and operands) of one parse tree. A hand-written surface has a few
// hundred; 20000 leaves room for generated sums of many terms while keeping the emitted shader
// and kernel (three programs, each a line per operation) within what glslang and NVRTC compile
// in seconds.
inline constexpr int kMaxExpressionNodes = 20000;

// Deepest nesting of brackets, call arguments, unary signs and exponents.
inline constexpr int kMaxExpressionDepth = 1000;

// Most transcendental operations (sin, cos, tan, asin, acos, atan, atan2, exp, log, pow) in the
// three programs of one surface together (f, f with df/dt, the gradient), after simplification
// and sharing. Checked by compile_surface once the programs exist, before any code is emitted:
// NVRTC spends about 0.15 s of CPU and 25 MB per such operation on the generated kernel
// (precise sinf and its kin inline a long slow path at every call site; measured on this
// project's kernel, CUDA 13.0), against about 1 ms per add or multiply, so this is the count
// that bounds the cuda path's compile. The scenes in scenes/ need at most 15.
inline constexpr int kMaxTranscendentalOps = 256;

}  // namespace isotrace::expr
