// The solver's outputs: the per-patch CSV, the JSON run summary and the rendered PNG.
// Each is written to a temporary file and renamed into place, so no half-written file is left.
#pragma once

#include <optional>
#include <string>

#include "scene.h"
#include "solver.h"

namespace radiosity {

void writeCsv(const std::string& path, const Solution& solution, const Scene& scene);
void writeJsonSummary(const std::string& path, const Solution& solution, const SolverOptions& options,
                      const std::string& scene, double wallSeconds);
// Renders from `camera`, radiosity interpolated at patch corners, tone-mapped to sRGB.
void writePng(const std::string& path, const Solution& solution, const Camera& camera, int width, int height);

// The scene's own camera, or one that looks at the whole scene from its front (+z side).
Camera defaultCamera(const Scene& scene, const Solution& solution);

}  // namespace radiosity
