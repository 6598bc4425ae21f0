// An n-body simulation: each step computes every body's acceleration from all bodies
// (a whole read of the positions, a partitioned write of the accelerations), then moves the
// bodies (a partitioned read-modify-write); the energy at the end is a reduce(+).
// The program spans three files: the state in cluster.h, main in main.cpp.
#include <cmath>

#include "cluster.h"

static Acceleration pull(const std::vector<Body>& bodies, int i) {
  Acceleration a{0, 0, 0};
  const Body& b = bodies[i];
  for (std::size_t j = 0; j < bodies.size(); ++j) {
    if (static_cast<int>(j) == i) continue;
    const double dx = bodies[j].x - b.x, dy = bodies[j].y - b.y, dz = bodies[j].z - b.z;
    const double distance2 = dx * dx + dy * dy + dz * dz + 1e-3;  // softened
    const double scale = bodies[j].mass / (distance2 * std::sqrt(distance2));
    a.ax += dx * scale;
    a.ay += dy * scale;
    a.az += dz * scale;
  }
  return a;
}

#pragma mssp program
void simulate(Cluster& s) {
  const int n = static_cast<int>(s.bodies.size());
  for (int step = 0; step < s.steps; ++step) {
#pragma mssp parallel_for accelerate chunk(16)
    for (int i = 0; i < n; ++i) {
      s.accelerations[i] = pull(s.bodies, i);
    }
#pragma mssp parallel_for move chunk(16)
    for (int i = 0; i < n; ++i) {
      Body& b = s.bodies[i];
      b.vx += s.accelerations[i].ax * s.dt;
      b.vy += s.accelerations[i].ay * s.dt;
      b.vz += s.accelerations[i].az * s.dt;
      b.x += b.vx * s.dt;
      b.y += b.vy * s.dt;
      b.z += b.vz * s.dt;
    }
  }
#pragma mssp parallel_for kinetic chunk(16) reduce(+: energy)
  for (int i = 0; i < n; ++i) {
    const Body& b = s.bodies[i];
    s.energy += 0.5 * b.mass * (b.vx * b.vx + b.vy * b.vy + b.vz * b.vz);
  }
}
