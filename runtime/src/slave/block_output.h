// What a block prints on a slave, caught so that the master prints it at commit, in program
// order, and a squashed run's output is never seen: the cluster run prints exactly what the
// sequential program prints (a progress line from a block came out twice, out of order, or
// for an iteration the sequential program never ran, speculated past the loop's exit).
//
// Between begin() and take(), file descriptors 1 and 2 of the process point at two anonymous
// files, made once per process (a few system calls a run, not a file each); take() points
// them back and returns what was written. C stdio and C++ streams are flushed at both ends,
// so printf, std::cout and write(1, ...) are all caught. The progress reports of the run
// (mssp/progress.h) are kept with them, for the master's progress observer.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "mssp/progress.h"

namespace mssp {

struct CapturedOutput {
  std::string out, err;
  std::vector<Progress> progress;
};

class BlockOutput {
 public:
  BlockOutput();
  ~BlockOutput();
  BlockOutput(const BlockOutput&) = delete;
  BlockOutput& operator=(const BlockOutput&) = delete;

  void begin();
  CapturedOutput take();
  // Points stdout and stderr back without reading them (the block threw).
  void abandon();

 private:
  struct Stream {
    int fd = -1;       // 1 or 2
    int saved = -1;    // the original, dup()ed
    int capture = -1;  // the anonymous file it points at during a run
  };
  void restore();
  static std::string read_all(int fd);

  Stream streams_[2];
  bool capturing_ = false;
  std::vector<Progress> reports_;     // the current run's progress reports
  ProgressObserver outside_observer_;  // the process's own, while a run's reports are kept
};

// Writes what a run printed to this process's stdout and stderr and hands its progress
// reports to this process's observer (the master, at commit).
void emit(const CapturedOutput& output);

// The bytes (and progress reports) emit() was given for each stream since the process started,
// and more for it to leave out before it writes again: the program function run again after a
// lost slave (master/recovery.h) prints and reports from its start, and what it printed before
// the loss is out already (what the lost run gave, plus what was still to be left out when it
// was lost).
struct EmittedBytes {
  std::size_t out = 0, err = 0, progress = 0;
};
EmittedBytes emitted_bytes();
void skip_emitted(EmittedBytes bytes);

}  // namespace mssp
