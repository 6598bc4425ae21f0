// A program of two files: the blocks call functions defined in physics.cpp (compiled into
// master and slave), one judged by its signature, one marked pure.
#include <cstdio>
#include <vector>

#include "physics.h"

#pragma mssp state
struct Bodies {
  std::vector<Particle> particles;
  double energy = 0;
};

#pragma mssp program
void simulate(Bodies& s) {
  const double dt = 0.01;
  for (int step = 0; step < 3; ++step) {
#pragma mssp parallel_for move chunk(2)
    for (int i = 0; i < static_cast<int>(s.particles.size()); ++i) {
      advance(s.particles[i], dt);
    }
#pragma mssp parallel_for measure reduce(+: energy)
    for (int i = 0; i < static_cast<int>(s.particles.size()); ++i) {
      s.energy += kinetic_energy(s.particles[i]);
    }
  }
}

int main() {
  Bodies s;
  s.particles.assign(5, Particle{0.0, 1.0, 2.0});
  simulate(s);
  std::printf("%.6f\n", s.energy);
}
