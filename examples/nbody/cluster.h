// The n-body example's state, shared by the annotated program (nbody.cpp) and main.cpp.
#pragma once

#include <vector>

struct Body {
  double x, y, z;
  double vx, vy, vz;
  double mass;
};

struct Acceleration {
  double ax, ay, az;
};

#pragma mssp state
struct Cluster {
  std::vector<Body> bodies;
  std::vector<Acceleration> accelerations;
  int steps = 0;
  double dt = 0.01;
  double energy = 0;
};

// The annotated program function (nbody.cpp).
void simulate(Cluster& s);
