// The scene model: what a scene file says, with every default in place.
// Loaded by scene_loader.h; turned into a Plan (common/plan.h) before any path sees it.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "common/error.h"
#include "common/march/methods.h"
#include "common/scene/surface_frame.h"

namespace isotrace {

using Vec3d = std::array<double, 3>;

struct Camera {
  Vec3d eye{0.0, 2.5, 4.0};
  Vec3d target{0.0, 0.0, 0.0};
  Vec3d up{0.0, 1.0, 0.0};
  double fov_y = 45.0;  // vertical, degrees
};

struct ImageSize {
  int width = 1280;
  int height = 720;
  // Rays per pixel, n x n in the fixed pattern of common/march/supersample.h; the colour is
  // their mean, depth and normal stay the pixel centre's. 1: the centre alone.
  int samples = 1;
};

// The marching options of docs/design.md "Marching". Command-line flags override them.
// Every constant the marcher uses lives here, so it is printed into every report and image.
struct MarchOptions {
  double step = 0.3;                         // fixed step in t, scene units
  IntervalTest test = IntervalTest::taylor;  // which interval test decides "a root may be here"
  Refiner refine = Refiner::ridders;         // how a bracket is narrowed
  double tolerance = 1e-5;                   // final bracket width in t, scene units
  int max_refine = 32;                       // iteration cap of the refiner
  int max_steps = 4096;                      // cap on marching intervals per surface and ray
  int max_split = 6;                         // depth of the bracket search when a test fires
                                             // without a sign change (2^depth sub-intervals)
  // A root is valid when |f| at the bracket ends fell to at most this fraction of its value
  // at the start of refinement. A pole makes |f| grow and a jump keeps it constant, so
  // both fail; a genuine root makes it fall with the bracket width.
  double validity_shrink = 0.25;
  // Where each implicit surface is evaluated: in coordinates relative to the centre of its
  // bounds (local), so that an object far from the origin keeps the accuracy it has there, or
  // as written (global). docs/design.md "Local frames".
  SurfaceFrame frame = SurfaceFrame::local;
};

struct Light {
  Vec3d position{5.0, 5.0, 5.0};
  Vec3d color{1.0, 1.0, 1.0};
};

struct Material {
  Vec3d color{0.8, 0.8, 0.8};
  double diffuse = 0.8;
  double specular = 0.3;
  double shininess = 32.0;
  // Secondary rays (docs/design.md "Secondary rays and supersampling"): the weight of the
  // mirror image and of the light passed through, each in [0, 1], shared by Fresnel (Schlick)
  // where both are set; ior is the index of refraction inside (where f < 0), outside is 1.
  double reflect = 0.0;
  double refract = 0.0;
  double ior = 1.5;
  bool passes_light_on() const { return reflect > 0.0 || refract > 0.0; }
};

struct Shading {
  Vec3d background{0.08, 0.08, 0.1};
  double ambient = 0.1;
  bool shadows = false;  // shadow rays are traced only when a scene asks for them
  // Reflected and refracted rays along any path from the eye, for materials that ask for them.
  int max_bounces = 3;
  // A secondary ray starts secondary_bias * max(1, t) off the surface it leaves, t the hit's
  // distance along the ray that found it: clear of that root, which float arithmetic knows
  // less exactly the farther it is.
  double secondary_bias = 1e-3;
  // Not a scene key: set by `--highlight-invalid`. Paints pixels whose ray met an invalid
  // root (a pole or a jump) before any valid hit magenta, as in the poster's figure c.
  bool highlight_invalid = false;
};

// Where marching happens for an implicit surface: a sphere or an axis-aligned box.
struct Bounds {
  enum class Kind { sphere, box };
  Kind kind = Kind::sphere;
  Vec3d center{0.0, 0.0, 0.0};
  double radius = 1.0;
  Vec3d min{-1.0, -1.0, -1.0};
  Vec3d max{1.0, 1.0, 1.0};
};

struct Surface {
  enum class Kind { implicit, sphere, plane };
  Kind kind = Kind::implicit;
  std::string name;      // "surface[0]" unless the file names it
  SourceLocation where;  // of the [[surface]] table, for error messages
  // implicit
  std::string f;           // the expression as written
  SourceLocation f_where;  // of the f string, so expression errors point into the file
  Bounds bounds;
  double lipschitz = 0.0;  // a stated bound on |grad f| in the bounds; 0: none stated
  // sphere
  Vec3d center{0.0, 0.0, 0.0};
  double radius = 1.0;
  // plane: dot(normal, p) = offset
  Vec3d normal{0.0, 1.0, 0.0};
  double offset = 0.0;
  Material material;
};

struct Param {
  std::string name;
  double value = 0.0;
};

struct Scene {
  std::string name;  // file stem unless the file names it
  std::string path;  // the file it came from; empty for --expr scenes
  Camera camera;
  ImageSize image;
  std::vector<Param> params;
  MarchOptions march;
  std::vector<Light> lights;  // one default light when the file names none
  Shading shading;
  std::vector<Surface> surfaces;
};

}  // namespace isotrace
