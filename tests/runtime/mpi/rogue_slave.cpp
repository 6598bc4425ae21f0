// A slave that breaks the protocol on purpose, to check that the master turns every bad
// message into one clear error and a non-zero exit instead of undefined behaviour.
//   rogue_slave wrong-tables     hello with another program's fingerprint
//   rogue_slave truncated-result answers its first run with a cut-off result
//   rogue_slave unknown-tag      answers its first run with a message of an unknown tag
//   rogue_slave foreign-run      answers its first run with the result of a run never sent
//   rogue_slave late-hello FILE  a good slave that starts MPI, then says hello once FILE exists
//                                (tests/faults/paused_handshake.sh: the handshake stopped)
#include <mpi.h>
#include <unistd.h>

#include <cstdio>
#include <string>

#include "../walk/walk_generated.h"
#include "wire/protocol.h"
#include "wire/wire_messages.h"

int main(int argc, char** argv) {
  const std::string mode = argc > 1 ? argv[1] : "";
  if (mode == "late-hello" && argc > 2) {
    int provided = 0;
    MPI_Init_thread(&argc, &argv, MPI_THREAD_SERIALIZED, &provided);
    while (access(argv[2], F_OK) != 0) usleep(10000);
    return mssp::run_slave(argc, argv, walk_generated::program());
  }
  MPI_Init(&argc, &argv);
  mssp::Buffer hello;
  mssp::put_message(hello, mssp::HelloMessage{static_cast<std::int32_t>(getpid()),
                                              mssp::fingerprint(walk_generated::program()) + (mode == "wrong-tables" ? 1 : 0),
                                              "rogue"});
  MPI_Send(hello.data(), static_cast<int>(hello.size()), MPI_BYTE, 0, mssp::kHello, MPI_COMM_WORLD);

  MPI_Status status;
  std::vector<std::uint8_t> bytes;
  do {  // the master's Welcome comes first
    MPI_Probe(0, MPI_ANY_TAG, MPI_COMM_WORLD, &status);
    int count = 0;
    MPI_Get_count(&status, MPI_BYTE, &count);
    bytes.resize(count);
    MPI_Recv(bytes.data(), count, MPI_BYTE, 0, status.MPI_TAG, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
  } while (status.MPI_TAG != mssp::kRun);
  mssp::Buffer run(std::move(bytes));
  const auto run_id = mssp::get_message<mssp::RunMessage>(run).run;

  mssp::Buffer reply;
  int tag = mssp::kResult;
  mssp::put_message(reply, mssp::ResultMessage{mode == "foreign-run" ? run_id + 1000 : run_id, 0.0, {}, {}, {}});
  if (mode == "truncated-result") {
    reply.put<std::uint32_t>(2);  // announces two writes, carries none
  } else if (mode == "unknown-tag") {
    tag = 999;
  }
  MPI_Send(reply.data(), static_cast<int>(reply.size()), MPI_BYTE, 0, tag, MPI_COMM_WORLD);
  // Wait to be ended by the master's abort (or a shutdown if it wrongly carried on).
  MPI_Probe(0, MPI_ANY_TAG, MPI_COMM_WORLD, &status);
  MPI_Finalize();
  return 0;
}
