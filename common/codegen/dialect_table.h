// Building a dialect table. Internal to common/codegen.
#pragma once

#include <initializer_list>
#include <string>
#include <utility>

#include "common/codegen/emit.h"

namespace isotrace::codegen {

// `base` with the op spellings filled in. Throws std::logic_error when an operation of
// ISOTRACE_EXPR_OPS (other than the leaves) has no spelling: a new op must be added to every
// dialect, and this makes forgetting one fail at the first use instead of emitting "".
Dialect build_dialect(Dialect base,
                      std::initializer_list<std::pair<expr::Op, std::string>> spellings);

// Replaces every "{key}" in `pattern` by `value`.
std::string substitute(std::string pattern, const std::string& key, const std::string& value);

}  // namespace isotrace::codegen
