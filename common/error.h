// Errors are values with context (file, line, column, key) until the CLI prints them.
// They travel as exceptions so that deep parsers need not thread results through every call.
#pragma once

#include <stdexcept>
#include <string>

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

  // One line: "file:line:column: key: message" (parts that are unknown are left out).
  std::string format() const {
    std::string out;
    if (!where_.file.empty()) {
      out += where_.file;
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
    if (!key_.empty()) out += key_ + ": ";
    out += message_;
    return out;
  }

 private:
  std::string message_;
  SourceLocation where_;
  std::string key_;
};

}  // namespace isotrace
