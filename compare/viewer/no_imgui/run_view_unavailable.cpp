// `isotrace view` in a build without Dear ImGui (pkg-config found no imgui): the command
// exists and says what is missing, rather than vanishing from --help.
#include "common/error.h"
#include "compare/viewer/viewer.h"

namespace isotrace {

int run_view(Scene, const ViewArgs&, std::ostream&) {
  throw Error("this build has no viewer: Dear ImGui (libimgui-dev) was not found at configure time",
              {}, "view");
}

}  // namespace isotrace
