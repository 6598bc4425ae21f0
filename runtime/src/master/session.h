// The master process's lasting state between runs of the program function: the slaves (rank,
// pid, host, last message), the channel, the trace and the totals; and how the master fails.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "process/config.h"
#include "wire/mpi_channel.h"
#include "mssp/master.h"
#include "mssp/program.h"
#include "process/process_world.h"
#include "report/trace_recorder.h"

namespace mssp {

struct SlaveProcess {
  int rank;
  int pid;
  std::string host;
  double last_heard;  // session clock
  int replies_awaited = 0;  // Fetched, Given and Forwarded messages the master waits for from it
};

class MasterSession {
 public:
  MasterSession(const Program& program, Config config, const ProcessWorld& world);

  // Waits for every slave's hello and checks that it runs the same program tables.
  void handshake();
  // Refuses (fail, status 2) an MSSP_STATS or MSSP_TRACE path that could not be written at
  // the end, before any work: see why_not_replaceable in report/output_file.h; or that names a
  // file the program's command line names too (`--out-json run.json`, its input): the
  // program's own file would be replaced.
  void check_output_paths(const std::vector<std::string>& arguments);
  // Sends shutdown, writes the statistics and the trace, finalizes MPI. False when one of the
  // two could not be written (one line each on stderr; the other is written all the same).
  // Safe to call more than once.
  bool shutdown();
  bool is_shut_down() const { return shut_down_; }

  // Prints "mssp: <message>" and ends the whole job with a non-zero status.
  [[noreturn]] void fail(const std::string& message, int status = kFailureStatus);

  static constexpr int kFailureStatus = 3;         // a slave lost, a bad message, a failed block
  static constexpr int kRefusedStatus = 2;         // a setting refused before any work
  static constexpr int kOutputFailureStatus = 4;   // MSSP_STATS or MSSP_TRACE not written at the end

  double now() const;
  // now(), with the master's computation since its last MPI call counted (now() lags by it
  // under SMPI, wire/simulated_mpi.h): where what the master computed is timed, a block it
  // runs itself or a busy stretch that ends.
  double now_with_computation() const;
  // Called before the slaves' silence is judged, every kFaultCheckSeconds or so. When the
  // master's clock jumped by more than kPausedSeconds since the last call, the master itself
  // was not running (the job stopped and continued, Ctrl-Z, a paused VM): every slave's silence
  // counts again from `now`, and true is returned.
  bool restart_silence_after_pause(double now);
  // A Fetch or a GiveBack sent to slave index `slave`: it owes the master a reply, and its
  // silence is judged until the reply comes (SlaveQueues::check_alive), from now on.
  void await_reply(int slave);
  static constexpr double kPausedSeconds = 0.5;
  int slave_index(int rank) const;  // throws ProtocolError for a rank that is not a slave
  bool slave_alive(const SlaveProcess& slave) const;  // false once its process is gone
  // Takes slave index `slave` out of the job for good (master/recovery.h): the others' indices
  // close up, its rank is lost, and what is still on its way to or from it is no longer waited for.
  void remove_slave(int slave);
  // A rank removed: whatever it sent before it was lost is dropped unread.
  bool lost(int rank) const { return rank_index_.at(rank) == kLostRank; }

  const Program& program;
  const Config config;
  const ProcessWorld& world;
  MpiChannel channel;
  std::vector<SlaveProcess> slaves;
  TraceRecorder trace;
  Stats totals;
  // Run ids are never used twice in the job: a message of a program function's run that a
  // lost slave ended may still reach a slave after the run started again (master/recovery.h).
  std::int64_t next_run = 1;

  static MasterSession* current();
  static void start(const Program& program, const ProcessWorld& world, const std::vector<std::string>& arguments);

 private:
  // [rank]: its index in `slaves`, or kLostRank (the master's rank 0 too).
  std::vector<int> rank_index_;
  static constexpr int kLostRank = -1;
  double clock_origin_;
  double last_silence_check_ = 0;
  bool shut_down_ = false;
};

}  // namespace mssp
