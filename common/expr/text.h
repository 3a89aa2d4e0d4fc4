// String building by appending, for messages, generated code and test inputs.
#pragma once

#include <initializer_list>
#include <string>
#include <string_view>

namespace isotrace::expr {

// Concatenation by appending. (GCC 12 warns falsely, -Wrestrict, on "lit" + std::string(...)
// chains, and the build must stay warning-free.)
inline std::string cat(std::initializer_list<std::string_view> parts) {
  std::string out;
  for (std::string_view p : parts) out.append(p.data(), p.size());
  return out;
}

}  // namespace isotrace::expr
