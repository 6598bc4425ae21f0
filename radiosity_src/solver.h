// The solver's public face: options in, per-patch radiosity and a run summary out.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "hierarchy/subscene_hierarchy.h"
#include "patch.h"
#include "power_exchange.h"
#include "scene.h"

namespace radiosity {

enum class UnshotMode : int {
  Immediate = 0,  // the original algorithm: power received on a line is shot by later lines
  Deferred = 1,   // section III-B: received power waits for the next iteration (parallelizes)
};

struct SolverOptions {
  std::int64_t lines = 1000000;
  std::int64_t firstShotLines = -1;  // -1: as many as `lines`
  std::uint64_t seed = 1;
  double patchArea = 0.05;
  UnshotMode unshot = UnshotMode::Immediate;
  ShareBy shareBy = ShareBy::ActualCrossings;
  double tolerance = 1e-3;      // of the emitted power
  std::int64_t maxIterations = 100000;
  std::int64_t linesPerBundle = 65536;  // the unit of work of casting and of each iteration
  HierarchyRequest hierarchy;           // off by default: the flat solver
  std::vector<BoxSpec> explicitBoxes;   // when given (and the hierarchy is not off): these boxes
};

// What the hierarchy chose and why; per subscene, box 0 being the whole scene.
struct HierarchySummary {
  struct Subscene {
    int level = 0, parent = -1;
    std::int64_t lines = 0;
    int patches = 0, innerBoxes = 0;
    bool empty = false;
    Vec3 lo, hi;
  };
  bool hierarchical = false;
  std::string reason;
  int levels = 1, boxes = 0, vpGrid = 0, arGrid = 0, virtualPatches = 0, regions = 0;
  std::int64_t regionsWithoutLines = 0;  // no line of their box entered there: T interpolated
  double meanTransmittance = 1;
  std::vector<Subscene> subscenes;
};

// Counters and times of a run; `effects` says what ran and why, for the JSON summary.
struct RunSummary {
  std::int64_t patches = 0;
  int channels = 3;
  std::int64_t firstShotRays = 0;
  std::int64_t linesCast = 0;
  std::int64_t transfersStored = 0;
  std::int64_t iterations = 0;
  double emittedPower = 0;
  double unshotPowerLeft = 0;
  double strandedPower = 0;  // unshot power on patches no line crossed (cannot be shot)
  double firstShotSeconds = 0, castSeconds = 0, iterationSeconds = 0;
  double meshSeconds = 0;     // the scene's polygons cut into patches
  double prepareSeconds = 0;  // the rest of the set-up in solve(): tables per patch, emitters, the hierarchy's plan
  double bvhSeconds = 0;      // the Embree scene built, summed over the nodes that built one
  std::vector<std::string> effects;
  HierarchySummary hierarchy;
};

struct Solution {
  std::vector<Patch> patches;
  std::vector<std::array<double, 3>> radiosity;  // B = E + reflected, W/m^2, per patch
  RunSummary summary;
};

// The patches of a run and the hierarchy it will use, made once: the checks before the solve
// need the hierarchy's size (run_resources.h), and the solve goes on from them rather than
// cutting the scene and planning again (on the gallery that was 0.02 s of a 0.2 s run).
struct PreparedScene {
  std::vector<Patch> patches;
  HierarchyPlan plan;
  double meshSeconds = 0;  // the scene's polygons cut into patches
  double planSeconds = 0;  // the hierarchy decided
};
PreparedScene prepareScene(const Scene& scene, const SolverOptions& options);

// Solves from prepareScene(scene, options). Throws InputError when the scene calls for
// nothing that can be solved (no emitter).
Solution solve(const Scene& scene, const SolverOptions& options, PreparedScene prepared);
Solution solve(const Scene& scene, const SolverOptions& options);  // prepares the scene itself

}  // namespace radiosity
