// Meshing: the scene's polygons cut into patches, the units of the radiosity solution.
#pragma once

#include <vector>

#include "patch.h"

namespace radiosity {

struct Scene;

// Cuts every polygon into patches of area at most maxPatchArea, in the non-recursive,
// index-based form of the paper's Fig. 9: a convex planar quad into an nu x nv bilinear grid,
// anything else into triangles each cut into n^2 similar triangles.
std::vector<Patch> meshScene(const Scene& scene, double maxPatchArea);

// The number of patches meshScene would cut, without cutting them: so a run can be refused
// before it meshes.
double estimatedPatchCount(const Scene& scene, double maxPatchArea);

}  // namespace radiosity
