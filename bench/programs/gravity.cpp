// Direct-summation gravity (O(n^2) forces) for a cold disc of BODIES stars around a heavy
// centre, integrated with kick-drift-kick leapfrog for STEPS steps. Positions and velocities are
// kept as separate arrays. The total energy at the start and at the end is
// summed as reduce(+) fields, and the drift between them is the usual accuracy check.
//   gravity [BODIES] [STEPS]
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <vector>

struct Vec3 {
  double x, y, z;
};

#pragma mssp state
struct Galaxy {
  std::vector<double> x, y, z;
  std::vector<double> vx, vy, vz;
  std::vector<Vec3> acc;
  std::vector<double> mass;
  double dt = 1e-3;
  double eps2 = 1e-4;   // softening length squared
  int steps = 0;
  double energy_start = 0;
  double energy_end = 0;
};

// Acceleration of body i from every other body.
static Vec3 pull(const Galaxy& s, int i) {
  const int n = static_cast<int>(s.x.size());
  double gx = 0, gy = 0, gz = 0;
  for (int j = 0; j < n; ++j) {
    const double dx = s.x[j] - s.x[i], dy = s.y[j] - s.y[i], dz = s.z[j] - s.z[i];
    const double r2 = dx * dx + dy * dy + dz * dz + s.eps2;
    const double w = s.mass[j] / (r2 * std::sqrt(r2));
    gx += w * dx;
    gy += w * dy;
    gz += w * dz;
  }
  return {gx, gy, gz};
}

// Kinetic energy of body i plus its share of the potential energy (pairs j > i).
static double energy_of(const Galaxy& s, int i) {
  const int n = static_cast<int>(s.x.size());
  double e = 0.5 * s.mass[i] * (s.vx[i] * s.vx[i] + s.vy[i] * s.vy[i] + s.vz[i] * s.vz[i]);
  for (int j = i + 1; j < n; ++j) {
    const double dx = s.x[j] - s.x[i], dy = s.y[j] - s.y[i], dz = s.z[j] - s.z[i];
    e -= s.mass[i] * s.mass[j] / std::sqrt(dx * dx + dy * dy + dz * dz + s.eps2);
  }
  return e;
}

#pragma mssp program
void integrate(Galaxy& s) {
  const int n = static_cast<int>(s.x.size());
#pragma mssp parallel_for initial_energy reduce(+: energy_start)
  for (int i = 0; i < n; ++i) s.energy_start += energy_of(s, i);
#pragma mssp parallel_for initial_forces
  for (int i = 0; i < n; ++i) s.acc[i] = pull(s, i);
  for (int step = 0; step < s.steps; ++step) {
#pragma mssp parallel_for kick_drift chunk(512)
    for (int i = 0; i < n; ++i) {
      s.vx[i] += 0.5 * s.dt * s.acc[i].x;
      s.vy[i] += 0.5 * s.dt * s.acc[i].y;
      s.vz[i] += 0.5 * s.dt * s.acc[i].z;
      s.x[i] += s.dt * s.vx[i];
      s.y[i] += s.dt * s.vy[i];
      s.z[i] += s.dt * s.vz[i];
    }
#pragma mssp parallel_for forces
    for (int i = 0; i < n; ++i) s.acc[i] = pull(s, i);
#pragma mssp parallel_for kick chunk(512)
    for (int i = 0; i < n; ++i) {
      s.vx[i] += 0.5 * s.dt * s.acc[i].x;
      s.vy[i] += 0.5 * s.dt * s.acc[i].y;
      s.vz[i] += 0.5 * s.dt * s.acc[i].z;
    }
  }
#pragma mssp parallel_for final_energy reduce(+: energy_end)
  for (int i = 0; i < n; ++i) s.energy_end += energy_of(s, i);
}

int main(int argc, char** argv) {
  const int n = argc > 1 ? std::atoi(argv[1]) : 3000;
  Galaxy s;
  s.steps = argc > 2 ? std::atoi(argv[2]) : 70;
  if (n < 2 || s.steps < 0) {
    std::fprintf(stderr, "gravity: need BODIES >= 2 and STEPS >= 0\n");
    return 2;
  }
  // Body 0 is the centre; the others on a golden-angle spiral in a thin disc, on circular orbits.
  const double central = 1.0, star = 1e-3 / n;
  for (int i = 0; i < n; ++i) {
    const double radius = i == 0 ? 0.0 : 0.2 + 0.8 * std::sqrt(static_cast<double>(i) / n);
    const double angle = 2.399963229728653 * i;
    const double speed = i == 0 ? 0.0 : std::sqrt(central / radius);
    s.x.push_back(radius * std::cos(angle));
    s.y.push_back(radius * std::sin(angle));
    s.z.push_back(0.01 * std::sin(7.0 * angle));
    s.vx.push_back(-speed * std::sin(angle));
    s.vy.push_back(speed * std::cos(angle));
    s.vz.push_back(0.0);
    s.mass.push_back(i == 0 ? central : star);
  }
  s.acc.assign(n, Vec3{0, 0, 0});

  const auto started = std::chrono::steady_clock::now();
  integrate(s);
  const std::chrono::duration<double> elapsed = std::chrono::steady_clock::now() - started;

  double cx = 0, cy = 0, cz = 0, total = 0;
  for (int i = 0; i < n; ++i) {
    cx += s.mass[i] * s.x[i];
    cy += s.mass[i] * s.y[i];
    cz += s.mass[i] * s.z[i];
    total += s.mass[i];
  }
  std::printf("bodies %d steps %d\n", n, s.steps);
  std::printf("centre of mass %.17g %.17g %.17g\n", cx / total, cy / total, cz / total);
  std::printf("body 1 %.17g %.17g %.17g\n", s.x[1], s.y[1], s.z[1]);
  std::printf("body %d %.17g %.17g %.17g\n", n - 1, s.x[n - 1], s.y[n - 1], s.z[n - 1]);
  std::printf("reduced energy_start %a\n", s.energy_start);
  std::printf("reduced energy_end %a\n", s.energy_end);
  std::printf("time_seconds: %.3f\n", elapsed.count());
  return 0;
}
