// How a rank waits for its next message without stealing a core from the others.
// Open MPI's blocking calls spin; instead the caller tests (MPI_Iprobe) and calls pause()
// between tests. For a short while after it becomes idle pause() keeps latency low: Spin
// returns at once (ranks do not outnumber cores), Yield gives the core to any runnable
// process (sched_yield); after that, and always for Sleep, it sleeps: until its doorbell
// rings (process/doorbells.h) when it has them and may, else from 1 us up to 100 us.
#pragma once

#include <chrono>

namespace mssp {

enum class IdlePolicy { Spin, Yield, Sleep };

class IdleWaiter {
 public:
  explicit IdleWaiter(IdlePolicy policy) : policy_(policy) {}
  // `may_wait_for_bell`: nothing but a message can end the wait (no send of this process
  // still needs it to call MPI, as a large one over shared memory does).
  void pause(bool may_wait_for_bell = false);
  void progressed() { idle_since_valid_ = false; sleep_us_ = 1; }
  // The caller expects no message for this long: when ranks outnumber cores, the next pause
  // sleeps half of it (at most kLongestQuietSleep) instead of polling.
  void expect_quiet(double seconds) { quiet_seconds_ = seconds; }

  // Shortens the kernel's timer slack, so a 1 us sleep is not 50 us (done once per process).
  static void tighten_timer_slack();

 private:
  IdlePolicy policy_;
  bool idle_since_valid_ = false;
  std::chrono::steady_clock::time_point idle_since_;
  long sleep_us_ = 1;
  double quiet_seconds_ = 0;
};

}  // namespace mssp
