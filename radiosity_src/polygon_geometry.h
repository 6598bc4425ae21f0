// Measures and splits the polygons of a scene: area, plane, convexity, triangulation.
#pragma once

#include <array>
#include <vector>

#include "vec3.h"

namespace radiosity {

// Newell's normal: its length is twice the area, its direction the front side (CCW corners).
Vec3 newellNormal(const std::vector<Vec3>& corners);
double polygonArea(const std::vector<Vec3>& corners);

// Area under 1e-14 of its longest edge squared: corners collinear or coinciding to rounding.
// Judged against the polygon's own size, not the scene's (one stray vertex far away must not
// make every face small), and measured from its first corner, so that a face far from the
// origin is judged as finely as one near it.
bool hasNoArea(const std::vector<Vec3>& corners);

// Largest distance of a corner from the polygon's mean plane, relative to the polygon's size.
double relativeNonPlanarity(const std::vector<Vec3>& corners);

// Convex and planar within a relative tolerance: such a quad can be one bilinear patch grid.
bool isConvexPlanar(const std::vector<Vec3>& corners);

// Ear clipping in the polygon's plane; keeps the corner order (front side) of every triangle.
// A non-planar polygon is split the same way: each triangle is flat by construction.
std::vector<std::array<Vec3, 3>> triangulate(const std::vector<Vec3>& corners);

}  // namespace radiosity
