// multipath's command line: every option read and checked (ranges, the camera, the image size,
// the hierarchy), before any file is opened. The cluster master takes the same (main.cpp).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "scene.h"
#include "solver.h"
#include "vertex_radiosity.h"

namespace radiosity {

struct CommandLine {
  std::string scene = "cornell_box";  // a built-in name or an OBJ path (resolveScenePath)
  std::string csvPath, pngPath, jsonPath;  // empty: not asked for
  std::vector<std::string> meshPaths;      // --out-mesh, in order
  SolverOptions options;
  double creaseAngle = kDefaultCreaseAngleDegrees;
  int width = 512, height = 512;
  std::optional<Camera> camera;  // --camera, checked; else the scene's
};

// Reads argv into `line`. When the program must end now, the exit status: 0 after printing
// --help, 2 after one line "multipath: error: ..." for an option refused; else nullopt.
std::optional<int> parseCommandLine(int argc, char** argv, CommandLine& line);

}  // namespace radiosity
