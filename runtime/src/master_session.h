// The master process's lasting state between runs of the program function: the slaves (rank,
// pid, host, last message), the channel, the trace and the totals; and how the master fails.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "config.h"
#include "mpi_channel.h"
#include "mssp/master.h"
#include "mssp/program.h"
#include "process_world.h"
#include "trace_recorder.h"

namespace mssp {

struct SlaveProcess {
  int rank;
  int pid;
  std::string host;
  double last_heard;  // session clock
};

class MasterSession {
 public:
  MasterSession(const Program& program, Config config, const ProcessWorld& world);

  // Waits for every slave's hello and checks that it runs the same program tables.
  void handshake();
  // Sends shutdown, writes the trace, finalizes MPI. Safe to call more than once.
  void shutdown();
  bool is_shut_down() const { return shut_down_; }

  // Prints "mssp: <message>" and ends the whole job with a non-zero status.
  [[noreturn]] void fail(const std::string& message);

  double now() const;
  int slave_index(int rank) const;  // throws ProtocolError for a rank that is not a slave
  bool slave_alive(const SlaveProcess& slave) const;  // false once its process is gone

  const Program& program;
  const Config config;
  const ProcessWorld& world;
  MpiChannel channel;
  std::vector<SlaveProcess> slaves;
  TraceRecorder trace;
  Stats totals;

  static MasterSession* current();
  static void start(const Program& program, const ProcessWorld& world);

 private:
  double clock_origin_;
  bool shut_down_ = false;
};

}  // namespace mssp
