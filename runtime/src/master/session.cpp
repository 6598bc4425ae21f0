#include "master/session.h"

#include <mpi.h>
#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstdlib>

#include "process/doorbells.h"
#include "process/idle_waiter.h"
#include "process/startup_watch.h"
#include "report/output_file.h"
#include "report/stats_file.h"
#include "wire/simulated_mpi.h"
#include "wire/wire_messages.h"

namespace mssp {
namespace {
std::unique_ptr<MasterSession> session;
constexpr double kHandshakeSeconds = 60;
}  // namespace

MasterSession::MasterSession(const Program& p, Config c, const ProcessWorld& w)
    : program(p), config(std::move(c)), world(w), clock_origin_(MPI_Wtime()) {}

MasterSession* MasterSession::current() { return session.get(); }

void MasterSession::start(const Program& program, const ProcessWorld& world,
                          const std::vector<std::string>& arguments) {
  session = std::make_unique<MasterSession>(program, Config::from_environment(), world);
  session->check_output_paths(arguments);
  session->handshake();
  // The program's main has returned and its outputs are written: a statistics or trace file
  // that cannot be written now only changes the exit status, after stdout is flushed.
  std::atexit([] {
    if (!session || session->shutdown()) return;
    std::fflush(nullptr);
    std::_Exit(kOutputFailureStatus);
  });
}

double MasterSession::now() const { return mpi_clock_seconds() - clock_origin_; }
double MasterSession::now_with_computation() const { return MPI_Wtime() - clock_origin_; }

bool MasterSession::restart_silence_after_pause(double now) {
  const bool paused = now - last_silence_check_ > kPausedSeconds;
  last_silence_check_ = now;
  if (paused)
    for (SlaveProcess& slave : slaves) slave.last_heard = std::max(slave.last_heard, now);
  return paused;
}

void MasterSession::await_reply(int slave) {
  SlaveProcess& s = slaves[slave];
  if (s.replies_awaited++ == 0) s.last_heard = std::max(s.last_heard, now());
}

void MasterSession::fail(const std::string& message, int status) {
  std::fprintf(stderr, "mssp: %s\n", message.c_str());
  std::fflush(stderr);
  if (launcher_keeps_survivors()) make_launcher_fail();
  MPI_Abort(MPI_COMM_WORLD, status);
  std::_Exit(status);
}

void MasterSession::check_output_paths(const std::vector<std::string>& arguments) {
  const std::pair<const char*, const std::string&> outputs[] = {{"MSSP_STATS", config.stats_path},
                                                                {"MSSP_TRACE", config.trace_path}};
  for (const auto& [variable, path] : outputs) {
    if (path.empty()) continue;
    const std::string why = why_not_replaceable(path);
    if (!why.empty()) fail(std::string(variable) + "='" + path + "': cannot write it: " + why, kRefusedStatus);
  }
  if (!config.stats_path.empty() && !config.trace_path.empty() &&
      resolved_path(config.stats_path) == resolved_path(config.trace_path))
    fail("MSSP_STATS and MSSP_TRACE name the same file '" + config.trace_path + "'", kRefusedStatus);
  // The runtime cannot know the program's files, but a path on its command line (a word, or
  // what follows '=' in --option=path) is one: MSSP_STATS=run.json beside --out-json run.json
  // replaced the program's summary with the statistics, with exit status 0.
  for (const auto& [variable, path] : outputs) {
    if (path.empty()) continue;
    const std::string target = resolved_path(path);
    for (const std::string& argument : arguments) {
      const std::size_t equals = argument.find('=');
      for (const std::string& named : {argument, equals == std::string::npos ? "" : argument.substr(equals + 1)})
        if (!named.empty() && named.back() != '/' && resolved_path(named) == target)
          fail(std::string(variable) + "='" + path + "' is a file the program's command line names too ('" +
                   argument + "'): name another", kRefusedStatus);
    }
  }
}

int MasterSession::slave_index(int rank) const {
  if (rank < 0 || rank >= static_cast<int>(rank_index_.size()) || rank_index_[rank] == kLostRank)
    throw ProtocolError("message from rank " + std::to_string(rank) + ", which is not a slave");
  return rank_index_[rank];
}

void MasterSession::remove_slave(int slave) {
  const int rank = slaves.at(slave).rank;
  slaves.erase(slaves.begin() + slave);
  rank_index_[rank] = kLostRank;
  for (std::size_t i = 0; i < slaves.size(); ++i) rank_index_[slaves[i].rank] = static_cast<int>(i);
  channel.abandon_sends_to(rank);
  channel.abandon_receives_from(rank);
  note_lost_rank();
}

bool MasterSession::slave_alive(const SlaveProcess& slave) const {
  if (slave.host != world.host) return true;  // another node: only silence tells
  return kill(slave.pid, 0) == 0 || errno != ESRCH;
}

void MasterSession::handshake() {
  const int expected = world.size - 1;
  slaves.resize(expected, SlaveProcess{0, 0, "", 0, 0});
  rank_index_.assign(world.size, kLostRank);
  for (int i = 0; i < expected; ++i) {
    slaves[i].rank = i + 1;
    rank_index_[i + 1] = i;
  }
  const std::uint64_t mine = fingerprint(program);
  IdleWaiter waiter(IdlePolicy::Sleep);
  int greeted = 0;
  // Only the time the master ran counts: a jump of its clock is the job (or the master)
  // stopped, and a job suspended for minutes while it starts is no broken launch.
  double waited = 0, checked = now();
  while (greeted < expected) {
    auto message = channel.try_receive();
    if (!message) {
      const double at = now();
      waited += std::min(at - checked, kPausedSeconds);
      checked = at;
      if (waited > kHandshakeSeconds)
        fail("only " + std::to_string(greeted) + " of " + std::to_string(expected) +
             " slaves said hello within " + std::to_string(int(kHandshakeSeconds)) + " s");
      channel.idle(waiter);
      continue;
    }
    try {
      if (message->tag == kFailure)  // a setting the slave refused, instead of its hello (launch.cpp)
        fail("slave rank " + std::to_string(message->source) + ": " +
                 get_message<FailureMessage>(message->body).what, kRefusedStatus);
      if (message->tag != kHello)
        throw ProtocolError("expected a hello, got message tag " + std::to_string(message->tag));
      SlaveProcess& slave = slaves.at(slave_index(message->source));
      const auto hello = get_message<HelloMessage>(message->body);
      slave.pid = hello.pid;
      const auto theirs = hello.fingerprint;
      slave.host = hello.host;
      slave.last_heard = now();
      if (theirs != mine)
        fail("slave rank " + std::to_string(slave.rank) + " runs other program tables than the master ('" +
             program.name + "'): build master and slave from the same translation");
      ++greeted;
    } catch (const ProtocolError& e) {
      fail("during the handshake, rank " + std::to_string(message->source) + ": " + e.what());
    }
  }
  Doorbells::forget_name();  // every slave opened it before its hello
  startup_over();  // every slave is known by its pid from here on
  for (const SlaveProcess& s : slaves) trace.note_slave(s.rank);
  for (const SlaveProcess& s : slaves) {
    Buffer welcome;
    put_message(welcome, WelcomeMessage{static_cast<std::int32_t>(getpid()), world.host});
    channel.send(s.rank, kWelcome, std::move(welcome));
  }
}

bool MasterSession::shutdown() {
  if (shut_down_) return true;
  shut_down_ = true;
  // A slave lost after the last run of the program function (nobody judged it then) would
  // hang MPI_Finalize as one lost during it does: no rank finalizes (note_lost_rank).
  for (const SlaveProcess& s : slaves)
    if (!slave_alive(s)) note_lost_rank();
  for (const SlaveProcess& s : slaves) {
    Buffer shutdown;
    put_message(shutdown, ShutdownMessage{static_cast<std::uint8_t>(lost_any_rank() ? 1 : 0)});
    channel.send(s.rank, kShutdown, std::move(shutdown));
  }
  channel.flush();
  bool written = true;
  auto write = [&written](const std::string& path, const char* what, auto text) {
    if (path.empty()) return;
    try {
      replace_file(path, text(), what);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "mssp: %s\n", e.what());
      written = false;
    }
  };
  write(config.stats_path, "the statistics (MSSP_STATS)",
        [this] { return stats_json(totals, static_cast<int>(slaves.size()), config.speculation); });
  write(config.trace_path, "the trace (MSSP_TRACE)", [this] { return trace.json(); });
  finalize_process_world();
  return written;
}

}  // namespace mssp
