// The parsed form of an expression, before simplification: a tree that remembers where each
// node came from, so that later checks can still point at a column.
#pragma once

#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "common/error.h"
#include "common/expr/ops.h"

namespace isotrace::expr {

struct Ast {
  Op op = Op::constant;
  double value = 0.0;  // Op::constant (always >= 0: a leading minus is an Op::neg node)
  int index = -1;      // Op::input: int(Input); Op::param: index into the parameter names
  int offset = 0;      // 0-based offset of the node's token in the expression text
  std::vector<std::unique_ptr<Ast>> args;

  // Frees the subtree with an explicit stack: the implicit destructor would recurse once per
  // level, and a flat chain (x + x + ...) is as many levels deep as it has terms.
  ~Ast();
};

// Parses `text`. Identifiers are x y z, the names in `params`, `pi`, and the functions of
// ISOTRACE_EXPR_OPS. Errors are isotrace::Error (see expression_error).
std::unique_ptr<Ast> parse(std::string_view text, const std::vector<std::string>& params,
                           const SourceLocation& where = {});

// True for the names that already mean something in an expression (x y z, pi, the function
// names): a scene parameter may not take one. The scene loader checks this at the [params] key;
// compile_surface refuses such a parameter list too.
bool is_reserved_name(std::string_view name);

// Prints a tree so that parse(print_ast(t)) gives the same tree: the fewest parentheses that
// keep the structure, numbers with enough digits to read back exactly.
std::string print_ast(const Ast& node, const std::vector<std::string>& params);

// True when both trees have the same structure and leaves (offsets are ignored).
bool same_tree(const Ast& a, const Ast& b);

// The error for a problem at `offset` in `text`: the message, then the line of the expression,
// then a caret under the offending column. The location is `where` moved to that column (and
// line, for text that spans lines).
Error expression_error(std::string_view what, std::string_view text, int offset,
                       const SourceLocation& where);

// Shortest decimal text that reads back as exactly `v` ("2", "1.5", "10", "1e-5"; "inf",
// "nan"): common/text/number_text.h, the one number formatter of messages and of `check`.
std::string format_number(double v);

}  // namespace isotrace::expr
