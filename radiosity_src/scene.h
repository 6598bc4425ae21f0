// A scene as read from Wavefront OBJ + MTL: polygons with materials, before meshing.
#pragma once

#include <array>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "vec3.h"

namespace radiosity {

// Per RGB channel. `reflectance` is MTL Kd (rho), `emission` is MTL Ke (emitted radiosity, W/m^2).
struct Material {
  std::string name;
  std::array<double, 3> reflectance{};
  std::array<double, 3> emission{};

  bool emits() const { return emission[0] > 0 || emission[1] > 0 || emission[2] > 0; }
  bool reflects() const { return reflectance[0] > 0 || reflectance[1] > 0 || reflectance[2] > 0; }
  bool isGrey() const {
    return reflectance[0] == reflectance[1] && reflectance[1] == reflectance[2] &&
           emission[0] == emission[1] && emission[1] == emission[2];
  }
};

// One face of the OBJ: its corners in order (counter-clockwise seen from the front).
struct Polygon {
  std::vector<Vec3> corners;
  int material = 0;
  int object = 0;  // index into Scene::objectNames (OBJ `o`/`g`), for the hierarchy
};

// A pinhole camera: where it is, what it looks at, and the vertical field of view.
struct Camera {
  Vec3 eye, target, up{0, 1, 0};
  double verticalFovDegrees = 40;
};

// A camera that can render, or InputError naming `where` (FILE:LINE or the option): eye and
// target apart, a field of view in (0, 180) degrees, an up not along the view. When the up was
// not given (`upGiven` false) and the camera looks straight down or up, the image's up becomes
// -z (looking down) or +z (looking up) instead of failing.
Camera checkedCamera(Camera camera, bool upGiven, const std::string& where);

struct Scene {
  std::string source;  // file it came from, for messages
  std::vector<Polygon> polygons;
  std::vector<Material> materials;
  std::vector<std::string> objectNames;
  std::optional<Camera> camera;  // from a `# camera ...` line in the OBJ, if any (checked)
  std::vector<std::string> files;  // the OBJ and the MTL files read: no output may replace one
  int droppedDegenerateFaces = 0;
  int facesWithDefaultMaterial = 0;  // faces with no `usemtl` before them: grey, reflectance 0.5
};

// Every problem with an input file: one line, "file:line: what is wrong".
struct InputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Reads an OBJ (and the MTL files it names), validates everything, throws InputError. Read
// itself (no OBJ library): the one reader that checks a line is the one that takes its values.
Scene loadScene(const std::string& objPath);

// A built-in scene name (cornell_box, office, cube) resolves to its shipped file; any other
// argument is taken as a path.
std::string resolveScenePath(const std::string& nameOrPath);

}  // namespace radiosity
