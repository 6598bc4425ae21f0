// How to split a patch's unshot power among the lines leaving it: by the actual number of
// stored lines that cross it, or by the expected number N A / (2 pi R^2) (the paper's forecast).
// Measured on the six-patch unit cube, whose exact answer is known (ORACLES.md): RMS relative
// error of the six radiosities over independent seeds. Prints a Markdown table.
#include <cmath>
#include <cstdio>

#include "solver.h"

using namespace radiosity;

namespace {

Scene unitCube(double rho) {
  Scene scene;
  scene.source = "unit cube";
  scene.materials = {{"grey", {rho, rho, rho}, {0, 0, 0}}, {"emitter", {rho, rho, rho}, {1, 1, 1}}};
  const std::vector<std::pair<std::vector<Vec3>, int>> faces = {
      {{{0, 0, 0}, {0, 0, 1}, {1, 0, 1}, {1, 0, 0}}, 1}, {{{0, 1, 0}, {1, 1, 0}, {1, 1, 1}, {0, 1, 1}}, 0},
      {{{0, 0, 0}, {0, 1, 0}, {0, 1, 1}, {0, 0, 1}}, 0}, {{{1, 0, 0}, {1, 0, 1}, {1, 1, 1}, {1, 1, 0}}, 0},
      {{{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}}, 0}, {{{0, 0, 1}, {0, 1, 1}, {1, 1, 1}, {1, 0, 1}}, 0}};
  for (const auto& [corners, material] : faces) scene.polygons.push_back({corners, material, 0});
  return scene;
}

struct Oracle {
  double rho, floor, ceiling, side;
};

}  // namespace

int main() {
  const Oracle oracles[] = {{0.5, 1.090909, 0.181746, 0.181836},
                            {0.8, 1.551724, 0.689551, 0.689681},
                            {0.99, 17.36227, 16.52743, 16.52758}};
  constexpr int kSeeds = 10;
  constexpr std::int64_t kLines = 100000;
  std::printf("| rho | unshot | share by | RMS relative error | mean error of the floor | iterations |\n");
  std::printf("|---|---|---|---|---|---|\n");
  for (const Oracle& oracle : oracles)
    for (UnshotMode mode : {UnshotMode::Immediate, UnshotMode::Deferred})
      for (ShareBy rule : {ShareBy::ActualCrossings, ShareBy::ExpectedCrossings}) {
        double squares = 0, floorBias = 0, iterations = 0;
        for (int seed = 1; seed <= kSeeds; ++seed) {
          SolverOptions options;
          options.lines = kLines;
          options.patchArea = 10;
          options.seed = static_cast<std::uint64_t>(seed);
          options.unshot = mode;
          options.shareBy = rule;
          options.tolerance = 1e-5;
          const Solution solution = solve(unitCube(oracle.rho), options);
          for (int p = 0; p < 6; ++p) {
            const double exact = p == 0 ? oracle.floor : p == 1 ? oracle.ceiling : oracle.side;
            const double e = (solution.radiosity[p][0] - exact) / exact;
            squares += e * e;
          }
          floorBias += (solution.radiosity[0][0] - oracle.floor) / oracle.floor;
          iterations += double(solution.summary.iterations);
        }
        std::printf("| %g | %s | %s | %.2e | %+.2e | %.0f |\n", oracle.rho,
                    mode == UnshotMode::Deferred ? "deferred" : "immediate",
                    rule == ShareBy::ActualCrossings ? "actual" : "expected", std::sqrt(squares / (6 * kSeeds)),
                    floorBias / kSeeds, iterations / kSeeds);
      }
  return 0;
}
