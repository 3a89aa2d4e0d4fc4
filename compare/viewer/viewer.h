// `isotrace view SCENE`: the side-by-side viewer. glsl on the left, rendered in the
// window's own GL context; cuda on the right through CUDA-GL interop where GL and CUDA share the
// GPU, by host copy elsewhere, and glsl-compute (or cpu) where CUDA cannot run. Modes: side by
// side, one path over the whole view, |difference| heatmap, hit-mask disagreement. The mouse
// orbits (left), pans (right, middle or shift+left) and zooms (wheel); the panel changes the
// march options, the parameters (live, as uniforms) and the expressions (rebuilt on Enter).
#pragma once

#include <ostream>
#include <string>
#include <vector>

#include "common/path_ids.h"
#include "common/plan.h"
#include "compare/harness/path_options.h"

namespace isotrace {

struct ViewArgs {
  std::string scene;
  Overrides overrides;             // --step --test --refine --tolerance; the window sets the size
  int width = 1440, height = 720;  // --window WIDTHxHEIGHT, in pixels, panel included
  std::string right = "auto";      // auto, or one of viewer_right_names()
  std::string mode = "side-by-side";  // side-by-side | left | right | difference | hit-mask
  std::string difference = "colour";  // colour | depth
  // --specialize, --gl-workgroup, --fast-math, --no-cache. The viewer reads the scene's values
  // at run time unless told otherwise: under `constants` every orbit of the camera recompiles.
  PathOptions path_options = [] {
    PathOptions o;
    o.specialize = codegen::Specialization::runtime;
    return o;
  }();
  bool highlight_invalid = false;
  float scale = 1.0f;      // render scale: pictures render at this fraction of their pixels
  std::string screenshot;  // --screenshot FILE.png: render `frames` frames, save, exit
  int frames = 3;
  // After the first frame, this text is entered into the first expression field as if typed
  // and Enter pressed: a scripted edit, so a test can see a good edit rebuild both paths and a
  // bad one leave the last good picture.
  std::string type_expression;
  // --offscreen: no window; the viewer draws into an EGL pbuffer on the headless device
  // (screenshot runs only). --gl-api egl: the window's context through EGL, not GLX.
  bool offscreen = false;
  std::string gl_api = "native";
};

// What --right accepts: "auto" (cuda where it runs, else glsl-compute), then the paths that
// can draw the right half.
inline std::vector<std::string> viewer_right_names() {
  return {"auto", path_name(PathId::cuda), path_name(PathId::glsl_compute), path_name(PathId::glsl),
          path_name(PathId::cpu)};
}

// Opens the window on `scene` (the command line loads it and applies args.overrides: the
// viewer links no command-line code) and runs until it is closed, or until a screenshot run
// has saved its picture. Prints the frame-time summary of both paths at the end. Throws
// isotrace::Error (no display, no GL 4.5, a scene the paths refuse; a refused --type-expression
// once the run is over, its picture of the last good plan saved).
int run_view(Scene scene, const ViewArgs& args, std::ostream& out);

}  // namespace isotrace
