#include "command_line.h"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cfloat>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <tuple>

#include "setting_words.h"

using namespace radiosity;

namespace {

// What a number option accepts: a finite number from `lowest` (or above it, when
// `lowestExcluded`) to `highest`, a whole one when `whole`.
struct NumberRange {
  double lowest, highest;
  bool lowestExcluded = false;
  bool whole = false;
};

constexpr double kMostLines = 1e12;  // a million lines take about a second: 1e12 take weeks
constexpr int kLargestImageSide = 16384;

std::string describe(const NumberRange& range) {
  char text[96];
  if (range.whole)
    std::snprintf(text, sizeof text, "a whole number from %.15g to %.15g", range.lowest, range.highest);
  else if (range.highest == DBL_MAX)
    std::snprintf(text, sizeof text, "a finite number %s %.15g", range.lowestExcluded ? "above" : "from", range.lowest);
  else
    std::snprintf(text, sizeof text, "a number in %s%.15g, %.15g]", range.lowestExcluded ? "(" : "[", range.lowest,
                  range.highest);
  return text;
}

// `text` as a number, when all of it is one and it is finite (no overflow, no underflow).
std::optional<double> finiteNumber(const std::string& text) {
  char* end = nullptr;
  errno = 0;
  const double value = std::strtod(text.c_str(), &end);
  if (end == text.c_str() || *end != '\0' || errno == ERANGE || !std::isfinite(value)) return std::nullopt;
  return value;
}

// The check of a number option on the text as given: CLI11's ranges let nan through, and the
// refusal names the value and what is allowed.
CLI::Validator numberIn(const NumberRange& range) {
  return CLI::Validator(
      [range](std::string& text) -> std::string {
        const std::optional<double> v = finiteNumber(text);
        const bool inRange = v && (range.lowestExcluded ? *v > range.lowest : *v >= range.lowest) &&
                             *v <= range.highest && (!range.whole || *v == std::floor(*v));
        return inRange ? std::string() : "'" + text + "' is not " + describe(range);
      },
      describe(range));
}

// The seed takes all of 0 to 2^64 - 1, which a double cannot tell apart: checked as digits.
CLI::Validator seedNumber() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        errno = 0;
        char* end = nullptr;
        std::strtoull(text.c_str(), &end, 10);
        const bool digitsOnly = !text.empty() && text.find_first_not_of("0123456789") == std::string::npos;
        return digitsOnly && *end == '\0' && errno != ERANGE
                   ? std::string()
                   : "'" + text + "' is not a whole number from 0 to 18446744073709551615";
      },
      "0 to 2^64 - 1");
}

// --camera EX,EY,EZ,TX,TY,TZ,FOV or EX,EY,EZ,TX,TY,TZ,UX,UY,UZ,FOV.
Camera parseCamera(const std::string& text) {
  std::vector<double> v;
  std::stringstream in(text);
  bool allNumbers = true;
  for (std::string part; std::getline(in, part, ',');) {
    const std::optional<double> number = finiteNumber(part);
    allNumbers = allNumbers && number;
    v.push_back(number.value_or(0));
  }
  if (!allNumbers || (v.size() != 7 && v.size() != 10))
    throw InputError("--camera: expected EX,EY,EZ,TX,TY,TZ,FOV or EX,EY,EZ,TX,TY,TZ,UX,UY,UZ,FOV (finite numbers), got '" +
                     text + "'");
  Camera camera;
  camera.eye = {v[0], v[1], v[2]};
  camera.target = {v[3], v[4], v[5]};
  const bool upGiven = v.size() == 10;
  if (upGiven) camera.up = {v[6], v[7], v[8]};
  camera.verticalFovDegrees = v.back();
  return checkedCamera(camera, upGiven, "--camera");
}

// One side of --image-size: 1 to 6 decimal digits, nothing else; 0 for anything else.
int parseImageSide(const std::string& digits) {
  const bool plain = !digits.empty() && digits.size() <= 6 &&
                     std::all_of(digits.begin(), digits.end(), [](unsigned char c) { return std::isdigit(c) != 0; });
  return plain ? std::stoi(digits) : 0;
}

