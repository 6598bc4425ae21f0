// What a run will need, estimated from the scene and the options before anything is meshed or
// cast, so a run too big for this machine is refused in a second instead of running into
// std::bad_alloc or the OOM killer after minutes.
#pragma once

#include <cstdint>
#include <string>

#include "scene.h"
#include "solver.h"

namespace radiosity {

struct ResourceEstimate {
  double patches = 0;
  double storedCrossings = 0;  // transfers (or line elements) kept for all the iterations
  double regions = 0;          // angular regions of the hierarchy's virtual walls
  double bytes = 0;            // peak memory, with some margin
};

ResourceEstimate estimateResources(const Scene& scene, const SolverOptions& options, std::int64_t imagePixels);

// Adds the angular regions of the hierarchy the run will lay out (6 vp^2 ar^2 per box, each
// holding a dozen numbers: 64 x 64 grids take 20 GB a box). How many boxes depends on how the
// objects cluster, so this takes the plan the solve will use (prepareScene's, which meshes the
// scene: make it only once the patches are known to fit).
void addHierarchyRegions(ResourceEstimate& need, const Scene& scene, const HierarchyPlan& plan,
                         const SolverOptions& options);

// Memory a new allocation can get without swapping: MemAvailable of /proc/meminfo (else free
// physical pages), lowered to what the cgroup still allows when it sets a limit.
struct AvailableMemory {
  double bytes = 0;
  std::string source;  // where the figure came from, for the message
};
AvailableMemory availableMemory();

// Throws InputError, with the numbers, when the run needs more patches or regions than the
// solver can index or more memory than is available.
void requireResources(const ResourceEstimate& need, const AvailableMemory& available);

}  // namespace radiosity
