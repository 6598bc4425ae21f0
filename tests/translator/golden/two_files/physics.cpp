#include "physics.h"

void advance(Particle& particle, double dt) { particle.position += particle.velocity * dt; }

double kinetic_energy(const Particle& particle) {
  return 0.5 * particle.mass * particle.velocity * particle.velocity;
}