// --image-size WIDTHxHEIGHT, each side from 1 to kLargestImageSide pixels.
std::pair<int, int> parseImageSize(const std::string& text) {
  const std::size_t x = text.find('x');
  const int width = x == std::string::npos ? 0 : parseImageSide(text.substr(0, x));
  const int height = x == std::string::npos ? 0 : parseImageSide(text.substr(x + 1));
  if (width < 1 || height < 1 || width > kLargestImageSide || height > kLargestImageSide)
    throw InputError("--image-size: expected WIDTHxHEIGHT, each from 1 to " + std::to_string(kLargestImageSide) +
                     ", got '" + text + "'");
  return {width, height};
}

// --hierarchy off | auto | N (1 to 16 levels).
HierarchyRequest::Mode parseHierarchyMode(const std::string& text, int& levels) {
  if (text == "off") return HierarchyRequest::Mode::Off;
  if (text == "auto") return HierarchyRequest::Mode::Auto;
  size_t used = 0;
  int n = 0;
  try {
    n = std::stoi(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != text.size() || used == 0 || n < 1 || n > 16)
    throw InputError("--hierarchy: expected off, auto or a number of levels from 1 to 16, got '" + text + "'");
  levels = n;
  return HierarchyRequest::Mode::Levels;
}

}  // namespace

