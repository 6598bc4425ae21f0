// How a rank waits for its next message without stealing a core from the others.
// Open MPI's blocking calls spin; instead the caller tests (MPI_Iprobe) and calls pause()
// between tests. With spinning allowed (ranks do not outnumber cores) pause() returns at
// once for a short while, keeping latency at the transport's; after that, and always when
// spinning is not allowed, it sleeps, from 1 us up to 100 us.
#pragma once

#include <chrono>

namespace mssp {

class IdleWaiter {
 public:
  explicit IdleWaiter(bool may_spin) : may_spin_(may_spin) {}
  void pause();
  void progressed() { idle_since_valid_ = false; sleep_us_ = 1; }

  // Shortens the kernel's timer slack, so a 1 us sleep is not 50 us (done once per process).
  static void tighten_timer_slack();

 private:
  bool may_spin_;
  bool idle_since_valid_ = false;
  std::chrono::steady_clock::time_point idle_since_;
  long sleep_us_ = 1;
};

}  // namespace mssp
