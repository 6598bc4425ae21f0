// bench_block_cost: what one block instance costs the runtime.
//   mpirun -np K+1 bench_block_cost --chain N          N dependent empty instances
//   ... --chain N --predicted 1 [--work-us U]          the chain with speculate(token: stride)
//   mpirun -np K+1 bench_block_cost --count N --work-us U --geometry D
//                                          N independent instances of U us of computation
//                                          that each read a field of D doubles
//   --work-iterations I instead of --work-us: the same computation in every run
// Prints one JSON line with the measured figures (master_cpu_fraction: the master's CPU time
// over the wall time, what its waiting takes from the slaves).
#include <sys/resource.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "block_cost_program.h"

namespace {

// burn() iterations that take `us` microseconds on this core.
std::int64_t calibrate(double us) {
  if (us <= 0) return 0;
  std::int64_t iterations = 1 << 16;
  for (;;) {
    const auto start = std::chrono::steady_clock::now();
    block_cost::burn(iterations);
    const double took = std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - start).count();
    if (took > 20000) return static_cast<std::int64_t>(iterations * us / took);
    iterations *= 2;
  }
}

}  // namespace

int main(int argc, char** argv) {
  mssp::start_combined(argc, argv, block_cost::program());
  std::int64_t chain = 0, count = 0, geometry = 0, work_iterations = -1, predicted = 0;
  double work_us = 0;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string arg = argv[i];
    if (arg == "--chain") chain = std::atoll(argv[i + 1]);
    else if (arg == "--count") count = std::atoll(argv[i + 1]);
    else if (arg == "--work-us") work_us = std::atof(argv[i + 1]);
    else if (arg == "--geometry") geometry = std::atoll(argv[i + 1]);
    else if (arg == "--work-iterations") work_iterations = std::atoll(argv[i + 1]);
    else if (arg == "--predicted") predicted = std::atoll(argv[i + 1]);
    else {
      std::fprintf(stderr, "bench_block_cost: unknown argument '%s'\n", argv[i]);
      return 2;
    }
  }
  block_cost::Bench s;
  s.work = work_iterations >= 0 ? work_iterations : calibrate(work_us);
  s.token = chain;
  s.predicted = predicted != 0;
  s.geometry.assign(geometry, 1.0);
  s.out.assign(count, 0.0);
  rusage before, after;
  getrusage(RUSAGE_SELF, &before);
  const mssp::Stats stats = mssp::run_program<block_cost::Bench, block_cost::Frame>(s, &block_cost::step);
  getrusage(RUSAGE_SELF, &after);
  auto cpu = [](const rusage& r) {
    return r.ru_utime.tv_sec + r.ru_stime.tv_sec + 1e-6 * (r.ru_utime.tv_usec + r.ru_stime.tv_usec);
  };
  if (s.token != 2 * chain) {
    std::fprintf(stderr, "bench_block_cost: chain ended at %lld, expected %lld\n", (long long)s.token,
                 (long long)(2 * chain));
    return 1;
  }
  const double instances = static_cast<double>(stats.instances_committed);
  std::printf(
      "{\"chain\": %lld, \"count\": %lld, \"work_iterations\": %lld, \"geometry\": %lld, \"seconds\": %.6f, "
      "\"us_per_instance\": %.3f, \"bytes_sent_per_instance\": %.1f, \"master_cpu_fraction\": %.3f, "
      "\"squashed\": %lld}\n",
      (long long)chain, (long long)count, (long long)s.work, (long long)geometry, stats.wall_seconds,
      1e6 * stats.wall_seconds / instances, stats.bytes_sent / instances,
      (cpu(after) - cpu(before)) / stats.wall_seconds, (long long)stats.instances_squashed);
  return 0;
}
