// Small scenes built in memory for the solver's tests, and the exact answers they are checked
// against: form factors of rectangles from Howell's catalogue of configuration factors, and
// closed scenes whose radiosity is known in closed form (the white world: E = 1 - rho on every
// patch gives B = 1 everywhere; a closed room of uniform rho: sum A B = emitted / (1 - rho);
// the six-patch unit cube with an emitting floor, whose face radiosities are tabulated in
// closed_scene_test.cpp). Monte Carlo answers are compared within a tolerance derived from the
// number of lines: the error falls as 1/sqrt(N), sigma ~ sqrt(F (1 - F) / n) for a form factor.
#pragma once

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "global_lines.h"
#include "scene.h"
#include "solver.h"

namespace radiosity::testing {

inline int addMaterial(Scene& scene, const std::string& name, double rho, double emission) {
  scene.materials.push_back({name, {rho, rho, rho}, {emission, emission, emission}});
  return static_cast<int>(scene.materials.size()) - 1;
}

// A polygon whose front faces along `facing` (the corners are reversed if needed).
inline void addFace(Scene& scene, std::vector<Vec3> corners, const Vec3& facing, int material, int object = 0) {
  Vec3 n;
  for (size_t i = 0; i < corners.size(); ++i) n += cross(corners[i], corners[(i + 1) % corners.size()]);
  if (dot(n, facing) < 0) std::reverse(corners.begin(), corners.end());
  scene.polygons.push_back({std::move(corners), material, object});
}

// The same face as two triangles (a shared diagonal edge, for leak tests).
inline void addSplitFace(Scene& scene, const std::vector<Vec3>& q, const Vec3& facing, int material) {
  addFace(scene, {q[0], q[1], q[2]}, facing, material);
  addFace(scene, {q[0], q[2], q[3]}, facing, material);
}

// Inside faces of the box [lo, hi]; face 0 (the floor, y = lo.y) gets `floorMaterial`.
inline void addRoom(Scene& scene, const Vec3& lo, const Vec3& hi, int floorMaterial, int material,
                    bool asTriangles = false) {
  const double x0 = lo.x, y0 = lo.y, z0 = lo.z, x1 = hi.x, y1 = hi.y, z1 = hi.z;
  const std::vector<std::pair<std::vector<Vec3>, Vec3>> faces = {
      {{{x0, y0, z0}, {x1, y0, z0}, {x1, y0, z1}, {x0, y0, z1}}, {0, 1, 0}},
      {{{x0, y1, z0}, {x1, y1, z0}, {x1, y1, z1}, {x0, y1, z1}}, {0, -1, 0}},
      {{{x0, y0, z0}, {x0, y1, z0}, {x0, y1, z1}, {x0, y0, z1}}, {1, 0, 0}},
      {{{x1, y0, z0}, {x1, y1, z0}, {x1, y1, z1}, {x1, y0, z1}}, {-1, 0, 0}},
      {{{x0, y0, z0}, {x1, y0, z0}, {x1, y1, z0}, {x0, y1, z0}}, {0, 0, 1}},
      {{{x0, y0, z1}, {x1, y0, z1}, {x1, y1, z1}, {x0, y1, z1}}, {0, 0, -1}},
  };
  for (size_t f = 0; f < faces.size(); ++f) {
    const int m = f == 0 ? floorMaterial : material;
    if (asTriangles) addSplitFace(scene, faces[f].first, faces[f].second, m);
    else addFace(scene, faces[f].first, faces[f].second, m);
  }
}

// Outside faces of the solid box [lo, hi].
inline void addSolidBox(Scene& scene, const Vec3& lo, const Vec3& hi, int material) {
  const size_t before = scene.polygons.size();
  addRoom(scene, lo, hi, material, material);
  for (size_t i = before; i < scene.polygons.size(); ++i)
    std::reverse(scene.polygons[i].corners.begin(), scene.polygons[i].corners.end());
}

// The unit cube, one patch per face: the floor emits E = 1, every face has reflectance rho.
inline Scene unitCube(double rho, bool asTriangles = false) {
  Scene scene;
  scene.source = "unit cube";
  const int grey = addMaterial(scene, "grey", rho, 0);
  const int emitter = addMaterial(scene, "emitter", rho, 1);
  addRoom(scene, {0, 0, 0}, {1, 1, 1}, emitter, grey, asTriangles);
  return scene;
}

// A room with a box standing in it, every reflectance different, E = 1 - rho: B = 1 exactly.
inline Scene whiteWorld() {
  Scene scene;
  scene.source = "white world";
  const double rhos[] = {0.3, 0.5, 0.7, 0.9};
  int materials[4];
  for (int i = 0; i < 4; ++i) materials[i] = addMaterial(scene, "m" + std::to_string(i), rhos[i], 1 - rhos[i]);
  addRoom(scene, {0, 0, 0}, {2, 1.5, 1}, materials[0], materials[1]);
  addSolidBox(scene, {0.6, 0.05, 0.3}, {1.2, 0.7, 0.6}, materials[2]);
  addSolidBox(scene, {1.4, 0.9, 0.2}, {1.8, 1.2, 0.8}, materials[3]);  // floating occluder
  return scene;
}

// Howell's catalogue: parallel directly opposed a x b rectangles at distance c.
inline double parallelRectanglesFormFactor(double a, double b, double c) {
  const double X = a / c, Y = b / c;
  return 2 / (M_PI * X * Y) *
         (std::log(std::sqrt((1 + X * X) * (1 + Y * Y) / (1 + X * X + Y * Y))) +
          X * std::sqrt(1 + Y * Y) * std::atan(X / std::sqrt(1 + Y * Y)) +
          Y * std::sqrt(1 + X * X) * std::atan(Y / std::sqrt(1 + X * X)) - X * std::atan(X) - Y * std::atan(Y));
}

// Perpendicular rectangles sharing an edge of length l; source width w, other height h.
inline double perpendicularRectanglesFormFactor(double w, double h, double l) {
  const double W = w / l, H = h / l, W2 = W * W, H2 = H * H, S = std::sqrt(H2 + W2);
  const double logTerm = std::log((1 + W2) * (1 + H2) / (1 + W2 + H2) *
                                  std::pow(W2 * (1 + W2 + H2) / ((1 + W2) * (W2 + H2)), W2) *
                                  std::pow(H2 * (1 + W2 + H2) / ((1 + H2) * (W2 + H2)), H2));
  return 1 / (M_PI * W) * (W * std::atan(1 / W) + H * std::atan(1 / H) - S * std::atan(1 / S) + 0.25 * logTerm);
}

// Monte Carlo standard deviation of a form factor F estimated from n samples.
inline double formFactorSigma(double F, double n) { return std::sqrt(F * (1 - F) / n); }

inline double totalReflectedPlusEmitted(const Solution& solution) {
  double sum = 0;
  for (size_t p = 0; p < solution.patches.size(); ++p) sum += solution.patches[p].area * solution.radiosity[p][0];
  return sum;
}

// The white world's answer, B = 1 on every patch, within the noise of the lines crossing it
// (the iterations add a factor up to 1/(1 - rho) = 10), and area-weighted to 2e-3.
inline void expectRadiosityOneEverywhere(const Solution& solution, const SolverOptions& options) {
  const BoundingSphere sphere = boundingSphere(solution.patches);
  double weighted = 0, area = 0;
  for (size_t p = 0; p < solution.patches.size(); ++p) {
    const double a = solution.patches[p].area;
    const double n = expectedCrossings(double(options.lines), a, sphere);
    EXPECT_NEAR(solution.radiosity[p][0], 1.0, 6 / std::sqrt(n) / (1 - 0.9)) << "patch " << p;
    weighted += a * solution.radiosity[p][0];
    area += a;
  }
  EXPECT_NEAR(weighted / area, 1.0, 2e-3) << (options.unshot == UnshotMode::Deferred ? "deferred" : "immediate");
}

}  // namespace radiosity::testing
