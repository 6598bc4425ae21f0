// Progress of a long stage, reported from inside a block and shown by the process that runs
// the program. A block must not draw on the terminal itself: on the cluster it runs on a
// slave, maybe twice (after a squash) or for an iteration the program never reaches
// (speculation), with its stdout and stderr caught until it commits. A report goes through
// here instead:
//
//   #include <mssp/progress.h>
//   #pragma mssp parallel_for cast chunk(1)
//   for (std::int64_t b = 0; b < s.bundles; ++b) {
//     ...
//     mssp::report_progress("casting lines", b + 1, s.bundles);
//   }
//
// The sequential program shows each report at once. On the cluster a slave keeps the reports
// of a run with what the run printed, and the master shows them when the run commits: once,
// in program order, never for a squashed run. What showing is, the observer decides; the
// default draws a bar on stderr when stderr is a terminal, and nothing otherwise.
//
// This is the library mssp::progress, which needs no MPI: a sequential build links it alone.
#pragma once

#include <cstdint>
#include <functional>
#include <string>

namespace mssp {

struct Progress {
  std::string stage;  // what is under way, e.g. "casting lines"
  std::int64_t done = 0, total = 0;  // steps finished, of total
};

// `done` of `total` steps of `stage` are finished.
void report_progress(const std::string& stage, std::int64_t done, std::int64_t total);

// Receives every report shown by this process, in program order.
using ProgressObserver = std::function<void(const Progress&)>;

// Replaces the observer (an empty one drops the reports) and returns the one it replaced. Set
// it in main before the program runs: on the cluster the master's observer sees every report.
ProgressObserver on_progress(ProgressObserver observer);

// The default observer: a bar on stderr ("casting lines  [#####     ]  50%"), redrawn when it
// grows and ended with a newline at done == total, when stderr is a terminal and total is 8 or
// more; nothing otherwise.
void draw_progress_bar(const Progress& progress);

}  // namespace mssp
