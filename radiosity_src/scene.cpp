#include "scene.h"

#include <algorithm>
#include <cerrno>
#include <cfloat>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <string_view>
#include <utility>

#include "polygon_geometry.h"

#if !defined(RADIOSITY_SCENES_DIR) || !defined(RADIOSITY_SCENES_FROM_BINDIR)
#error "RADIOSITY_SCENES_DIR and RADIOSITY_SCENES_FROM_BINDIR must name the folders of the built-in scenes"
#endif

namespace radiosity {
namespace {

// Ear clipping costs up to corners^3 steps: a concave face of 1024 corners takes about 0.1 s,
// one of 8192 about 20 s, and it is done twice (estimate, then mesh). Larger faces are refused.
constexpr std::size_t kMostFaceCorners = 1024;

// Embree intersects in float and multiplies three coordinates (its watertight test): past 1e12
// the products overflow and lines miss faces, under 1e-10 they underflow. And float keeps about
// 7 digits: a scene farther from the origin than 1e5 times its size has its faces moved.
constexpr double kLargestCoordinate = 1e12;
constexpr double kSmallestSceneSize = 1e-10;
constexpr double kFarthestRelativeToSize = 1e5;

// Where a message points: FILE:LINE, or FILE alone when `line` is 0.
struct Place {
  std::string_view file;  // a view, so that naming every line of a large file costs no copy
  int line = 0;
  std::string text() const { return std::string(file) + (line > 0 ? ":" + std::to_string(line) : ""); }
};

[[noreturn]] void fail(const Place& at, const std::string& what) { throw InputError(at.text() + ": " + what); }

// A word of the input as a message shows it: quoted, cut short, control characters as '?', so
// that a hostile file still gets one readable line.
std::string shownWord(std::string_view word) {
  constexpr std::size_t kLongest = 40;
  std::string shown;
  for (char c : word.substr(0, kLongest)) shown += (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) ? '?' : c;
  return "'" + shown + (word.size() > kLongest ? "...'" : "'");
}

// One line as OBJ and MTL mean it: a `\` at its end joins the next line, a word starting with
// `#` starts a comment (so `f 1 2 3 # lid` is a face, and `usemtl a#1` names `a#1`).
struct SourceLine {
  int number = 0;                       // its first physical line, for messages
  std::vector<std::string_view> words;  // before the comment; they point into the reader's buffer
  std::vector<std::string_view> commentWords;
};

bool isBlank(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f'; }

// The words of `text` into `words`, whose storage is reused from line to line.
void splitWords(std::string_view text, std::vector<std::string_view>& words) {
  words.clear();
  std::size_t at = 0;
  while (at < text.size()) {
    while (at < text.size() && isBlank(text[at])) ++at;
    const std::size_t start = at;
    while (at < text.size() && !isBlank(text[at])) ++at;
    if (at > start) words.push_back(text.substr(start, at - start));
  }
}

// Reads a file line by line, with its name for messages. A UTF-8 byte-order mark (which some
// Windows editors write) is not part of the first line.
class LineReader {
 public:
  LineReader(const std::string& path, std::ifstream& in) : path_(path), in_(in) {}

  bool next(SourceLine& line) {
    joined_.clear();
    line.number = 0;
    while (std::getline(in_, physical_)) {
      ++physicalNumber_;
      if (physicalNumber_ == 1 && physical_.compare(0, 3, "\xEF\xBB\xBF") == 0) physical_.erase(0, 3);
      if (line.number == 0) line.number = physicalNumber_;
      while (!physical_.empty() && isBlank(physical_.back())) physical_.pop_back();
      const bool continues = !physical_.empty() && physical_.back() == '\\';
      if (continues) physical_.back() = ' ';
      joined_ += physical_;
      if (!continues) break;
    }
    if (in_.bad()) fail({path_, physicalNumber_}, "cannot read the file");
    if (line.number == 0) return false;
    splitWords(joined_, line.words);
    line.commentWords.clear();
    for (std::size_t w = 0; w < line.words.size(); ++w)
      if (line.words[w][0] == '#') {
        const std::size_t commentStart = static_cast<std::size_t>(line.words[w].data() - joined_.data()) + 1;
        splitWords(std::string_view(joined_).substr(commentStart), line.commentWords);
        line.words.resize(w);
        break;
      }
    return true;
  }

 private:
  std::string path_;
  std::ifstream& in_;
  std::string joined_, physical_;  // kept from line to line, so that their storage is reused
  int physicalNumber_ = 0;
};

// Opens `path`, or says why it cannot be read.
std::string openForReading(const std::string& path, std::ifstream& in) {
  std::error_code ignored;
  const std::filesystem::file_status status = std::filesystem::status(path, ignored);
  if (std::filesystem::is_directory(status)) return "it is a folder";
  // A device or a pipe may never end (mtllib /dev/zero read forever).
  if (std::filesystem::exists(status) && !std::filesystem::is_regular_file(status))
    return "it is not a regular file (a device, a pipe or a socket)";
  errno = 0;
  in.open(path);
  if (in) return "";
  return errno != 0 ? std::strerror(errno) : "cannot open it";
}

// A number for a message: 3 digits, not 309.
std::string shortNumber(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3g", value);
  return text;
}

// A number of the input, checked: decimal (hexadecimal floats are no OBJ or MTL syntax, and
// other readers would take `0x1p3` for 0), finite, and within float range, where Embree works.
// Denormals and numbers too small for a double are read as what they are, or 0.
double readNumber(std::string_view word, const Place& at, const std::string& what, double largest) {
  std::string_view digits = word;
  if (digits.size() > 1 && digits[0] == '+' && digits[1] != '-') digits.remove_prefix(1);  // from_chars takes no '+'
  double value = 0;
  const auto [end, error] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
  const bool whole = end == digits.data() + digits.size() && end != digits.data();
  const std::string_view magnitude = digits.substr(!digits.empty() && digits[0] == '-' ? 1 : 0);
  if (magnitude.size() > 1 && magnitude[0] == '0' && (magnitude[1] == 'x' || magnitude[1] == 'X'))
    fail(at, what + " " + shownWord(word) + " is a hexadecimal number: write it in decimal");
  if (!whole) fail(at, what + " " + shownWord(word) + " is not a number");
  if (!std::isfinite(value)) fail(at, what + " " + shownWord(word) + " is not a finite number");  // inf, nan
  // Out of a double's range: strtod tells an overflow (infinity) from an underflow (0 or a denormal).
  if (error == std::errc::result_out_of_range) value = std::strtod(std::string(digits).c_str(), nullptr);
  if (std::abs(value) > FLT_MAX)
    fail(at, what + " " + shownWord(word) + " is beyond the range of float (3.4e38), in which the ray tracer works");
  if (std::abs(value) > largest)
    fail(at, what + " " + shownWord(word) + " is beyond +-" + shortNumber(largest) +
                 ", where the ray tracer's float arithmetic overflows");
  return value;
}

// The most numbers a line holds: a vertex with a colour, x y z r g b a.
constexpr std::size_t kMostNumbers = 7;
using Numbers = std::array<double, kMostNumbers>;

// Words `from` to `from + count - 1` of the line as numbers, each at most `largest` in size;
// fails if one is missing or bad.
Numbers readNumbers(const SourceLine& line, std::size_t from, std::size_t count, const Place& at,
                    const std::string& what, double largest = FLT_MAX) {
  if (line.words.size() < from + count) fail(at, what + " needs " + std::to_string(count) + " numbers");
  Numbers values{};
  for (std::size_t w = from; w < from + count; ++w) values[w - from] = readNumber(line.words[w], at, what, largest);
  return values;
}

// The words from `from` on, joined by single spaces: a name (`o`, `g`, `newmtl`, `usemtl`),
// which may have spaces in it.
std::string restOfLine(const std::vector<std::string_view>& words, std::size_t from) {
  std::string text;
  for (std::size_t w = from; w < words.size(); ++w) {
    if (!text.empty()) text += ' ';
    text += words[w];
  }
  return text;
}

// `# camera eye X Y Z target X Y Z up X Y Z fov DEGREES`, in any order. Only a comment whose
// first word is `camera` and whose second is one of these is a camera line: `# camera: a Nikon`
// is a comment like any other.
bool isCameraLine(const SourceLine& line) {
  const auto& c = line.commentWords;
  return c.size() >= 2 && c[0] == "camera" &&
         (c[1] == "eye" || c[1] == "target" || c[1] == "up" || c[1] == "fov");
}

Camera readCamera(const SourceLine& line, const Place& at) {
  SourceLine camera;
  camera.words = line.commentWords;
  Camera result;
  bool upGiven = false;
  for (std::size_t w = 1; w < camera.words.size();) {
    const std::string_view part = camera.words[w];
    const std::size_t count = part == "fov" ? 1 : 3;
    if (part != "fov" && part != "eye" && part != "target" && part != "up")
      fail(at, "unknown camera word " + shownWord(part) + " (eye, target, up, fov)");
    const bool position = part == "eye" || part == "target";
    const Numbers v = readNumbers(camera, w + 1, count, at, "camera " + std::string(part),
                                  position ? kLargestCoordinate : FLT_MAX);
    if (part == "fov") result.verticalFovDegrees = v[0];
    if (part == "eye") result.eye = {v[0], v[1], v[2]};
    if (part == "target") result.target = {v[0], v[1], v[2]};
    if (part == "up") result.up = {v[0], v[1], v[2]}, upGiven = true;
    w += 1 + count;
  }
  return checkedCamera(result, upGiven, at.text());
}

// `Kd` or `Ke`: one value (grey) or three (red, green, blue).
std::array<double, 3> readColour(const SourceLine& line, const Place& at, const std::string& what) {
  const std::size_t given = line.words.size() - 1;
  if (given >= 1 && (line.words[1] == "spectral" || line.words[1] == "xyz"))
    fail(at, what + " " + std::string(line.words[1]) + " is not read: give 1 (grey) or 3 (RGB) numbers");
  if (given != 1 && given != 3) fail(at, what + " needs 1 (grey) or 3 (RGB) numbers");
  const Numbers v = readNumbers(line, 1, given, at, what);
  return given == 1 ? std::array<double, 3>{v[0], v[0], v[0]} : std::array<double, 3>{v[0], v[1], v[2]};
}

// What the OBJ reader gathers before materials are resolved: each face remembers which
// `usemtl` line was in force (-1 for none), so that an undefined name is reported at its line.
struct ObjReading {
  Scene scene;
  std::map<std::string, int> materialByName;
  std::map<std::string, std::string> materialDefinedAt;  // FILE:LINE of its newmtl
  std::vector<std::pair<std::string, int>> materialUses;    // each `usemtl` of the OBJ: name and line
  std::vector<int> faceUse;                                 // per polygon: its index in materialUses
  std::vector<std::string> libraries;                       // MTL paths read, to read each once
};

void readMaterialLibrary(const std::string& path, const Place& namedAt, ObjReading& reading) {
  std::ifstream in;
  const std::string whyNot = openForReading(path, in);
  if (!whyNot.empty()) fail(namedAt, "cannot open material library " + path + ": " + whyNot);
  LineReader reader(path, in);
  SourceLine line;
  int current = -1;  // index of the material being defined
  int defined = 0;
  auto& materials = reading.scene.materials;
  while (reader.next(line)) {
    if (line.words.empty()) continue;
    const std::string_view keyword = line.words[0];
    const Place at{path, line.number};
    if (keyword == "newmtl") {
      const std::string name = restOfLine(line.words, 1);
      if (name.empty()) fail(at, "newmtl needs a material name");
      const auto first = reading.materialDefinedAt.find(name);
      if (first != reading.materialDefinedAt.end())
        fail(at, "material " + shownWord(name) + " is defined twice (first at " + first->second + ")");
      reading.materialDefinedAt.emplace(name, at.text());
      reading.materialByName.emplace(name, static_cast<int>(materials.size()));
      current = static_cast<int>(materials.size());
      materials.push_back(Material{name, {}, {}});
      ++defined;
    } else if (keyword == "Kd" || keyword == "Ke") {
      const bool reflectance = keyword == "Kd";
      const std::string what = reflectance ? "reflectance Kd" : "emission Ke";
      if (current < 0) fail(at, what + " comes before any newmtl");
      const std::array<double, 3> colour = readColour(line, at, what);
      for (double c : colour) {
        if (reflectance && (c < 0 || c > 1)) fail(at, "reflectance Kd must lie in [0, 1]");
        if (!reflectance && c < 0) fail(at, "emission Ke must not be negative");
      }
      Material& material = materials[static_cast<std::size_t>(current)];
      (reflectance ? material.reflectance : material.emission) = colour;
    }
  }
  if (defined == 0) fail(namedAt, "material library " + path + " defines no material (no newmtl line)");
}

// Face corner `V`, `V/T`, `V//N` or `V/T/N`: the vertex, 0-based, counted from the end when
// negative. Texture and normal indices are not used.
std::size_t cornerVertex(std::string_view corner, std::size_t verticesSoFar, const Place& at) {
  const std::string_view index = corner.substr(0, corner.find('/'));
  const std::string_view rest = corner.substr(index.size());
  long long value = 0;
  const auto [end, error] = std::from_chars(index.data(), index.data() + index.size(), value);
  if (end != index.data() + index.size() || index.empty() ||
      rest.find_first_not_of("0123456789-/") != std::string_view::npos)
    fail(at, "face corner " + shownWord(corner) + " is not a vertex index (V, V/T, V//N or V/T/N)");
  const long long count = static_cast<long long>(verticesSoFar);
  const bool inRange = error == std::errc() && value != 0 && value >= -count && value <= count;
  if (!inRange)
    fail(at, "face index " + std::string(index.substr(0, 40)) + " out of range (" + std::to_string(verticesSoFar) +
                 " vertices defined so far)");
  return static_cast<std::size_t>(value < 0 ? count + value : value - 1);
}

std::string resolveLibraryPath(const std::string& objDirectory, std::string_view name) {
  if (!name.empty() && name[0] == '/') return std::string(name);
  return objDirectory + "/" + std::string(name);
}

std::string directoryOf(const std::string& path) {
  const auto slash = path.find_last_of('/');
  return slash == std::string::npos ? std::string(".") : path.substr(0, slash);
}

void readObj(const std::string& objPath, std::ifstream& in, ObjReading& reading) {
  Scene& scene = reading.scene;
  std::vector<Vec3> vertices;
  int currentUse = -1;
  std::string objectName;   // of the last `o` or `g`; "" before any
  int currentObject = -1;   // made when its first face comes, so that empty objects do not count
  LineReader reader(objPath, in);
  SourceLine line;
  while (reader.next(line)) {
    const Place at{objPath, line.number};
    if (line.words.empty()) {
      if (isCameraLine(line)) scene.camera = readCamera(line, at);
      continue;
    }
    const std::string_view keyword = line.words[0];
    if (keyword == "v") {
      // x y z, then perhaps a weight w or an RGB(A) colour, which radiosity does not use but checks.
      const std::size_t numbers = std::max<std::size_t>(3, line.words.size() - 1);
      if (numbers == 5 || numbers > kMostNumbers)
        fail(at, "a vertex has 3 coordinates, then perhaps a weight or a colour (4, 6 or 7 numbers)");
      static const std::string kWhat = "vertex coordinate";  // built once: there are millions of vertices
      const Numbers v = readNumbers(line, 1, 3, at, kWhat, kLargestCoordinate);
      readNumbers(line, 4, numbers - 3, at, kWhat);  // checked, not used
      vertices.push_back({v[0], v[1], v[2]});
    } else if (keyword == "f") {
      const std::size_t corners = line.words.size() - 1;
      if (corners < 3) fail(at, "a face needs at least 3 vertices");
      if (corners > kMostFaceCorners)
        fail(at, "a face of " + std::to_string(corners) + " corners: at most " + std::to_string(kMostFaceCorners) +
                     " are read (split it into smaller faces)");
      if (currentObject < 0) {
        currentObject = static_cast<int>(scene.objectNames.size());
        scene.objectNames.push_back(objectName);
      }
      Polygon polygon;
      polygon.object = currentObject;
      polygon.corners.reserve(corners);
      for (std::size_t w = 1; w <= corners; ++w)
        polygon.corners.push_back(vertices[cornerVertex(line.words[w], vertices.size(), at)]);
      if (hasNoArea(polygon.corners)) {
        ++scene.droppedDegenerateFaces;
        continue;
      }
      scene.polygons.push_back(std::move(polygon));
      reading.faceUse.push_back(currentUse);
    } else if (keyword == "usemtl") {
      const std::string name = restOfLine(line.words, 1);
      if (name.empty()) fail(at, "usemtl needs a material name");
      currentUse = static_cast<int>(reading.materialUses.size());
      reading.materialUses.push_back({name, line.number});
    } else if (keyword == "mtllib") {
      if (line.words.size() < 2) fail(at, "mtllib needs a file name");
      for (std::size_t w = 1; w < line.words.size(); ++w) {
        const std::string path = resolveLibraryPath(directoryOf(objPath), line.words[w]);
        if (std::find(reading.libraries.begin(), reading.libraries.end(), path) != reading.libraries.end()) continue;
        reading.libraries.push_back(path);
        readMaterialLibrary(path, at, reading);
        scene.files.push_back(path);
      }
    } else if (keyword == "o" || keyword == "g") {
      objectName = restOfLine(line.words, 1);
      currentObject = -1;
    }
  }
}

// Each face's material from the `usemtl` in force; faces with none get a grey one, so that a
// mesh exported without materials can be dropped into a room.
void resolveMaterials(ObjReading& reading) {
  Scene& scene = reading.scene;
  std::vector<int> materialOfUse;
  for (const auto& [name, line] : reading.materialUses) {
    const auto found = reading.materialByName.find(name);
    if (found == reading.materialByName.end())
      fail({reading.scene.source, line}, "usemtl " + shownWord(name) + ": " +
                   (reading.libraries.empty() ? "no mtllib line names a material library"
                                              : "no material library defines it"));
    materialOfUse.push_back(found->second);
  }
  int defaultMaterial = -1;
  for (std::size_t p = 0; p < scene.polygons.size(); ++p) {
    const int use = reading.faceUse[p];
    if (use < 0 && defaultMaterial < 0) {
      defaultMaterial = static_cast<int>(scene.materials.size());
      scene.materials.push_back(Material{"default grey (no usemtl)", {0.5, 0.5, 0.5}, {0, 0, 0}});
    }
    scene.polygons[p].material = use < 0 ? defaultMaterial : materialOfUse[static_cast<std::size_t>(use)];
    if (use < 0) ++scene.facesWithDefaultMaterial;
  }
}

// The checks of the whole scene's size that the float arithmetic of the ray tracer needs.
void checkSceneSize(const Scene& scene) {
  Vec3 lowest = scene.polygons[0].corners[0], highest = lowest;
  for (const Polygon& polygon : scene.polygons)
    for (const Vec3& c : polygon.corners) {
      lowest = {std::min(lowest.x, c.x), std::min(lowest.y, c.y), std::min(lowest.z, c.z)};
      highest = {std::max(highest.x, c.x), std::max(highest.y, c.y), std::max(highest.z, c.z)};
    }
  const Vec3 extent = highest - lowest;
  const double size = std::max({extent.x, extent.y, extent.z});
  double farthest = 0;
  for (const Vec3& corner : {lowest, highest})
    farthest = std::max({farthest, std::abs(corner.x), std::abs(corner.y), std::abs(corner.z)});
  const std::string span = "the scene's faces span " + shortNumber(size);
  if (size < kSmallestSceneSize)
    fail({scene.source, 0}, span + ", under " + shortNumber(kSmallestSceneSize) +
                                ", where the ray tracer's float arithmetic underflows: scale the scene up");
  if (farthest > kFarthestRelativeToSize * size)
    fail({scene.source, 0}, span + " at " + shortNumber(farthest) +
                                " from the origin: the ray tracer's float (7 digits) cannot place them; move them "
                                "within " + shortNumber(kFarthestRelativeToSize) + " times their span of the origin");
}

}  // namespace

Camera checkedCamera(Camera camera, bool upGiven, const std::string& where) {
  // As the scene's vertices: the ray tracer works in float (--camera 1e39,... rendered nothing).
  const std::pair<const char*, Vec3> points[] = {{"eye", camera.eye}, {"target", camera.target}};
  for (const auto& [what, point] : points)
    for (const double coordinate : {point.x, point.y, point.z})
      if (!(std::abs(coordinate) <= kLargestCoordinate))
        throw InputError(where + ": the camera's " + what + " coordinate " + shortNumber(coordinate) +
                         " is beyond +-" + shortNumber(kLargestCoordinate));
  for (const double component : {camera.up.x, camera.up.y, camera.up.z})
    if (!(std::abs(component) <= FLT_MAX))
      throw InputError(where + ": the camera's up vector " + shortNumber(component) + " is beyond the range of float");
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

// A built-in scene: installed, beside the program (RADIOSITY_SCENES_FROM_BINDIR, relative to
// the folder of /proc/self/exe, so a moved prefix still works), else in the source tree.
static std::string builtinScenePath(const std::string& name) {
  std::error_code error;
  const std::filesystem::path program = std::filesystem::read_symlink("/proc/self/exe", error);
  const std::filesystem::path installed = program.parent_path() / RADIOSITY_SCENES_FROM_BINDIR / (name + ".obj");
  if (!error && std::filesystem::is_regular_file(installed, error)) return installed.lexically_normal().string();
  return std::string(RADIOSITY_SCENES_DIR) + "/" + name + ".obj";
}

std::string resolveScenePath(const std::string& nameOrPath) {
  for (const char* builtin : {"cornell_box", "office", "cube", "gallery"})
    if (nameOrPath == builtin) return builtinScenePath(builtin);
  return nameOrPath;
}

Scene loadScene(const std::string& objPath) {
  std::ifstream in;
  const std::string whyNot = openForReading(objPath, in);
  if (!whyNot.empty()) fail({objPath, 0}, "cannot open file (" + whyNot + ")");
  ObjReading reading;
  reading.scene.source = objPath;
  reading.scene.files.push_back(objPath);
  readObj(objPath, in, reading);
  resolveMaterials(reading);
  if (reading.scene.polygons.empty()) fail({objPath, 0}, "the scene has no faces with a non-zero area");
  checkSceneSize(reading.scene);
  return std::move(reading.scene);
}

}  // namespace radiosity
