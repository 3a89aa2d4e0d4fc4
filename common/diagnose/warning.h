// A warning: the scene is valid, but what it renders will not show what it says (an image
// with no surface in it, most often), and the cause is known. Errors stop a command; warnings
// are printed and the command goes on, unless `--strict` makes them errors (compare/cli).
#pragma once

#include <string>

#include "common/error.h"

namespace isotrace {

struct Warning {
  // A short stable name of the cause, for tests and scripts: "f-not-finite",
  // "param-not-float", "step-not-float", "step-below-resolution", "march-cannot-cross",
  // "empty-image", "probe-not-finite", "probe-max-steps", "probe-outside-bounds".
  std::string cause;
  std::string message;   // one sentence naming the cause and what to change
  SourceLocation where;  // the surface's `f` string where there is one
  std::string key;       // "surface[0].f", "params.R", "march.step", ...

  // "file:line:column: key: message", as Error::format prints an error.
  std::string format() const { return Error(message, where, key).format(); }
};

}  // namespace isotrace
