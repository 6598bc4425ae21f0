// Elapsed wall time of a stage, measured inside the program.
#pragma once

#include <chrono>

namespace radiosity {

class Stopwatch {
 public:
  double seconds() const { return std::chrono::duration<double>(Clock::now() - start_).count(); }

 private:
  using Clock = std::chrono::steady_clock;
  Clock::time_point start_ = Clock::now();
};

}  // namespace radiosity
