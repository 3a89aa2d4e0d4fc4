// Recursive descent over the grammar, loosest binding first:
//   sum     := product (('+' | '-') product)*
//   product := unary (('*' | '/') unary | implicit)*     implicit: "4x", "2(x+1)" after a number
//   unary   := ('-' | '+') unary | power
//   power   := primary ('^' unary)?                       right-associative; -x^2 = -(x^2)
//   primary := number | name | name '(' sum (',' sum)* ')' | '(' sum ')'
#include <optional>
#include <string>
#include <utility>

#include "common/expr/ast.h"
#include "common/expr/lexer.h"
#include "common/expr/limits.h"
#include "common/expr/suggest.h"
#include "common/expr/text.h"

namespace isotrace::expr {

namespace {

std::optional<Op> function_named(std::string_view name) {
#define ISOTRACE_OP_FUNCTION(op, spelling, arity, cost) \
  if (arity > 0 && std::string_view(spelling) == name && name.size() > 1) return Op::op;
  ISOTRACE_EXPR_OPS(ISOTRACE_OP_FUNCTION)
#undef ISOTRACE_OP_FUNCTION
  return std::nullopt;
}

class Parser {
 public:
  Parser(std::string_view text, const std::vector<std::string>& params, const SourceLocation& where)
      : text_(text), params_(params), where_(where), tokens_(tokenize(text, where)) {}

  std::unique_ptr<Ast> parse_all() {
    if (peek().kind == TokenKind::end) fail("empty expression", peek().offset);
    auto root = sum(0);
    if (peek().kind == TokenKind::rparen) fail("unbalanced ')': no '(' to close", peek().offset);
    if (peek().kind != TokenKind::end)
      fail(cat({"unexpected ", describe(peek()), " after a complete expression"}), peek().offset);
    return root;
  }

 private:
  const Token& peek() const { return tokens_[pos_]; }
  const Token& next() { return tokens_[pos_++]; }
  bool accept(TokenKind kind) {
    if (peek().kind != kind) return false;
    ++pos_;
    return true;
  }
  // The column in the file of the character at `offset` (for messages that name a second place).
  int column_of(int offset) const {
    return where_.column > 0 ? where_.column + offset : offset + 1;
  }
  [[noreturn]] void fail(const std::string& what, int offset) const {
    throw expression_error(what, text_, offset, where_);
  }
  static std::string describe(const Token& t) {
    if (t.kind == TokenKind::number || t.kind == TokenKind::identifier)
      return cat({"'", t.text, "'"});
    return std::string(token_kind_name(t.kind));
  }
  // `depth` counts brackets, call arguments, signs and exponents: the places where the parser
  // itself recurses. Chains (a + b + c ...) are loops here and in every later pass, so their
  // length is bounded by the node count alone, not by this.
  void check_depth(int depth, int offset) const {
    if (depth > kMaxExpressionDepth)
      fail(cat({"expression nested too deeply: more than ", std::to_string(kMaxExpressionDepth),
                " levels of brackets, call arguments, signs or exponents"}),
           offset);
  }
  // Called for every node made, so the tree never grows past the cap.
  void count_node(int offset) {
    if (++nodes_ > kMaxExpressionNodes)
      fail(cat({"expression too large: more than ", std::to_string(kMaxExpressionNodes),
                " operations and operands (at most ", std::to_string(kMaxExpressionNodes),
                " are supported)"}),
           offset);
  }

  std::unique_ptr<Ast> make_node(int offset) {
    count_node(offset);
    auto n = std::make_unique<Ast>();
    n->offset = offset;
    return n;
  }

  std::unique_ptr<Ast> node(Op op, int offset, std::unique_ptr<Ast> a,
                            std::unique_ptr<Ast> b = nullptr) {
    auto n = make_node(offset);
    n->op = op;
    n->args.push_back(std::move(a));
    if (b) n->args.push_back(std::move(b));
    return n;
  }

  std::unique_ptr<Ast> sum(int depth) {
    check_depth(depth, peek().offset);
    auto left = product(depth);
    for (;;) {
      const Token& t = peek();
      if (t.kind != TokenKind::plus && t.kind != TokenKind::minus) return left;
      next();
      left = node(t.kind == TokenKind::plus ? Op::add : Op::sub, t.offset, std::move(left),
                  product(depth));
    }
  }

