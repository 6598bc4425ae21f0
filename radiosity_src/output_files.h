// The solver's outputs: the per-patch CSV, the JSON run summary and the rendered PNG, and the
// set of files they go to (the exported meshes are in mesh_export.h).
#pragma once

#include <array>
#include <string>
#include <vector>

#include "scene.h"
#include "solver.h"
#include "tone_map.h"
#include "vertex_radiosity.h"

namespace radiosity {

std::string csvText(const Solution& solution, const Scene& scene);
// The stages the program times around solve(): reading the scene, the checks before the run
// (resource estimate, output paths), and the outputs up to the JSON summary itself (CSV, vertex
// radiosity, rendering, PNG and mesh encoding).
struct ProgramStageSeconds {
  double load = 0, checks = 0, output = 0;
};
std::string jsonSummaryText(const Solution& solution, const SolverOptions& options, const std::string& scene,
                            const ProgramStageSeconds& program, double wallSeconds);

// The solution seen from a camera: linear radiosity per pixel, rows from the top, black where no
// front face is seen; and the tone map whose white is the 95th percentile of what is seen, so a
// bright lamp cannot darken the whole picture.
struct Rendering {
  int width = 0, height = 0;
  std::vector<std::array<double, 3>> pixels;
  ToneMap tone;
};
// Ray-casts from `camera` (checked: see checkedCamera), the vertex radiosity of `mesh` (built from
// `solution`) interpolated across each triangle.
Rendering render(const Solution& solution, const VertexMesh& mesh, const Camera& camera, int width, int height);
// The rendering tone-mapped to sRGB: the PNG file's bytes.
std::string pngBytes(const Rendering& rendering);

// The scene's own camera, or one that looks at the whole scene from its front (+z side).
Camera defaultCamera(const Scene& scene, const Solution& solution);

// The run's output files, all or none. Every path is checked when the set is made, before any
// work: each must be a new name or a regular file (a symbolic link is written through to its
// target), its folder must take a new file, no two outputs and no output and input may be the
// same file. Contents are written to temporaries beside their targets, every write checked, and
// only when all were written are they renamed into place; a failure leaves every earlier file
// as it was and no temporary behind.
class OutputFiles {
 public:
  struct Request {
    std::string option;  // --out-csv: names the file in messages
    std::string path;    // empty: not asked for
  };
  // Throws InputError naming the option and the path.
  OutputFiles(const std::vector<Request>& requests, const std::vector<std::string>& inputs);
  ~OutputFiles();
  OutputFiles(const OutputFiles&) = delete;
  OutputFiles& operator=(const OutputFiles&) = delete;

  bool wanted(const std::string& option) const;
  // Writes the output of `option` to its temporary; throws std::runtime_error on a failed write.
  void write(const std::string& option, const std::string& bytes);
  // The same for an option given more than once (--out-mesh): the request for `path`.
  void write(const std::string& option, const std::string& path, const std::string& bytes);
  // Renames every temporary onto its target; throws std::runtime_error when one was not written
  // or a rename fails (which, the folders having been checked, takes the file system changing
  // under the run).
  void publish();

 private:
  struct Output {
    std::string option, given;  // for messages
    std::string target;         // the file replaced: symbolic links followed
    std::string temporary;      // written, not yet renamed onto the target
  };
  Output& find(const std::string& option, const std::string* path);  // path null: the first
  void writeTo(Output& output, const std::string& bytes);
  std::vector<Output> outputs_;
};

}  // namespace radiosity
