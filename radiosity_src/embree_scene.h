// The patches as an Embree 3 scene: one quad geometry (triangles repeat their last corner), so
// Embree's primID is the patch index. Built on a one-thread device: the sequential baseline.
#pragma once

#include <embree3/rtcore.h>

#include <vector>

#include "patch.h"

namespace radiosity {

// One place where a ray crossed a patch.
struct RayHit {
  double distance;
  std::int32_t patch;
};

class EmbreeScene {
 public:
  explicit EmbreeScene(const std::vector<Patch>& patches);
  ~EmbreeScene();
  EmbreeScene(const EmbreeScene&) = delete;
  EmbreeScene& operator=(const EmbreeScene&) = delete;

  // Every crossing of the segment origin + t*direction, t in [0, maxDistance], in no order.
  void allHits(const Vec3& origin, const Vec3& direction, double maxDistance,
               std::vector<RayHit>& hits) const;

  // The nearest crossing, or patch -1.
  RayHit firstHit(const Vec3& origin, const Vec3& direction, double maxDistance) const;

  size_t patchCount() const { return patchCount_; }

 private:
  RTCDevice device_ = nullptr;
  RTCScene scene_ = nullptr;
  size_t patchCount_ = 0;
};

}  // namespace radiosity
