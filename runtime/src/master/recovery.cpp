#include "master/recovery.h"

#include <signal.h>

#include <algorithm>
#include <cstdio>

#include "process/idle_waiter.h"
#include "process/process_world.h"
#include "wire/protocol.h"
#include "wire/wire_messages.h"

namespace mssp {

Recovery::Recovery(MasterSession& session, void* state)
    : session_(session), state_(state), possible_(launcher_keeps_survivors()) {
  call_started_ = session_.now();
  if (!possible_) return;
  for (const FieldInfo& field : session_.program.fields) {
    saved_.emplace_back();
    field.save(state_, saved_.back());
  }
}

void Recovery::run_starts() {
  run_started_ = session_.now();
  printed_at_run_start_ = emitted_bytes();
}

void Recovery::recover(const SlaveLost& lost) {
  if (!possible_) session_.fail(lost.what());
  std::vector<std::pair<int, std::string>> losing{{lost.slave, lost.what()}};
  while (!losing.empty()) {
    // From the highest index down, so that the indices of the others still to take out hold.
    std::sort(losing.begin(), losing.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
    for (const auto& [slave, why] : losing) take_out(slave, why);
    losing = await_resets();
  }
  for (SlaveProcess& slave : session_.slaves) slave.replies_awaited = 0;  // of the lost run
  for (std::size_t f = 0; f < saved_.size(); ++f) {
    Buffer saved(saved_[f].bytes());
    session_.program.fields[f].load(state_, saved);
  }
  const EmittedBytes printed = emitted_bytes();
  skip_emitted({printed.out - printed_at_run_start_.out, printed.err - printed_at_run_start_.err,
                printed.progress - printed_at_run_start_.progress});
  ++recoveries_;
}

void Recovery::take_out(int slave, const std::string& why) {
  const SlaveProcess lost = session_.slaves.at(slave);
  if (session_.slave_alive(lost)) {  // silent, not gone: it must not come back into the new run
    if (lost.host != session_.world.host)
      session_.fail(why + "; it is on another node, where the master cannot stop it");
    kill(lost.pid, SIGKILL);
  }
  if (session_.slaves.size() == 1) session_.fail(why + "; no slave is left to run the program on");
  session_.remove_slave(slave);
  std::fprintf(stderr, "mssp: %s; the program function runs again from its start on the %zu other slave%s\n",
               why.c_str(), session_.slaves.size(), session_.slaves.size() == 1 ? "" : "s");
  std::fflush(stderr);
  ++epoch_;
  for (const SlaveProcess& s : session_.slaves) {
    Buffer reset;
    put_message(reset, ResetOrder{epoch_, lost.rank});
    session_.channel.send(s.rank, kReset, std::move(reset));
  }
}

std::vector<std::pair<int, std::string>> Recovery::await_resets() {
  std::vector<bool> reset(session_.slaves.size(), false);
  // They are all waited for now, the idle ones too (a busy one beats its heart).
  for (SlaveProcess& slave : session_.slaves) slave.last_heard = session_.now();
  IdleWaiter waiter(session_.world.idle_policy);
  for (;;) {
    while (auto message = session_.channel.try_receive()) {
      if (session_.lost(message->source)) continue;
      waiter.progressed();
      try {
        const int slave = session_.slave_index(message->source);
        session_.slaves[slave].last_heard = session_.now();
        // Anything else was sent for the lost run.
        if (message->tag == kResetDone && get_message<ResetDone>(message->body).epoch == epoch_) reset[slave] = true;
      } catch (const ProtocolError& e) {
        session_.fail("bad message from rank " + std::to_string(message->source) + ": " + e.what());
      }
    }
    if (std::all_of(reset.begin(), reset.end(), [](bool done) { return done; })) return {};
    const double now = session_.now();
    session_.restart_silence_after_pause(now);
    std::vector<std::pair<int, std::string>> lost;
    for (std::size_t s = 0; s < session_.slaves.size(); ++s) {
      const SlaveProcess& slave = session_.slaves[s];
      const std::string who = "slave rank " + std::to_string(slave.rank) + " (pid " + std::to_string(slave.pid) +
                              " on " + slave.host + ")";
      if (!session_.slave_alive(slave)) {
        lost.emplace_back(static_cast<int>(s), who + " died while the slaves were reset");
      } else if (!reset[s] && now - slave.last_heard > session_.config.slave_timeout) {
        lost.emplace_back(static_cast<int>(s), who + " stopped answering for " +
                                                   std::to_string(now - slave.last_heard) + " s while the slaves were reset");
      }
    }
    if (!lost.empty()) return lost;
    session_.channel.progress();
    session_.channel.idle(waiter);
  }
}

void Recovery::account(Stats& stats) const {
  const double call_seconds = session_.now() - call_started_;
  stats.recoveries = recoveries_;
  stats.recovery_seconds = recoveries_ == 0 ? 0 : run_started_ - call_started_;
  Stats& totals = session_.totals;
  totals.recoveries += stats.recoveries;
  totals.recovery_seconds += stats.recovery_seconds;
  totals.wall_seconds += call_seconds - stats.wall_seconds;
  stats.wall_seconds = call_seconds;
}

}  // namespace mssp
