// First shot: direct light, by rays shot from the emitters themselves (a point uniform on the
// emitter, a cosine-distributed direction) rather than by global lines, which would spend most
// lines missing small sources. Rays are stratified over the emitters by emitted power.
#pragma once

#include <cstdint>
#include <vector>

#include "colour_table.h"
#include "embree_scene.h"
#include "global_lines.h"

namespace radiosity {

// Which emitter ray r of N belongs to: ray r starts on emitter s when (r + 1/2)/N falls in
// [cdf[s-1], cdf[s]); rays[s] counts them, so each carries exactly 1/rays[s] of its power.
struct EmitterTable {
  std::vector<std::int32_t> patch;
  std::vector<double> cdf;
  std::vector<std::int64_t> rays;
};

// emission is per patch (W/m^2); emitters with no ray at this N are reported by the caller
// (their power would be lost).
EmitterTable tabulateEmitters(const std::vector<Patch>& patches, ConstColours emission, std::int64_t rays);

// What the first shot shoots into: the scene, its materials per patch and its emitters.
struct FirstShotScene {
  const EmbreeScene& bvh;
  const std::vector<Patch>& patches;
  ConstColours emission;     // W/m^2
  ConstColours reflectance;
  const EmitterTable& emitters;
  const BoundingSphere& sphere;
};

// Rays [first, first + count) of the `total` drawn from `seed` (stratified over all of them).
struct RayRange {
  std::uint64_t seed;
  std::int64_t total, first, count;
};

// Adds rho_j * carried power to received[j] for each patch j whose front a ray reaches first.
void shootFromEmitters(const FirstShotScene& scene, const RayRange& rays, Colours received);

}  // namespace radiosity
