// Where a line meets a box of the hierarchy, and which angular region of which virtual patch
// that crossing falls in. Wall w of a box is the face on axis w/2, at its low (w even) or high
// (w odd) side. A direction and its opposite fall in the same region: the hemisphere over a
// virtual patch is taken on the +axis side, so a line's crossing has one region for both of
// its directions (incoming power arrives in it one way, outgoing power leaves the other way).
// Rings of the hemisphere are of equal projected solid angle (equal steps of sin^2 theta), so
// uniformly dense lines fill them equally.
#pragma once

#include <cstdint>

#include "global_lines.h"
#include "hierarchy/subscene_hierarchy.h"

namespace radiosity {

struct BoxSpan {
  double enter = 0, exit = 0;  // distances along the line
  int enterWall = 0, exitWall = 0;
};

// Clips origin + t*direction to the box [lo, hi]; false when it misses (or only grazes) it.
bool spanThroughBox(const Vec3& origin, const Vec3& direction, const Vec3& lo, const Vec3& hi, BoxSpan& span);

// Line `index` of subscene `subscene`, from a stream of its own (the same line whatever other
// subscenes exist or how lines are split): a point uniform on the surface of the box [lo, hi]
// and a cosine-distributed direction into it, which is an isotropic uniform line conditioned
// on crossing the box (every line drawn crosses it, where one drawn on the box's sphere misses
// it about half the time). Its origin is on the box, its length the chord through it. Such
// lines stand for the measure lineMeasure(lo, hi): a patch of area A inside is crossed by
// N A / lineMeasure of N lines on average.
Line subsceneLine(const Vec3& lo, const Vec3& hi, std::uint64_t seed, std::int32_t subscene, std::uint64_t index);

// Half the surface area of the box [lo, hi]: the measure of the lines crossing it.
double lineMeasure(const Vec3& lo, const Vec3& hi);

// The global index of the region of box `box` crossed at `point` on wall `wall` along `direction`.
std::int32_t regionAt(const Hierarchy& hierarchy, std::int32_t box, int wall, const Vec3& point,
                      const Vec3& direction);

// The centre of a region's virtual patch and the unit direction at the centre of its angular
// cell (+axis hemisphere), for finding a region's neighbours.
void regionFrame(const Hierarchy& hierarchy, std::int32_t region, Vec3& centre, Vec3& direction);

}  // namespace radiosity
