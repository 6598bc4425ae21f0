#include "idle_waiter.h"

#include <sched.h>
#include <sys/prctl.h>
#include <time.h>

namespace mssp {
namespace {
// How long idleness is bridged before sleeping: spinning is free when every rank has its own
// core; yielding is not (a yielding rank still takes scheduler turns from busy slaves).
constexpr auto kSpinBudget = std::chrono::microseconds(200);
constexpr auto kYieldBudget = std::chrono::microseconds(30);
constexpr long kLongestSleepUs = 100;
}  // namespace

void IdleWaiter::tighten_timer_slack() { prctl(PR_SET_TIMERSLACK, 1UL, 0, 0, 0); }

void IdleWaiter::pause() {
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
  const timespec duration{0, sleep_us_ * 1000};
  nanosleep(&duration, nullptr);
  if (sleep_us_ < kLongestSleepUs) sleep_us_ *= 2;
}

}  // namespace mssp
