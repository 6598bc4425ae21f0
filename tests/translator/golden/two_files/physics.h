#pragma once

struct Particle {
  double position;
  double velocity;
  double mass;
};

// Moves one particle: it writes its argument (msspc sees that in the signature).
void advance(Particle& particle, double dt);

#pragma mssp pure
double kinetic_energy(const Particle& particle);
