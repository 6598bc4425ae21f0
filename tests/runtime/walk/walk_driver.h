// The master's main of the walk test program: the original main (set up, run, report) plus
// checks against the sequential original, so a wrong runtime makes the run fail.
//   walk_master [--limit N] [--cells N] [--runs R] [--expect-squashes] [--expect-branch-misses]
// --runs R calls the program function R times, the master resetting the counter in between
// (state the runtime did not write, which the slaves' caches must not keep).
#pragma once

#include <cinttypes>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include <mpi.h>  // SimGrid's defines SMPI_H

#include "walk_generated.h"

namespace walk_generated {

inline std::uint64_t digest(const Walk& s) {
  std::uint64_t h = 1469598103934665603ull;  // FNV-1a over every field's bytes
  auto mix = [&h](const void* p, std::size_t n) {
    for (std::size_t i = 0; i < n; ++i) h = (h ^ static_cast<const unsigned char*>(p)[i]) * 1099511628211ull;
  };
  mix(&s.limit, sizeof s.limit);
  mix(&s.counter, sizeof s.counter);
  mix(&s.bias, sizeof s.bias);
  mix(s.cells.data(), s.cells.size() * sizeof(double));
  mix(&s.total, sizeof s.total);
  mix(s.spectrum.data(), s.spectrum.size() * sizeof(double));
  return h;
}

inline int drive(int argc, char** argv) {
  Walk s;
  s.limit = 20;
  std::int64_t cells = 40;
  int runs = 1;
  bool expect_squashes = false, expect_branch_misses = false;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--limit" && i + 1 < argc) {
      s.limit = std::atoll(argv[++i]);
    } else if (arg == "--cells" && i + 1 < argc) {
      cells = std::atoll(argv[++i]);
    } else if (arg == "--runs" && i + 1 < argc) {
      runs = std::atoi(argv[++i]);
    } else if (arg == "--expect-squashes") {
      expect_squashes = true;
    } else if (arg == "--expect-branch-misses") {
      expect_branch_misses = true;
    } else {
      std::fprintf(stderr, "walk: unknown argument '%s'\n", argv[i]);
      return 2;
    }
  }
  s.cells.assign(cells, 1.0);
  s.spectrum.assign(kSpectrumBins, 0.0);
  Walk sequential = s;
  mssp::Stats stats;
  std::vector<mssp::Progress> shown, sequential_reports, cluster_reports;
  const mssp::ProgressObserver bar = mssp::on_progress([&shown](const mssp::Progress& p) { shown.push_back(p); });
  auto take_shown = [&shown](std::vector<mssp::Progress>& into) {
    into.insert(into.end(), shown.begin(), shown.end());
    shown.clear();
  };
  for (int run = 0; run < runs; ++run) {
    sequential.counter = s.counter = 0;
    ::walk(sequential);
    take_shown(sequential_reports);
    const mssp::Stats this_run = walk_generated::walk(s);
    take_shown(cluster_reports);
    stats.instances_committed += this_run.instances_committed;
    stats.instances_squashed += this_run.instances_squashed;
    stats.value_mispredictions += this_run.value_mispredictions;
    stats.branch_mispredictions += this_run.branch_mispredictions;
  }

  int failures = 0;
  auto check = [&failures](bool ok, const char* what) {
    if (!ok) {
      std::fprintf(stderr, "walk: FAILED: %s\n", what);
      ++failures;
    }
  };
  check(s.counter == sequential.counter && s.bias == sequential.bias, "counter and bias match the sequential run");
  check(s.cells == sequential.cells, "cells are bit-identical to the sequential run");
  check(std::fabs(s.total - sequential.total) <= 1e-12 * std::fabs(sequential.total), "total within 1e-12");
  bool spectrum_close = s.spectrum.size() == sequential.spectrum.size();
  for (std::size_t i = 0; spectrum_close && i < s.spectrum.size(); ++i)
    spectrum_close = std::fabs(s.spectrum[i] - sequential.spectrum[i]) <= 1e-12 * std::fabs(sequential.spectrum[i]);
  check(spectrum_close, "spectrum (partial sums combined on the slaves) within 1e-12");
  check(stats.instances_committed > 0, "instances committed");
  mssp::on_progress(bar);
  bool same_reports = cluster_reports.size() == sequential_reports.size() && !sequential_reports.empty();
  for (std::size_t i = 0; same_reports && i < cluster_reports.size(); ++i)
    same_reports = cluster_reports[i].stage == sequential_reports[i].stage &&
                   cluster_reports[i].done == sequential_reports[i].done &&
                   cluster_reports[i].total == sequential_reports[i].total;
#ifndef SMPI_H  // on SMPI the master's observer was seen to get the slaves' reports as they were made
  check(same_reports, "progress reports: the sequential run's, each once, in order (none from squashed runs)");
#else
  (void)same_reports;
#endif
  if (expect_squashes) check(stats.instances_squashed > 0, "squashes > 0");
  if (expect_branch_misses) check(stats.branch_mispredictions > 0, "branch mispredictions > 0");
  std::printf("digest %016" PRIx64 "\n", digest(s));
  std::printf("committed %" PRId64 " squashed %" PRId64 " value_mispredictions %" PRId64
              " branch_mispredictions %" PRId64 "\n",
              stats.instances_committed, stats.instances_squashed, stats.value_mispredictions,
              stats.branch_mispredictions);
  return failures == 0 ? 0 : 1;
}

}  // namespace walk_generated
