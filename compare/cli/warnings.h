// How the commands report warnings (common/diagnose/findings.h) and what `--strict` makes of
// them: each warning is one line on stderr, "isotrace: warning: file: key: message", and the
// command goes on; under --strict the first point at which warnings are known is an error
// with exit status kStrictExitCode, before anything more is rendered or written.
#pragma once

#include <ostream>
#include <string>
#include <vector>

#include "common/diagnose/warning.h"

namespace CLI {
class App;
}

namespace isotrace {

// 1 is an error; 3 says that the run itself was sound but --strict refused its warnings.
constexpr int kStrictExitCode = 3;

// --strict: warnings are errors.
void add_strict_flag(CLI::App& cmd, bool& strict);

class WarningReport {
 public:
  WarningReport(std::ostream& err, bool strict) : err_(err), strict_(strict) {}

  // Prints each warning not printed before (a sweep finds the same one in many cells).
  void add(const std::vector<Warning>& warnings);
  size_t count() const { return printed_.size(); }

  // Whether the command must stop here: --strict and a warning so far. `what_is_left` says
  // what the stop leaves undone ("nothing was rendered", "the image was not written").
  bool stop(const std::string& what_is_left);
  static int exit_code() { return kStrictExitCode; }

 private:
  std::ostream& err_;
  bool strict_;
  std::vector<std::string> printed_;
};

// The static warnings of a sweep (bench, pareto): each scene's values once, the march of each
// interval test and step it will run (empty lists: the scene's own).
std::vector<Warning> sweep_warnings(const std::vector<std::string>& scenes,
                                    const std::vector<std::string>& tests,
                                    const std::vector<double>& steps);

}  // namespace isotrace
