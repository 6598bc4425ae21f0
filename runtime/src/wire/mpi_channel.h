// Sending and receiving Buffers over MPI_COMM_WORLD, never blocking in an MPI call.
// One mutex guards every MPI call, so a slave's heartbeat thread can send while the main
// thread runs a block (MPI_THREAD_SERIALIZED).
#pragma once

#include <mpi.h>

#include <cstdint>
#include <list>
#include <map>
#include <mutex>
#include <vector>
#include <optional>

#include "wire/gathered_body.h"
#include "process/idle_waiter.h"
#include "mssp/buffer.h"
#include "wire/protocol.h"

namespace mssp {

struct Message {
  int source;
  int tag;
  Buffer body;
};

class MpiChannel {
 public:
  // A message that has arrived whole, if one has: from each source in the order sent.
  std::optional<Message> try_receive();
  // Starts the send and keeps the body (and what it shares) until it completes: a large field
  // for a busy slave must not stop the master.
  // `wake` false: a sleeping destination is not woken for it (Doorbells::ring).
  void send(int destination, Tag tag, GatheredBody body, bool wake = true);
  // Completes what it can of the sends started; flush() waits for all of them.
  void progress();
  void flush();
  std::size_t sends_in_flight() const { return outbox_.size(); }
  // A lost rank will never take what was sent to it: those sends are no longer waited for (nor
  // tested: Open MPI cannot cancel a send), and their bodies stay alive as MPI may still read them.
  void abandon_sends_to(int destination);
  // Takes over `other`'s sends in flight: they complete here (after a reset, nobody waits for them).
  void adopt_sends_of(MpiChannel& other);
  // What a lost rank began to send will never end: those receives are no longer tested, and
  // their buffers stay alive as MPI may still write them.
  void abandon_receives_from(int source);
  // Nothing to do until a message from `source` comes: pause (real MPI; sleeping until the
  // doorbell rings when no send of the process is unfinished) or block until a send to this
  // rank wakes it (simulated MPI, wire/simulated_wake.h). Every send rings its receiver's
  // doorbell, or wakes it.
  void idle(IdleWaiter& waiter, int source = MPI_ANY_SOURCE);

  // Every MPI call holds it (not taken on simulated MPI, which runs no second thread).
  static std::unique_lock<std::mutex> lock_mpi();

 private:
  struct Outgoing {
    MPI_Request request;
    GatheredBody body;
    int destination;
  };
  void start_send(Outgoing& out, Tag tag);

  std::list<Outgoing> outbox_;
  std::list<Outgoing> abandoned_;
  // progress()'s arguments to MPI_Testsome, kept to spare an allocation a call.
  std::vector<MPI_Request> testing_;
  std::vector<int> completed_;
  // Messages matched and being received, per source in the order matched. A blocking MPI_Recv
  // of a matched message waited for ever when its sender died in the middle of it (over TCP,
  // the master in 1 of 12 office runs that lost a slave), so a message is received with
  // MPI_Imrecv and handed over once it is whole.
  struct Incoming {
    MPI_Request request;
    int source;
    int tag;
    std::vector<std::uint8_t> bytes;
  };
  std::map<int, std::list<Incoming>> incoming_;
  std::list<Incoming> abandoned_receives_;
};

}  // namespace mssp
