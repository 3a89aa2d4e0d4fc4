// Scene text -> parse_scene -> make_plan -> plan_warnings. Any input either loads and plans, or
// fails with one isotrace::Error that points inside the text; nothing else (no crash, no other
// exception, no sanitizer report, no toml++ assertion) may happen. A plan's static findings
// (common/diagnose) never fail: they evaluate f over the bounds of any surface that planned.
#include <cstdlib>

#include "common/diagnose/findings.h"
#include "common/plan.h"
#include "common/scene/scene_loader.h"
#include "tests/fuzz/fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace isotrace;
  const std::string_view text = fuzz::as_text(data, size);
  const std::string file = "fuzz.toml";
  try {
    const Plan plan = make_plan(parse_scene(text, file));
    (void)plan.options();
    for (const Warning& w : plan_warnings(plan))
      if (w.cause.empty() || w.message.empty()) std::abort();
  } catch (const Error& e) {
    fuzz::check_location(e, text, file);
  }
  return 0;
}
