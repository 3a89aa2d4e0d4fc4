#include "compare/cli/warnings.h"

#include <CLI/CLI.hpp>
#include <algorithm>

#include "common/diagnose/findings.h"
#include "common/scene/scene_loader.h"

namespace isotrace {

void add_strict_flag(CLI::App& cmd, bool& strict) {
  cmd.add_flag("--strict", strict,
               "treat warnings (a surface that is nowhere finite, a step that cannot cross the "
               "bounds, an empty image) as errors: exit status 3, nothing more written");
}

void WarningReport::add(const std::vector<Warning>& warnings) {
  for (const Warning& w : warnings) {
    const std::string line = w.format();
    if (std::find(printed_.begin(), printed_.end(), line) != printed_.end()) continue;
    printed_.push_back(line);
    err_ << "isotrace: warning: " << line << " [" << w.cause << "]\n";
  }
}

bool WarningReport::stop(const std::string& what_is_left) {
  if (!strict_ || printed_.empty()) return false;
  err_ << "isotrace: --strict: " << printed_.size()
       << (printed_.size() == 1 ? " warning counts" : " warnings count") << " as an error; "
       << what_is_left << "\n";
  return true;
}

std::vector<Warning> sweep_warnings(const std::vector<std::string>& scenes,
                                    const std::vector<std::string>& tests,
                                    const std::vector<double>& steps) {
  std::vector<Warning> out;
  for (const std::string& file : scenes) {
    const Scene scene = load_scene(file);
    Plan plan = make_plan(scene);
    for (Warning& w : value_warnings(plan)) out.push_back(std::move(w));
    // The march findings read the march options, the camera and the bounds only: the plan's
    // compiled expressions serve every cell.
    const std::vector<std::string> each_test = tests.empty() ? std::vector<std::string>{""} : tests;
    const std::vector<double> each_step = steps.empty() ? std::vector<double>{0.0} : steps;
    for (const std::string& test : each_test)
      for (double step : each_step) {
        Scene cell = scene;
        Overrides o;
        o.test = test;
        o.step = step;
        apply_overrides(cell, o);
        plan.march = cell.march;
        for (Warning& w : march_warnings(plan)) out.push_back(std::move(w));
      }
  }
  return out;
}

}  // namespace isotrace
