// Errors are values with context (file, line, column, key) until the CLI prints them.
// They travel as exceptions so that deep parsers need not thread results through every call.
#pragma once

#include <stdexcept>
#include <string>

#include "common/text/printable_text.h"

namespace isotrace {

struct SourceLocation {
  std::string file;  // empty for text given on the command line
  int line = 0;      // 1-based; 0 when unknown
  int column = 0;    // 1-based; 0 when unknown
};

class Error : public std::runtime_error {
 public:
  Error(std::string message, SourceLocation where = {}, std::string key = {})
      : std::runtime_error(message),
        message_(std::move(message)),
        where_(std::move(where)),
        key_(std::move(key)) {}

  const std::string& message() const { return message_; }
  const SourceLocation& where() const { return where_; }
  const std::string& key() const { return key_; }

  // "file:line:column: key: message" (parts that are unknown are left out), with every byte
  // that is not printable UTF-8 escaped (common/text/printable_text.h): file names, keys and
  // quoted values come from outside and reach a terminal from here. The message alone keeps
  // its line breaks: an expression error shows the expression and a caret under the column on
  // lines of their own (common/expr/ast.h).
  std::string format() const {
    std::string out;
    if (!where_.file.empty()) {
      out += printable_text(where_.file);
      // Appended piecewise: GCC 12 warns (-Wrestrict, a false positive) on ":" + to_string.
      if (where_.line > 0) {
        out += ':';
        out += std::to_string(where_.line);
      }
      if (where_.column > 0) {
        out += ':';
        out += std::to_string(where_.column);
      }
      out += ": ";
    }
    if (!key_.empty()) {
      out += printable_text(key_);
      out += ": ";
    }
    out += printable_text(message_, /*keep_line_breaks=*/true);
    return out;
  }

 private:
  std::string message_;
  SourceLocation where_;
  std::string key_;
};

}  // namespace isotrace
