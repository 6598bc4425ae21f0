#include "process_world.h"

#include <mpi.h>
#include <unistd.h>

#include <cstdlib>
#include <thread>


namespace mssp {
namespace {
ProcessWorld world;
bool initialized = false;
// Measured on 2 cores, 3 ranks: a dependent empty instance costs ~20 us with Yield, ~130 us
// with Sleep, at the same throughput for 1 ms instances (bench/runtime).
constexpr IdlePolicy kOversubscribedPolicy = IdlePolicy::Yield;

// The node's cores, not this process's affinity mask: mpirun binds each rank to one core.
int node_cores() {
  const long online = sysconf(_SC_NPROCESSORS_ONLN);
  return online > 0 ? static_cast<int>(online) : static_cast<int>(std::thread::hardware_concurrency());
}
// Open MPI's launcher says it; other launchers (SimGrid's smpirun) get the collective, which
// a rank that never starts the runtime would hang, hence the launcher's word first.
int count_ranks_on_node(int rank) {
  if (const char* local_size = std::getenv("OMPI_COMM_WORLD_LOCAL_SIZE")) {
    const int n = std::atoi(local_size);
    if (n > 0) return n;
  }
  MPI_Comm node;
  MPI_Comm_split_type(MPI_COMM_WORLD, MPI_COMM_TYPE_SHARED, rank, MPI_INFO_NULL, &node);
  int ranks = 1;
  MPI_Comm_size(node, &ranks);
  MPI_Comm_free(&node);
  return ranks;
}

}  // namespace

const ProcessWorld& init_process_world(int argc, char** argv, WaitMode wait) {
  if (initialized) return world;
  int provided = 0;
  MPI_Init_thread(&argc, &argv, MPI_THREAD_SERIALIZED, &provided);
  initialized = true;
  MPI_Comm_rank(MPI_COMM_WORLD, &world.rank);
  MPI_Comm_size(MPI_COMM_WORLD, &world.size);
  const int ranks_on_node = count_ranks_on_node(world.rank);
  switch (wait) {
    case WaitMode::Auto:
      world.idle_policy = ranks_on_node <= node_cores() ? IdlePolicy::Spin : kOversubscribedPolicy;
      break;
    case WaitMode::Spin:
      world.idle_policy = IdlePolicy::Spin;
      break;
    case WaitMode::Yield:
      world.idle_policy = IdlePolicy::Yield;
      break;
    case WaitMode::Sleep:
      world.idle_policy = IdlePolicy::Sleep;
      break;
  }
  // MPI's name of the node (the host name on a real cluster; the simulated node's name under
  // SMPI, where every rank is an actor of one process, so a slave's pid is no process to ask).
  char host[MPI_MAX_PROCESSOR_NAME] = {};
  int length = 0;
  MPI_Get_processor_name(host, &length);
  world.host.assign(host, length);
  IdleWaiter::tighten_timer_slack();
  return world;
}

void finalize_process_world() {
  int finalized = 0;
  MPI_Finalized(&finalized);
  if (initialized && !finalized) MPI_Finalize();
}

}  // namespace mssp
