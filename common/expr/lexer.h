// Tokens of the expression language. Internal to the parser.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "common/error.h"

namespace isotrace::expr {

enum class TokenKind {
  number,
  identifier,
  plus,
  minus,
  star,
  slash,
  caret,
  lparen,
  rparen,
  comma,
  end
};

struct Token {
  TokenKind kind = TokenKind::end;
  std::string_view text;  // view into the expression
  double value = 0.0;     // TokenKind::number
  int offset = 0;         // 0-based offset in the expression
};

// Splits `text` into tokens, ending with one TokenKind::end token at text.size().
std::vector<Token> tokenize(std::string_view text, const SourceLocation& where);

std::string_view token_kind_name(TokenKind kind);

}  // namespace isotrace::expr
