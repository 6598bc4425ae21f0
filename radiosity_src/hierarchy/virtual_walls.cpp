#include "hierarchy/virtual_walls.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "random_stream.h"

namespace radiosity {
namespace {

constexpr double kTwoPi = 6.283185307179586;

int clampCell(double x, int cells) { return std::clamp(static_cast<int>(std::floor(x * cells)), 0, cells - 1); }

// The sector of the direction (x, y) in a wall's plane as the angular grid numbers it: of m
// equal sectors from the u axis, clampCell(atan2(y, x) / 2 pi, m).
int sectorByAtan2(double x, double y, int m) {
  double azimuth = std::atan2(y, x);
  if (azimuth < 0) azimuth += kTwoPi;
  return clampCell(azimuth / kTwoPi, m);
}

// A stand-in for the angle of (x, y), growing with it from 0 to 4 round the circle (one per
// quadrant), for a division instead of an atan2.
double pseudoAngle(double x, double y) {
  const double p = y / (std::abs(x) + std::abs(y));
  return x < 0 ? 2 - p : y < 0 ? 4 + p : p;
}

// sectorByAtan2's sector, found by comparing pseudo-angles with the sectors' bounds. Within
// 1e-9 of a bound (rounding moves either way by some 1e-15) atan2 decides, so the sector is
// always atan2's.
int sectorOf(double x, double y, int m) {
  thread_local int boundsFor = 0;
  thread_local std::vector<double> bounds;  // the sectors' bounds as pseudo-angles, m + 1 of them
  if (m != boundsFor) {
    bounds.resize(m + 1);
    for (int j = 0; j < m; ++j) bounds[j] = pseudoAngle(std::cos(kTwoPi * j / m), std::sin(kTwoPi * j / m));
    bounds[m] = 4;
    boundsFor = m;
  }
  if (!(std::abs(x) + std::abs(y) > 0)) return sectorByAtan2(x, y, m);
  const double p = pseudoAngle(x, y);
  int j = std::clamp(static_cast<int>(p * m / 4), 0, m - 1);
  while (j > 0 && p < bounds[j]) --j;
  while (j < m - 1 && p >= bounds[j + 1]) ++j;
  constexpr double kMargin = 1e-9;
  if (p - bounds[j] < kMargin || bounds[j + 1] - p < kMargin) return sectorByAtan2(x, y, m);
  return j;
}

// The two axes spanning wall planes of `axis`, in right-handed order.
void tangentAxes(int axis, int& u, int& v) {
  u = (axis + 1) % 3;
  v = (axis + 2) % 3;
}

// The point n on `axis`, a and b on its tangent axes (tangentAxes). Spelt out per axis: stored
// into an array by index and read back as a vector, the components stalled the load that
// followed: a sixth of subsceneLine's own time went so.
Vec3 onAxes(int axis, double n, double a, double b) {
  switch (axis) {
    case 0: return {n, a, b};
    case 1: return {b, n, a};
    default: return {a, b, n};
  }
}

}  // namespace

double lineMeasure(const Vec3& lo, const Vec3& hi) {
  const Vec3 e = hi - lo;
  return e.x * e.y + e.y * e.z + e.z * e.x;
}

Line subsceneLine(const Vec3& lo, const Vec3& hi, std::uint64_t seed, std::int32_t subscene, std::uint64_t index) {
  const std::array<double, 4> u = uniform4(seed, subsceneStream(subscene), index);
  const Vec3 extent = hi - lo;
  // u[0] picks the pair of walls normal to `axis` by their area, then the side, then the
  // point's position along the first tangent axis (the rest of its 53 bits: about 50 left).
  const double pairArea[3] = {extent.y * extent.z, extent.z * extent.x, extent.x * extent.y};
  double pick = u[0] * lineMeasure(lo, hi);
  int axis = 0;
  while (axis < 2 && pick >= pairArea[axis]) pick -= pairArea[axis++];
  const double alongPair = std::clamp(2 * pick / pairArea[axis], 0.0, 2.0);
  const int side = alongPair < 1 ? 0 : 1;
  const double alongU = side == 0 ? alongPair : alongPair - 1;
  int tu = 0, tv = 0;
  tangentAxes(axis, tu, tv);
  const Vec3 origin = onAxes(axis, side == 0 ? lo[axis] : hi[axis], lo[tu] + alongU * extent[tu],
                             lo[tv] + u[1] * extent[tv]);
  // Cosine-distributed about the inward normal: sin^2 theta uniform.
  const double sinTheta = std::sqrt(u[2]), cosTheta = std::sqrt(1 - u[2]);
  const double azimuth = kTwoPi * u[3];
  const Vec3 direction = onAxes(axis, side == 0 ? cosTheta : -cosTheta, sinTheta * std::cos(azimuth),
                                sinTheta * std::sin(azimuth));
  double chord = 1e300;
  for (int a = 0; a < 3; ++a)
    if (direction[a] != 0) chord = std::min(chord, ((direction[a] > 0 ? hi[a] : lo[a]) - origin[a]) / direction[a]);
  return {origin, direction, chord};
}

bool spanThroughBox(const Vec3& origin, const Vec3& direction, const Vec3& lo, const Vec3& hi, BoxSpan& span) {
  double enter = -1e300, exit = 1e300;
  int enterWall = 0, exitWall = 0;
  for (int a = 0; a < 3; ++a) {
    const double d = direction[a];
    if (d == 0) {
      if (origin[a] <= lo[a] || origin[a] >= hi[a]) return false;
      continue;
    }
    const double tLo = (lo[a] - origin[a]) / d, tHi = (hi[a] - origin[a]) / d;
    const double tIn = std::min(tLo, tHi), tOut = std::max(tLo, tHi);
    if (tIn > enter) enter = tIn, enterWall = 2 * a + (d > 0 ? 0 : 1);
    if (tOut < exit) exit = tOut, exitWall = 2 * a + (d > 0 ? 1 : 0);
  }
  if (!(enter < exit)) return false;
  span = {enter, exit, enterWall, exitWall};
  return true;
}

std::int32_t regionAt(const Hierarchy& hierarchy, std::int32_t box, int wall, const Vec3& point,
                      const Vec3& direction) {
  const SubsceneBox& b = hierarchy.boxes[box];
  const int axis = wall / 2, g = hierarchy.vpGrid, m = hierarchy.arGrid;
  int u = 0, v = 0;
  tangentAxes(axis, u, v);
  const int vp = clampCell((point[u] - b.lo[u]) / (b.hi[u] - b.lo[u]), g) * g +
                 clampCell((point[v] - b.lo[v]) / (b.hi[v] - b.lo[v]), g);
  const double sign = direction[axis] < 0 ? -1 : 1;
  const double normal = sign * direction[axis];
  const int ring = clampCell(1 - normal * normal, m);
  const int sector = sectorOf(sign * direction[u], sign * direction[v], m);
  return b.firstRegion + (wall * g * g + vp) * m * m + ring * m + sector;
}

void regionFrame(const Hierarchy& hierarchy, std::int32_t region, Vec3& centre, Vec3& direction) {
  const std::int32_t box = hierarchy.boxOfRegion(region);
  const SubsceneBox& b = hierarchy.boxes[box];
  const int g = hierarchy.vpGrid, m = hierarchy.arGrid;
  int local = region - b.firstRegion;
  const int cell = local % (m * m);
  local /= m * m;
  const int vp = local % (g * g), wall = local / (g * g);
  const int axis = wall / 2;
  int u = 0, v = 0;
  tangentAxes(axis, u, v);
  const double fu = (vp / g + 0.5) / g, fv = (vp % g + 0.5) / g;
  centre = onAxes(axis, wall % 2 == 0 ? b.lo[axis] : b.hi[axis], b.lo[u] + fu * (b.hi[u] - b.lo[u]),
                  b.lo[v] + fv * (b.hi[v] - b.lo[v]));
  const double sin2 = (cell / m + 0.5) / m;
  const double azimuth = kTwoPi * (cell % m + 0.5) / m;
  const double s = std::sqrt(sin2);
  direction = onAxes(axis, std::sqrt(1 - sin2), s * std::cos(azimuth), s * std::sin(azimuth));
}

}  // namespace radiosity
