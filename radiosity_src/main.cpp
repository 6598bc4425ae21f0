// multipath: the sequential multipath radiosity solver's command line.
#include <csignal>
#include <cstdint>
#include <cstdio>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "command_line.h"
#include "mesh_export.h"
#include "output_files.h"
#include "run_resources.h"
#include "scene.h"
#include "solver.h"
#include "stopwatch.h"
#include "vertex_radiosity.h"

using namespace radiosity;

int main(int argc, char** argv) {
  const Stopwatch wall;
  // Past `ulimit -f` a write then fails with EFBIG, reported like a full disk, instead of the
  // signal killing the run with its temporaries left behind.
  std::signal(SIGXFSZ, SIG_IGN);
  CommandLine line;
  try {
    if (const std::optional<int> status = parseCommandLine(argc, argv, line)) return *status;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "multipath: error: %s\n", e.what());
    return 1;
  }
  const SolverOptions& options = line.options;
  const std::string &sceneArg = line.scene, &csvPath = line.csvPath, &pngPath = line.pngPath,
                    &jsonPath = line.jsonPath;
  const std::vector<std::string>& meshPaths = line.meshPaths;
  const double creaseAngle = line.creaseAngle;
  const int width = line.width, height = line.height;
  const std::optional<Camera>& camera = line.camera;

  try {
    std::vector<MeshFormat> meshFormats;
    for (const std::string& path : meshPaths) meshFormats.push_back(meshFormatOf("--out-mesh", path));

    ProgramStageSeconds stages;
    const Stopwatch loadWatch;
    const Scene scene = loadScene(resolveScenePath(sceneArg));
    stages.load = loadWatch.seconds();
    const Stopwatch checksWatch;
    // Everything that can be refused is refused here, before the solve.
    std::vector<OutputFiles::Request> requests{
        {"--out-csv", csvPath}, {"--out-png", pngPath}, {"--out-json", jsonPath}};
    for (const std::string& path : meshPaths) requests.push_back({"--out-mesh", path});
    OutputFiles outputs(requests, scene.files);
    // The meshes are coloured with the image's exposure, so they render the image too.
    const bool rendered = !pngPath.empty() || !meshPaths.empty();
    const std::int64_t pixels = rendered ? std::int64_t(width) * height : 0;
    ResourceEstimate need = estimateResources(scene, options, pixels);
    const AvailableMemory available = availableMemory();
    requireResources(need, available);
    PreparedScene prepared = prepareScene(scene, options);
    addHierarchyRegions(need, scene, prepared.plan, options);
    requireResources(need, available);
    if (scene.droppedDegenerateFaces > 0)
      std::fprintf(stderr, "multipath: warning: %s: %d zero-area faces dropped\n", scene.source.c_str(),
                   scene.droppedDegenerateFaces);
    if (scene.facesWithDefaultMaterial > 0)
      std::fprintf(stderr,
                   "multipath: warning: %s: faces without a material (no usemtl before them): %d, made grey "
                   "(reflectance 0.5, no emission)\n",
                   scene.source.c_str(), scene.facesWithDefaultMaterial);
    stages.checks = checksWatch.seconds() - prepared.meshSeconds - prepared.planSeconds;  // solve() reports those

    const Solution solution = solve(scene, options, std::move(prepared));
    const RunSummary& s = solution.summary;
    std::fprintf(stderr, "multipath: %lld patches, %d channel(s), %lld lines, %lld iterations, unshot left %.3g of emitted\n",
                 static_cast<long long>(s.patches), s.channels, static_cast<long long>(s.linesCast),
                 static_cast<long long>(s.iterations), s.unshotPowerLeft / s.emittedPower);
    if (options.hierarchy.mode == HierarchyRequest::Mode::Auto)
      std::fprintf(stderr, "multipath: hierarchy: %s\n", s.hierarchy.reason.c_str());
    const Stopwatch outputWatch;
    if (outputs.wanted("--out-csv")) outputs.write("--out-csv", csvText(solution, scene));
    if (rendered) {
      const VertexMesh mesh = vertexRadiosity(solution.patches, solution.radiosity, creaseAngle);
      const Rendering rendering =
          render(solution, mesh, camera ? *camera : defaultCamera(scene, solution), width, height);
      if (outputs.wanted("--out-png")) outputs.write("--out-png", pngBytes(rendering));
      for (size_t i = 0; i < meshPaths.size(); ++i)
        outputs.write("--out-mesh", meshPaths[i], meshBytes(meshFormats[i], mesh, rendering.tone));
    }
    stages.output = outputWatch.seconds();
    if (outputs.wanted("--out-json"))
      outputs.write("--out-json", jsonSummaryText(solution, options, sceneArg, stages, wall.seconds()));
    outputs.publish();
  } catch (const InputError& e) {
    std::fprintf(stderr, "multipath: error: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "multipath: error: %s\n", e.what());
    return 1;
  }
  return 0;
}
