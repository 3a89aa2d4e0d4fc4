// The names a reader sees for a run's options: report.md and report.html
// print "marching step (--step)", never the internal key "march.step", which stays in
// report.json. One table, so that every report names an option alike.
#pragma once

#include <string>

namespace isotrace {

// The heading of Plan::options() key `key` ("march.step" -> "marching step (--step)"), or of a
// run request's key ("frames", "warmup", "gl", "cuda_math", "specialize", "gl_workgroup").
// A key the table does not know is returned with its dots and underscores read as spaces.
std::string option_label(const std::string& key);

}  // namespace isotrace
