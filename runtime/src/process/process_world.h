// This process's place in the MPI job, and the MPI lifetime (init once, finalize once).
#pragma once

#include <cstddef>
#include <string>

#include "process/config.h"
#include "process/idle_waiter.h"

namespace mssp {

struct ProcessWorld {
  int rank = 0;
  int size = 1;
  IdlePolicy idle_policy = IdlePolicy::Sleep;  // Spin only if ranks on this node fit its cores
  std::string host;
  // A message to the master of at most this many bytes is copied out whole when it is sent
  // (an eager send over shared memory): the sender need not wait for the master to take it.
  // 0 on simulated MPI, over TCP, or when some rank is on another node.
  std::size_t eager_bytes_to_master = 0;
};

// MPI_Init_thread (serialized; not again if the program started MPI itself), the waiting
// policy (config.wait), this node's doorbells if config.doorbells and they can be used
// (process/doorbells.h), and a slave's core if config.pin_slaves (pin_to_core in the .cpp);
// later calls return the same world.
const ProcessWorld& init_process_world(int argc, char** argv, const Config& config);
void finalize_process_world();
// A rank of the job was lost (master/recovery.h): MPI is not finalized. Open MPI 4.1's
// MPI_Finalize waits in a fence of every rank, and after a slave was killed under mpirun's
// recovery settings that fence never ended in about 1 run of 5 (the master's and the other
// slaves' MPI_Finalize, with every message delivered). Such an mpirun takes a rank that ends
// without it as any other.
void note_lost_rank();
bool lost_any_rank();

// Whether the launcher keeps the other ranks running when one ends (master/recovery.h): Open
// MPI's mpirun with `--mca orte_enable_recovery 1 --mca orte_abort_on_non_zero_status 0`, which
// it hands on to every rank as OMPI_MCA_ variables. Never on simulated MPI.
bool launcher_keeps_survivors();
// Such an mpirun exits 0 whatever its ranks' exit statuses (its recovery mode keeps none): a
// rank ending the job for a fault signals it (SIGTERM) when it is this process's parent (mpirun,
// orterun, mpiexec or orted), so that it ends every rank and exits non-zero (1).
void make_launcher_fail();

}  // namespace mssp