namespace radiosity {

std::optional<int> parseCommandLine(int argc, char** argv, CommandLine& line) {
  CLI::App app{"Sequential Monte Carlo multipath radiosity (global lines on Embree 3, one thread)."};
  std::string cameraArg, imageSize = "512x512";
  SolverOptions& options = line.options;
  // Counts are read as doubles so that 1e6 is accepted, and checked whole and in range before
  // they become integers.
  double lines = double(options.lines), firstShotLines = -1, linesPerBundle = double(options.linesPerBundle),
         maxIterations = double(options.maxIterations);
  const NumberRange lineCount{1, kMostLines, false, true};
  app.add_option("--scene", line.scene, "OBJ file, or a built-in scene: cornell_box, office, cube, gallery")
      ->capture_default_str();
  app.add_option("--lines", lines, "global lines cast and stored for the multipath iterations")
      ->capture_default_str()->type_name("N")->check(numberIn(lineCount));
  app.add_option("--first-shot-lines", firstShotLines, "rays shot from the emitters for direct light (default: --lines)")
      ->type_name("N")->check(numberIn(lineCount));
  app.add_option("--lines-per-bundle", linesPerBundle,
                 "lines (and first-shot rays) per unit of work: a row of stored transfers, one cluster chunk")
      ->capture_default_str()->type_name("N")->check(numberIn({1, 1e9, false, true}));
  app.add_option("--seed", options.seed, "seed of the counter-based random numbers")->capture_default_str()
      ->check(seedNumber());
  app.add_option("--patch-area", options.patchArea, "largest patch area, in scene units squared")
      ->capture_default_str()->check(numberIn({0, DBL_MAX, true}));
  std::string unshotArg = "immediate", shareByArg = "actual";
  app.add_option("--unshot", unshotArg, "immediate (the original algorithm) or deferred (the parallel form)")
      ->check(CLI::IsMember(allWords<UnshotMode>()))->capture_default_str();
  app.add_option("--share-by", shareByArg,
                 "split a patch's unshot power by the actual or the expected number of lines crossing it")
      ->check(CLI::IsMember(allWords<ShareBy>()))->capture_default_str();
  app.add_option("--tolerance", options.tolerance, "stop when the unshot power left is under this fraction of the emitted")
      ->capture_default_str()->check(numberIn({0, 1, true}));
  app.add_option("--iterations", maxIterations, "stop after this many iterations at the latest")
      ->capture_default_str()->type_name("N")->check(numberIn({0, 1e9, false, true}));
  std::string hierarchyArg = "off";
  app.add_option("--hierarchy", hierarchyArg,
                 "off (flat multipath), auto (the scene decides) or N: levels of subscenes, the whole scene included")
      ->capture_default_str();
  app.add_option("--vp-grid", options.hierarchy.vpGrid,
                 "each virtual wall is cut into N x N virtual patches (default: with --ar-grid, sized so that a "
                 "region holds about 20 of the parent's lines; 4 when only --ar-grid is given)")
      ->type_name("N")->check(numberIn({1, 64, false, true}));
  app.add_option("--ar-grid", options.hierarchy.arGrid,
                 "the hemisphere over each virtual patch is cut into N x N angular regions (default: sized with "
                 "--vp-grid; 8 when only --vp-grid is given)")
      ->type_name("N")->check(numberIn({1, 64, false, true}));
  std::string sharingArg = "need";
  app.add_option("--line-sharing", sharingArg,
                 "how --lines is shared among subscenes: need (a box's density is the room's times the square root "
                 "of how much smaller its patches are), density (one density everywhere) or patches (sqrt(half box "
                 "surface x patches held) per subscene)")
      ->check(CLI::IsMember(allWords<HierarchyRequest::Sharing>()))->capture_default_str();
  // An empty path would pass for the option not given: the output asked for, silently not written.
  const CLI::Validator aFile(
      [](std::string& path) { return path.empty() ? std::string("an empty path names no file") : std::string(); },
      "FILE");
  app.add_option("--out-csv", line.csvPath, "per-patch radiosity (CSV)")->check(aFile);
  app.add_option("--out-png", line.pngPath, "image of the solution from the scene's camera (PNG)")->check(aFile);
  app.add_option("--out-json", line.jsonPath, "run summary (JSON)")->check(aFile);
  app.add_option("--out-mesh", line.meshPaths,
                 "the solution as a mesh with vertex colours and radiosity, by extension: FILE.ply (binary PLY) or "
                 "FILE.glb (glTF 2.0); may be given more than once")
      ->type_name("FILE")->expected(1)->allow_extra_args(false)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  app.add_option("--crease-angle", line.creaseAngle,
                 "faces meeting at this angle (degrees) or less are shaded smoothly across their edge in the PNG "
                 "and the meshes; larger angles stay hard edges")
      ->capture_default_str()->type_name("DEG")->check(numberIn({0, 180}));
  app.add_option("--camera", cameraArg,
                 "EX,EY,EZ,TX,TY,TZ[,UX,UY,UZ],FOV: eye, target, optionally up, and vertical field of view in degrees");
  app.add_option("--image-size", imageSize, "WIDTHxHEIGHT of the PNG")->capture_default_str();
  try {
    app.parse(argc, argv);
  } catch (const CLI::Success& e) {  // --help
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::fprintf(stderr, "multipath: error: %s (see --help)\n", e.what());
    return 2;
  }
  try {
    options.lines = static_cast<std::int64_t>(lines);
    options.firstShotLines = static_cast<std::int64_t>(firstShotLines);
    options.linesPerBundle = static_cast<std::int64_t>(linesPerBundle);
    options.maxIterations = static_cast<std::int64_t>(maxIterations);
    options.unshot = settingFromWord<UnshotMode>(unshotArg);
    options.shareBy = settingFromWord<ShareBy>(shareByArg);
    options.hierarchy.mode = parseHierarchyMode(hierarchyArg, options.hierarchy.levels);
    options.hierarchy.sharing = settingFromWord<HierarchyRequest::Sharing>(sharingArg);
    std::tie(line.width, line.height) = parseImageSize(imageSize);
    if (!cameraArg.empty()) line.camera = parseCamera(cameraArg);
  } catch (const InputError& e) {
    std::fprintf(stderr, "multipath: error: %s\n", e.what());
    return 2;
  }
  return std::nullopt;
}

}  // namespace radiosity
