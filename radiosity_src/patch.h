// A patch: the unit of the radiosity solution, one flat triangle or convex quad.
#pragma once

#include <array>
#include <cstdint>

#include "vec3.h"

namespace radiosity {

// Trivially copyable, so the state can hold a std::vector<Patch> and ship it between nodes.
struct Patch {
  std::array<Vec3, 4> corners;  // a triangle repeats its last corner (Embree's quad encoding)
  Vec3 normal;                  // unit, towards the front (counter-clockwise corners)
  Vec3 centroid;
  double area = 0;
  std::int32_t material = 0;
  std::int32_t polygon = 0;  // index of the scene polygon it was cut from
  std::int32_t object = 0;
  std::int32_t cornerCount = 4;
};

}  // namespace radiosity
