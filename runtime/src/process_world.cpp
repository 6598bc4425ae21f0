#include "process_world.h"

#include <mpi.h>
#include <unistd.h>

#include <thread>

#include "idle_waiter.h"

namespace mssp {
namespace {
ProcessWorld world;
bool initialized = false;

// The node's cores, not this process's affinity mask: mpirun binds each rank to one core.
int node_cores() {
  const long online = sysconf(_SC_NPROCESSORS_ONLN);
  return online > 0 ? static_cast<int>(online) : static_cast<int>(std::thread::hardware_concurrency());
}
}  // namespace

const ProcessWorld& init_process_world(int argc, char** argv, bool spin_forced, bool sleep_forced) {
  if (initialized) return world;
  int provided = 0;
  MPI_Init_thread(&argc, &argv, MPI_THREAD_SERIALIZED, &provided);
  initialized = true;
  MPI_Comm_rank(MPI_COMM_WORLD, &world.rank);
  MPI_Comm_size(MPI_COMM_WORLD, &world.size);
  MPI_Comm node;
  MPI_Comm_split_type(MPI_COMM_WORLD, MPI_COMM_TYPE_SHARED, world.rank, MPI_INFO_NULL, &node);
  int ranks_on_node = 1;
  MPI_Comm_size(node, &ranks_on_node);
  MPI_Comm_free(&node);
  world.may_spin = spin_forced || (!sleep_forced && ranks_on_node <= node_cores());
  char host[256] = {};
  gethostname(host, sizeof host - 1);
  world.host = host;
  IdleWaiter::tighten_timer_slack();
  return world;
}

void finalize_process_world() {
  int finalized = 0;
  MPI_Finalized(&finalized);
  if (initialized && !finalized) MPI_Finalize();
}

}  // namespace mssp
