// Numbers (1, 1.5, 1e-3, .5), identifiers, and the single-character operators.
#include "common/expr/lexer.h"

#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "common/expr/ast.h"
#include "common/expr/text.h"

namespace isotrace::expr {

namespace {

bool is_ident_start(char c) {
  return std::isalpha(static_cast<unsigned char>(c)) || c == '_';
}
bool is_ident_char(char c) {
  return std::isalnum(static_cast<unsigned char>(c)) || c == '_';
}
bool is_digit(char c) {
  return std::isdigit(static_cast<unsigned char>(c)) != 0;
}

// Length of the number starting at text[i]: digits [. digits] [e [+-] digits].
std::size_t scan_number(std::string_view text, std::size_t i, const SourceLocation& where) {
  std::size_t j = i;
  while (j < text.size() && is_digit(text[j])) ++j;
  if (j < text.size() && text[j] == '.') {
    ++j;
    while (j < text.size() && is_digit(text[j])) ++j;
  }
  if (j < text.size() && (text[j] == 'e' || text[j] == 'E')) {
    std::size_t k = j + 1;
    if (k < text.size() && (text[k] == '+' || text[k] == '-')) ++k;
    if (k >= text.size() || !is_digit(text[k]))
      throw expression_error("malformed number: exponent without digits", text, static_cast<int>(i),
                             where);
    while (k < text.size() && is_digit(text[k])) ++k;
    j = k;
  }
  return j - i;
}

}  // namespace

std::vector<Token> tokenize(std::string_view text, const SourceLocation& where) {
  std::vector<Token> tokens;
  std::size_t i = 0;
  while (i < text.size()) {
    const char c = text[i];
    if (std::isspace(static_cast<unsigned char>(c))) {
      ++i;
      continue;
    }
    Token t;
    t.offset = static_cast<int>(i);
    if (is_digit(c) || (c == '.' && i + 1 < text.size() && is_digit(text[i + 1]))) {
      const std::size_t n = scan_number(text, i, where);
      t.kind = TokenKind::number;
      t.text = text.substr(i, n);
      t.value = std::strtod(std::string(t.text).c_str(), nullptr);
      if (!std::isfinite(t.value))
        throw expression_error(cat({"number too large: '", t.text, "'"}), text, t.offset, where);
      i += n;
    } else if (is_ident_start(c)) {
      std::size_t j = i;
      while (j < text.size() && is_ident_char(text[j])) ++j;
      t.kind = TokenKind::identifier;
      t.text = text.substr(i, j - i);
      i = j;
    } else {
      switch (c) {
        case '+':
          t.kind = TokenKind::plus;
          break;
        case '-':
          t.kind = TokenKind::minus;
          break;
        case '*':
          t.kind = TokenKind::star;
          break;
        case '/':
          t.kind = TokenKind::slash;
          break;
        case '^':
          t.kind = TokenKind::caret;
          break;
        case '(':
          t.kind = TokenKind::lparen;
          break;
        case ')':
          t.kind = TokenKind::rparen;
          break;
        case ',':
          t.kind = TokenKind::comma;
          break;
        default: {
          // A byte that is not printable ASCII is named by its value: quoting it would put half
          // a UTF-8 character, or a control character, into the message.
          const unsigned char b = static_cast<unsigned char>(c);
          if (b < 0x20 || b >= 0x7F) {
            char hex[8];
            std::snprintf(hex, sizeof hex, "0x%02X", b);
            throw expression_error(
                cat({"unexpected byte ", hex,
                     "; expressions are ASCII: numbers, names, + - * / ^ ( ) ,"}),
                text, static_cast<int>(i), where);
          }
          throw expression_error(std::string("unexpected character '") + c + "'", text,
                                 static_cast<int>(i), where);
        }
      }
      t.text = text.substr(i, 1);
      ++i;
    }
    tokens.push_back(t);
  }
  Token end;
  end.offset = static_cast<int>(text.size());
  tokens.push_back(end);
  return tokens;
}

std::string_view token_kind_name(TokenKind kind) {
  switch (kind) {
    case TokenKind::number:
      return "a number";
    case TokenKind::identifier:
      return "a name";
    case TokenKind::plus:
      return "'+'";
    case TokenKind::minus:
      return "'-'";
    case TokenKind::star:
      return "'*'";
    case TokenKind::slash:
      return "'/'";
    case TokenKind::caret:
      return "'^'";
    case TokenKind::lparen:
      return "'('";
    case TokenKind::rparen:
      return "')'";
    case TokenKind::comma:
      return "','";
    case TokenKind::end:
      return "the end of the expression";
  }
  return "?";
}

}  // namespace isotrace::expr
