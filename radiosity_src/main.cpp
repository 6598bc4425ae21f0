// multipath: the sequential multipath radiosity solver's command line.
#include <CLI/CLI.hpp>

#include <cmath>
#include <cstdio>
#include <sstream>

#include "output_files.h"
#include "scene.h"
#include "solver.h"
#include "stopwatch.h"

using namespace radiosity;

namespace {

Camera parseCamera(const std::string& text) {
  std::vector<double> v;
  std::stringstream in(text);
  for (std::string part; std::getline(in, part, ',');) v.push_back(std::stod(part));
  if (v.size() != 7 || !std::all_of(v.begin(), v.end(), [](double x) { return std::isfinite(x); }))
    throw InputError("--camera: expected EX,EY,EZ,TX,TY,TZ,FOV (seven numbers), got '" + text + "'");
  Camera camera;
  camera.eye = {v[0], v[1], v[2]};
  camera.target = {v[3], v[4], v[5]};
  camera.verticalFovDegrees = v[6];
  return camera;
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

int main(int argc, char** argv) {
  const Stopwatch wall;
  CLI::App app{"Sequential Monte Carlo multipath radiosity (global lines on Embree 3, one thread)."};
  std::string sceneArg = "cornell_box", csvPath, pngPath, jsonPath, cameraArg, imageSize = "512x512";
  SolverOptions options;
  double lines = double(options.lines), firstShotLines = -1;
  app.add_option("--scene", sceneArg, "OBJ file, or a built-in scene: cornell_box, office, cube")
      ->capture_default_str();
  app.add_option("--lines", lines, "global lines cast and stored for the multipath iterations")
      ->capture_default_str()->check(CLI::PositiveNumber);
  app.add_option("--first-shot-lines", firstShotLines, "rays shot from the emitters for direct light (default: --lines)")
      ->check(CLI::PositiveNumber);
  app.add_option("--lines-per-bundle", options.linesPerBundle,
                 "lines (and first-shot rays) per unit of work: a row of stored transfers, one cluster chunk")
      ->capture_default_str()->check(CLI::PositiveNumber);
  app.add_option("--seed", options.seed, "seed of the counter-based random numbers")->capture_default_str();
  app.add_option("--patch-area", options.patchArea, "largest patch area, in scene units squared")
      ->capture_default_str()->check(CLI::PositiveNumber);
  std::string unshotArg = "immediate", shareByArg = "actual";
  app.add_option("--unshot", unshotArg, "immediate (the original algorithm) or deferred (the parallel form)")
      ->check(CLI::IsMember({"immediate", "deferred"}))->capture_default_str();
  app.add_option("--share-by", shareByArg,
                 "split a patch's unshot power by the actual or the expected number of lines crossing it")
      ->check(CLI::IsMember({"actual", "expected"}))->capture_default_str();
  app.add_option("--tolerance", options.tolerance, "stop when the unshot power left is under this fraction of the emitted")
      ->capture_default_str()->check(CLI::PositiveNumber);
  app.add_option("--iterations", options.maxIterations, "stop after this many iterations at the latest")
      ->check(CLI::NonNegativeNumber);
  std::string hierarchyArg = "off";
  app.add_option("--hierarchy", hierarchyArg,
                 "off (flat multipath), auto (the scene decides) or N: levels of subscenes, the whole scene included")
      ->capture_default_str();
  app.add_option("--vp-grid", options.hierarchy.vpGrid, "each virtual wall is cut into N x N virtual patches")
      ->capture_default_str()->check(CLI::Range(1, 64));
  app.add_option("--ar-grid", options.hierarchy.arGrid,
                 "the hemisphere over each virtual patch is cut into N x N angular regions")
      ->capture_default_str()->check(CLI::Range(1, 64));
  std::string sharingArg = "density";
  app.add_option("--line-sharing", sharingArg,
                 "how --lines is shared among subscenes: density (one density everywhere) or patches "
                 "(R sqrt(patches held) per subscene: least area-weighted error for the lines)")
      ->check(CLI::IsMember({"density", "patches"}))->capture_default_str();
  app.add_option("--out-csv", csvPath, "per-patch radiosity (CSV)");
  app.add_option("--out-png", pngPath, "image of the solution from the scene's camera (PNG)");
  app.add_option("--out-json", jsonPath, "run summary (JSON)");
  app.add_option("--camera", cameraArg, "EX,EY,EZ,TX,TY,TZ,FOV: eye, target and vertical field of view in degrees");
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
    if (std::fmod(lines, 1) != 0 || (firstShotLines > 0 && std::fmod(firstShotLines, 1) != 0))
      throw InputError("--lines and --first-shot-lines take whole numbers (1e6 is fine)");
    options.lines = static_cast<std::int64_t>(lines);
    options.unshot = unshotArg == "deferred" ? UnshotMode::Deferred : UnshotMode::Immediate;
    options.shareBy = shareByArg == "expected" ? ShareBy::ExpectedCrossings : ShareBy::ActualCrossings;
    options.firstShotLines = static_cast<std::int64_t>(firstShotLines);
    options.hierarchy.mode = parseHierarchyMode(hierarchyArg, options.hierarchy.levels);
    options.hierarchy.sharing =
        sharingArg == "patches" ? HierarchyRequest::Sharing::Patches : HierarchyRequest::Sharing::Density;
    int width = 0, height = 0;
    char x = 0;
    std::istringstream size(imageSize);
    if (!(size >> width >> x >> height) || x != 'x' || width <= 0 || height <= 0)
      throw InputError("--image-size: expected WIDTHxHEIGHT, got '" + imageSize + "'");
    const std::optional<Camera> camera = cameraArg.empty() ? std::nullopt : std::optional(parseCamera(cameraArg));

    const Scene scene = loadScene(resolveScenePath(sceneArg));
    if (scene.droppedDegenerateFaces > 0)
      std::fprintf(stderr, "multipath: warning: %s: %d zero-area faces dropped\n", scene.source.c_str(),
                   scene.droppedDegenerateFaces);
    const Solution solution = solve(scene, options);
    const RunSummary& s = solution.summary;
    std::fprintf(stderr, "multipath: %lld patches, %d channel(s), %lld lines, %lld iterations, unshot left %.3g of emitted\n",
                 static_cast<long long>(s.patches), s.channels, static_cast<long long>(s.linesCast),
                 static_cast<long long>(s.iterations), s.unshotPowerLeft / s.emittedPower);
    if (!csvPath.empty()) writeCsv(csvPath, solution, scene);
    if (!pngPath.empty()) writePng(pngPath, solution, camera ? *camera : defaultCamera(scene, solution), width, height);
    if (!jsonPath.empty()) writeJsonSummary(jsonPath, solution, options, sceneArg, wall.seconds());
  } catch (const InputError& e) {
    std::fprintf(stderr, "multipath: error: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "multipath: error: %s\n", e.what());
    return 1;
  }
  return 0;
}
