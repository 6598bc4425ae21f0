#include "scene.h"

#include <tiny_obj_loader.h>

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>

#include "polygon_geometry.h"

#ifndef RADIOSITY_SCENES_DIR
#error "RADIOSITY_SCENES_DIR must name the folder of the built-in scenes"
#endif

namespace radiosity {
namespace {

[[noreturn]] void fail(const std::string& file, int line, const std::string& what) {
  throw InputError(file + (line > 0 ? ":" + std::to_string(line) : "") + ": " + what);
}

std::string directoryOf(const std::string& path) {
  const auto slash = path.find_last_of('/');
  return slash == std::string::npos ? std::string(".") : path.substr(0, slash);
}

// Reads `count` numbers after the keyword; fails with the line if one is missing or not finite.
std::vector<double> readNumbers(std::istringstream& in, int count, const std::string& file, int line,
                                const std::string& what) {
  std::vector<double> values;
  std::string token;
  while (static_cast<int>(values.size()) < count && in >> token) {
    char* end = nullptr;
    errno = 0;
    const double v = std::strtod(token.c_str(), &end);
    if (end == token.c_str() || *end != '\0' || errno == ERANGE || !std::isfinite(v))
      fail(file, line, what + " '" + token + "' is not a finite number");
    values.push_back(v);
  }
  if (static_cast<int>(values.size()) < count)
    fail(file, line, what + " needs " + std::to_string(count) + " numbers");
  return values;
}

// tinyobjloader is lenient: it reads `nan` as 0, ignores out-of-range indices with a warning and
// reports no line numbers. This pass checks what it would accept silently, with lines.
struct ObjCheck {
  std::vector<std::string> mtlFiles;
  std::optional<Camera> camera;
};

ObjCheck checkObjText(const std::string& file, std::istream& text) {
  ObjCheck check;
  std::string line;
  long vertexCount = 0;
  bool haveMaterial = false;
  for (int lineNo = 1; std::getline(text, line); ++lineNo) {
    std::istringstream in(line);
    std::string keyword;
    if (!(in >> keyword)) continue;
    if (keyword == "v") {
      readNumbers(in, 3, file, lineNo, "vertex coordinate");
      ++vertexCount;
    } else if (keyword == "f") {
      if (!haveMaterial) fail(file, lineNo, "face has no material: put `usemtl NAME` before it");
      std::string corner;
      int corners = 0;
      while (in >> corner) {
        const long index = std::strtol(corner.c_str(), nullptr, 10);
        const long resolved = index < 0 ? vertexCount + index + 1 : index;
        if (index == 0 || resolved < 1 || resolved > vertexCount)
          fail(file, lineNo, "face index " + std::to_string(index) + " out of range (" +
                                 std::to_string(vertexCount) + " vertices defined so far)");
        ++corners;
      }
      if (corners < 3) fail(file, lineNo, "a face needs at least 3 vertices");
    } else if (keyword == "usemtl") {
      haveMaterial = true;
    } else if (keyword == "mtllib") {
      std::string name;
      while (in >> name) check.mtlFiles.push_back(name);
    } else if (keyword == "#") {
      std::string word;
      if (in >> word && word == "camera") {
        // # camera eye X Y Z target X Y Z up X Y Z fov DEGREES
        Camera camera;
        bool upGiven = false;
        std::string part;
        while (in >> part) {
          if (part == "fov") {
            camera.verticalFovDegrees = readNumbers(in, 1, file, lineNo, "camera fov")[0];
            continue;
          }
          const auto v = readNumbers(in, 3, file, lineNo, "camera " + part);
          const Vec3 p{v[0], v[1], v[2]};
          if (part == "eye") camera.eye = p;
          else if (part == "target") camera.target = p;
          else if (part == "up") {
            camera.up = p;
            upGiven = true;
          } else fail(file, lineNo, "unknown camera word '" + part + "' (eye, target, up, fov)");
        }
        check.camera = checkedCamera(camera, upGiven, file + ":" + std::to_string(lineNo));
      }
    }
  }
  return check;
}

void checkMtlText(const std::string& file, std::istream& text) {
  std::string line;
  for (int lineNo = 1; std::getline(text, line); ++lineNo) {
    std::istringstream in(line);
    std::string keyword;
    if (!(in >> keyword)) continue;
    if (keyword == "Kd") {
      for (double rho : readNumbers(in, 3, file, lineNo, "reflectance Kd"))
        if (rho < 0 || rho > 1) fail(file, lineNo, "reflectance Kd must lie in [0, 1]");
    } else if (keyword == "Ke") {
      for (double e : readNumbers(in, 3, file, lineNo, "emission Ke"))
        if (e < 0) fail(file, lineNo, "emission Ke must not be negative");
    }
  }
}

std::ifstream openOrFail(const std::string& path) {
  std::ifstream in(path);
  if (!in) fail(path, 0, "cannot open file");
  return in;
}

}  // namespace

Camera checkedCamera(Camera camera, bool upGiven, const std::string& where) {
  const Vec3 view = camera.target - camera.eye;
  if (length(view) == 0) throw InputError(where + ": the camera's eye and target are the same point");
  if (!(camera.verticalFovDegrees > 0 && camera.verticalFovDegrees < 180))
    throw InputError(where + ": the camera's field of view must lie in (0, 180) degrees");
  if (length(camera.up) == 0) throw InputError(where + ": the camera's up vector is zero");
  // Rendering takes the image's right from view x up: nothing is left of it when they are parallel.
  const bool upAlongView = length(cross(normalize(view), normalize(camera.up))) < 1e-6;
  if (upAlongView && upGiven) throw InputError(where + ": the camera's up vector lies along its view direction");
  if (upAlongView) camera.up = Vec3{0, 0, dot(view, camera.up) < 0 ? -1.0 : 1.0};
  return camera;
}

std::string resolveScenePath(const std::string& nameOrPath) {
  for (const char* builtin : {"cornell_box", "office", "cube"})
    if (nameOrPath == builtin) return std::string(RADIOSITY_SCENES_DIR) + "/" + builtin + ".obj";
  return nameOrPath;
}

Scene loadScene(const std::string& objPath) {
  ObjCheck check;
  {
    std::ifstream obj = openOrFail(objPath);
    check = checkObjText(objPath, obj);
  }
  const std::string dir = directoryOf(objPath);
  for (const auto& mtl : check.mtlFiles) {
    const std::string mtlPath = dir + "/" + mtl;
    std::ifstream in = openOrFail(mtlPath);
    checkMtlText(mtlPath, in);
  }

  tinyobj::ObjReaderConfig config;
  config.triangulate = false;  // we mesh polygons ourselves; non-planar ones are split below
  config.mtl_search_path = dir;
  tinyobj::ObjReader reader;
  const bool parsed = reader.ParseFromFile(objPath, config);
  std::string complaint = reader.Error() + reader.Warning();
  if (!parsed || !complaint.empty()) {
    while (!complaint.empty() && complaint.back() == '\n') complaint.pop_back();
    for (auto& c : complaint)
      if (c == '\n') c = ' ';
    fail(objPath, 0, complaint.empty() ? "cannot parse" : complaint);
  }

  Scene scene;
  scene.source = objPath;
  scene.files.push_back(objPath);
  for (const auto& mtl : check.mtlFiles) scene.files.push_back(dir + "/" + mtl);
  scene.camera = check.camera;
  for (const auto& m : reader.GetMaterials()) {
    Material material;
    material.name = m.name;
    for (int c = 0; c < 3; ++c) {
      material.reflectance[c] = m.diffuse[c];
      material.emission[c] = m.emission[c];
    }
    scene.materials.push_back(material);
  }

  const auto& vertices = reader.GetAttrib().vertices;
  double extent = 0;
  for (double v : vertices) extent = std::max(extent, std::abs(v));
  const double degenerateArea = 1e-14 * extent * extent;

  for (const auto& shape : reader.GetShapes()) {
    const int object = static_cast<int>(scene.objectNames.size());
    scene.objectNames.push_back(shape.name);
    size_t next = 0;
    for (size_t f = 0; f < shape.mesh.num_face_vertices.size(); ++f) {
      Polygon polygon;
      polygon.object = object;
      polygon.material = shape.mesh.material_ids[f];
      if (polygon.material < 0 || polygon.material >= static_cast<int>(scene.materials.size()))
        fail(objPath, 0, "face " + std::to_string(f) + " of object '" + shape.name +
                             "' names a material that no MTL file defines");
      for (unsigned k = 0; k < shape.mesh.num_face_vertices[f]; ++k) {
        const int vi = shape.mesh.indices[next++].vertex_index;
        polygon.corners.push_back({vertices[3 * vi], vertices[3 * vi + 1], vertices[3 * vi + 2]});
      }
      if (polygonArea(polygon.corners) <= degenerateArea) {
        ++scene.droppedDegenerateFaces;
        continue;
      }
      scene.polygons.push_back(std::move(polygon));
    }
  }
  if (scene.polygons.empty()) fail(objPath, 0, "the scene has no faces with a non-zero area");
  return scene;
}

}  // namespace radiosity