  std::unique_ptr<Ast> product(int depth) {
    auto left = unary(depth);
    for (;;) {
      const Token& t = peek();
      const bool after_number = tokens_[pos_ - 1].kind == TokenKind::number;
      if (t.kind == TokenKind::star || t.kind == TokenKind::slash) {
        next();
        left = node(t.kind == TokenKind::star ? Op::mul : Op::div, t.offset, std::move(left),
                    unary(depth));
      } else if (after_number && (t.kind == TokenKind::identifier || t.kind == TokenKind::lparen)) {
        // "4x", "2(x+1)" and "x^2y" as in written mathematics: only directly after a number.
        left = node(Op::mul, t.offset, std::move(left), unary(depth));
      } else {
        return left;
      }
    }
  }

  std::unique_ptr<Ast> unary(int depth) {
    check_depth(depth, peek().offset);
    const Token& t = peek();
    if (t.kind == TokenKind::minus) {
      next();
      return node(Op::neg, t.offset, unary(depth + 1));
    }
    if (t.kind == TokenKind::plus) {
      next();
      return unary(depth + 1);
    }
    return power(depth);
  }

  std::unique_ptr<Ast> power(int depth) {
    auto base = primary(depth);
    const Token& t = peek();
    if (t.kind != TokenKind::caret) return base;
    next();
    return node(Op::pow, t.offset, std::move(base), unary(depth + 1));
  }

  std::unique_ptr<Ast> primary(int depth) {
    check_depth(depth, peek().offset);
    const Token& t = next();
    switch (t.kind) {
      case TokenKind::number: {
        auto n = make_node(t.offset);
        n->value = t.value;
        return n;
      }
      case TokenKind::identifier:
        if (peek().kind == TokenKind::lparen) return call(t, depth);
        return variable(t);
      case TokenKind::lparen: {
        auto inner = sum(depth + 1);
        if (!accept(TokenKind::rparen))
          fail(cat({"expected ')' to close the '(' at column ", std::to_string(column_of(t.offset)),
                    ", found ", describe(peek())}),
               peek().offset);
        return inner;
      }
      case TokenKind::end:
        fail("expression ends where a number, a name or '(' was expected", t.offset);
      default:
        fail(cat({"expected a number, a name or '(', found ", describe(t)}), t.offset);
    }
  }

  std::unique_ptr<Ast> call(const Token& name, int depth) {
    const std::optional<Op> op = function_named(name.text);
    if (!op) {
      fail(cat({"unknown function '", name.text, "'",
                suggestion(name.text, params_, /*functions_first=*/true)}),
           name.offset);
    }
    const int arity = op_info(*op).arity;
    next();  // '('
    auto n = make_node(name.offset);
    n->op = *op;
    if (peek().kind != TokenKind::rparen) {
      do {
        n->args.push_back(sum(depth + 1));
      } while (accept(TokenKind::comma));
    }
    if (static_cast<int>(n->args.size()) != arity)
      fail(cat({name.text, " takes ", std::to_string(arity),
                arity == 1 ? " argument" : " arguments", ", got ", std::to_string(n->args.size())}),
           name.offset);
    if (!accept(TokenKind::rparen))
      fail(cat({"expected ')' to close the call of ", name.text, ", found ", describe(peek())}),
           peek().offset);
    return n;
  }

  std::unique_ptr<Ast> variable(const Token& t) {
    auto n = make_node(t.offset);
    for (int i = 0; i < 3; ++i) {
      if (input_name(static_cast<Input>(i)) == t.text) {
        n->op = Op::input;
        n->index = i;
        return n;
      }
    }
    for (std::size_t i = 0; i < params_.size(); ++i) {
      if (params_[i] == t.text) {
        n->op = Op::param;
        n->index = static_cast<int>(i);
        return n;
      }
    }
    if (t.text == "pi") {
      n->value = 3.14159265358979323846;
      return n;
    }
    if (function_named(t.text))
      fail(cat({"'", t.text, "' is a function: write ", t.text, "(...)"}), t.offset);
    fail(cat({"unknown name '", t.text, "'", suggestion(t.text, params_, false)}), t.offset);
  }

  std::string_view text_;
  const std::vector<std::string>& params_;
  const SourceLocation& where_;
  std::vector<Token> tokens_;
  std::size_t pos_ = 0;
  int nodes_ = 0;
};

}  // namespace

bool is_reserved_name(std::string_view name) {
  return name == "x" || name == "y" || name == "z" || name == "pi" || function_named(name);
}

std::unique_ptr<Ast> parse(std::string_view text, const std::vector<std::string>& params,
                           const SourceLocation& where) {
  // Checked before the text is split into tokens, the first step whose cost grows with it.
  if (text.size() > kMaxExpressionBytes)
    throw expression_error(
        cat({"expression too long: ", std::to_string(text.size()), " bytes (at most ",
             std::to_string(kMaxExpressionBytes), " are supported)"}),
        text, 0, where);
  return Parser(text, params, where).parse_all();
}

}  // namespace isotrace::expr
