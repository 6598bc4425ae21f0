// The n-body example's main: set up a cluster of bodies, simulate, print.
//   nbody [BODIES] [STEPS]
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "cluster.h"

int main(int argc, char** argv) {
  const int bodies = argc > 1 ? std::atoi(argv[1]) : 128;
  const int steps = argc > 2 ? std::atoi(argv[2]) : 10;
  if (bodies < 2 || steps < 0) {
    std::fprintf(stderr, "nbody: need at least 2 bodies and 0 or more steps\n");
    return 2;
  }
  Cluster cluster;
  cluster.steps = steps;
  // Bodies on a deterministic spiral, with small tangential velocities.
  for (int i = 0; i < bodies; ++i) {
    const double angle = 0.1 * i, radius = 1.0 + 0.05 * i;
    cluster.bodies.push_back({radius * std::cos(angle), radius * std::sin(angle), 0.01 * (i % 7),
                              -0.1 * std::sin(angle), 0.1 * std::cos(angle), 0.0, 1.0 / bodies});
  }
  cluster.accelerations.resize(bodies);
  simulate(cluster);
  const Body& first = cluster.bodies.front();
  const Body& last = cluster.bodies.back();
  std::printf("first %.17g %.17g %.17g\n", first.x, first.y, first.z);
  std::printf("last %.17g %.17g %.17g\n", last.x, last.y, last.z);
  std::printf("reduced kinetic_energy %a\n", cluster.energy);  // a reduce(+): same bits for any K
  return 0;
}
