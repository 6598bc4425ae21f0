#include "process/idle_waiter.h"

#include <sched.h>
#include <sys/prctl.h>

#include <algorithm>
#include <thread>

#include "process/doorbells.h"

namespace mssp {
namespace {
// How long idleness is bridged before sleeping: spinning is free when every rank has its own
// core; yielding is not (a yielding rank still takes scheduler turns from busy slaves).
constexpr auto kSpinBudget = std::chrono::microseconds(200);
constexpr auto kYieldBudget = std::chrono::microseconds(30);
constexpr long kLongestSleepUs = 100;
// Every wake-up costs the busy ranks on the cores: in this 2-core VM a process waking every
// 100 us made two solvers beside it 15 to 20 % slower; one waking every 2 ms, hardly at all.
constexpr double kLongestQuietSleep = 2e-3;
}  // namespace

void IdleWaiter::tighten_timer_slack() { prctl(PR_SET_TIMERSLACK, 1UL, 0, 0, 0); }

void IdleWaiter::pause(bool may_wait_for_bell) {
  const double quiet = quiet_seconds_;
  quiet_seconds_ = 0;
  if (policy_ != IdlePolicy::Spin && quiet > 2 * kLongestSleepUs * 1e-6) {
    const auto duration = std::chrono::nanoseconds(static_cast<long>(std::min(quiet / 2, kLongestQuietSleep) * 1e9));
    if (!may_wait_for_bell || !Doorbells::available()) return std::this_thread::sleep_for(duration);
    if (Doorbells::wait(duration)) return;
    // else a message is on its way: look again soon, as below
  }
  const auto now = std::chrono::steady_clock::now();
  if (!idle_since_valid_) {
    idle_since_ = now;
    idle_since_valid_ = true;
  }
  if (policy_ == IdlePolicy::Spin && now - idle_since_ < kSpinBudget) return;
  if (policy_ == IdlePolicy::Yield && now - idle_since_ < kYieldBudget) {
    sched_yield();
    return;
  }
  // A ring ends the wait, so it can be long: it bounds only how late the caller's clocks
  // (silence, time-outs) are looked at.
  if (may_wait_for_bell && Doorbells::wait(std::chrono::nanoseconds(static_cast<long>(kLongestQuietSleep * 1e9))))
    return;
  std::this_thread::sleep_for(std::chrono::microseconds(sleep_us_));
  if (sleep_us_ < kLongestSleepUs) sleep_us_ *= 2;
}

}  // namespace mssp
