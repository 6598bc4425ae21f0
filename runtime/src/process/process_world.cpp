#include "process/process_world.h"

#include <mpi.h>
#include <sched.h>
#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <climits>
#include <cstdlib>
#include <cstring>
#include <initializer_list>
#include <string>
#include <thread>
#include <vector>

#include "process/doorbells.h"
#include "process/startup_watch.h"
#include "wire/simulated_mpi.h"

namespace mssp {
namespace {
ProcessWorld world;
bool initialized = false;
bool lost_rank = false;  // note_lost_rank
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

// Open MPI's shared-memory transport sends a message of more than 4 KB by rendezvous: it moves
// only while its receiver calls MPI too. A slave's per-patch partial sum (91 KB on the office)
// then waits for the master to be scheduled on a core that two busy slaves share, and the
// slave waits with it. Sent eagerly, it is copied out at once and the slave computes on
// (2 slaves on 2 cores: 26 to 46 ms less of a 0.75 s solve, faster in each of 27 pairs).
// Open MPI reads these at MPI_Init, other MPIs ignore them. If the user set any of the three,
// none is touched: the rendezvous limit must not exceed the eager limit.
void prefer_eager_shared_memory_sends() {
  constexpr const char* kLimits[] = {"OMPI_MCA_btl_vader_eager_limit", "OMPI_MCA_btl_vader_max_send_size",
                                     "OMPI_MCA_btl_vader_rndv_eager_limit"};
  for (const char* name : kLimits)
    if (std::getenv(name)) return;
  for (const char* name : kLimits) setenv(name, "131072", 0);
}

// Open MPI 4.1's TCP transport tells the progress engine how many of its sockets are in use
// (opal_progress_event_users_increment/_decrement, one per connected peer), and the engine
// polls the sockets on every call only while that count is above zero, otherwise once every
// mpi_event_tick_rate microseconds (default 10 ms). A peer that dies is counted off twice, as its
// connection closes and again as the reconnection fails ("failed to TCP connect to a peer"):
// measured with a counting preload after a slave was killed, the rank that tried to reconnect
// went from 2 to 0 with its other peers still connected. Every message then waited for the next
// 10 ms tick, and a recovered CG run over TCP took 25 to 30 s instead of 3 (the "hang in about
// 1 run of 10"). Where a lost rank may be survived (master/recovery.h), the sockets are polled
// on every call whatever that count says: as they are anyway while it is right. Not set when
// the user set it.
void poll_sockets_after_a_lost_peer() {
  constexpr const char* kTickRate = "OMPI_MCA_mpi_event_tick_rate";
  if (launcher_keeps_survivors()) setenv(kTickRate, "1", 0);  // microseconds
}

#ifndef SMPI_H  // SMPI has no MPI_T
template <class T>
std::size_t read_cvar(MPI_T_cvar_handle handle) {
  T value{};
  return MPI_T_cvar_read(handle, &value) == MPI_SUCCESS ? static_cast<std::size_t>(value) : 0;
}
std::size_t read_size_cvar(MPI_T_cvar_handle handle, MPI_Datatype type) {
  if (type == MPI_UNSIGNED_LONG) return read_cvar<unsigned long>(handle);
  if (type == MPI_UNSIGNED_LONG_LONG) return read_cvar<unsigned long long>(handle);
  if (type == MPI_UNSIGNED || type == MPI_INT) return read_cvar<unsigned>(handle);
  return 0;
}

// The eager limit Open MPI's shared-memory transport runs with, as MPI_T reports it: 0 when
// that transport is not in use (excluded from OMPI_MCA_btl, one rank only, or another MPI).
std::size_t shared_memory_eager_limit() {
  int provided = 0;
  if (MPI_T_init_thread(MPI_THREAD_SERIALIZED, &provided) != MPI_SUCCESS) return 0;
  std::size_t limit = 0;
  int index = -1;
  if (MPI_T_cvar_get_index("btl_vader_eager_limit", &index) == MPI_SUCCESS) {
    MPI_Datatype type = MPI_DATATYPE_NULL;
    int no_name = 0, no_description = 0, verbosity = 0, binding = 0, scope = 0;  // lengths 0: no strings
    MPI_T_enum enumtype;
    MPI_T_cvar_get_info(index, nullptr, &no_name, &verbosity, &type, &enumtype, nullptr, &no_description, &binding,
                        &scope);
    MPI_T_cvar_handle handle;
    int count = 0;
    if (MPI_T_cvar_handle_alloc(index, nullptr, &handle, &count) == MPI_SUCCESS) {
      if (count == 1) limit = read_size_cvar(handle, type);
      MPI_T_cvar_handle_free(&handle);
    }
  }
  MPI_T_finalize();
  return limit;
}
#else
std::size_t shared_memory_eager_limit() { return 0; }
#endif

// When the ranks of a job on one node outnumber its cores (3 ranks on 2), the scheduler wakes
// a slave where its waker ran, so both slaves of a short dependent step often share one core
// for milliseconds while the other idles: CG 450 at 1 master + 2 slaves took 1.01 to 1.26 s
// for 600 iterations unpinned against 0.87 to 0.90 s with each slave on a core of its own
// (8 interleaved pairs); Jacobi, k-means and the office gained 2 to 5 %. So slave r takes core
// r - 1 (modulo the cores this process may use) and the master floats: it needs a core only
// between the slaves' steps. Only when this process may run on every core of the node (a
// launcher or user that bound it chose already) and every rank is on this node (the master is
// rank 0 here, and the slaves' local order is their rank's).
void pin_to_core(int rank) {
  cpu_set_t allowed;
  CPU_ZERO(&allowed);
  if (sched_getaffinity(0, sizeof allowed, &allowed) != 0 || CPU_COUNT(&allowed) != node_cores()) return;
  std::vector<int> cores;
  for (int cpu = 0; cpu < CPU_SETSIZE; ++cpu)
    if (CPU_ISSET(cpu, &allowed)) cores.push_back(cpu);
  cpu_set_t one;
  CPU_ZERO(&one);
  CPU_SET(cores[static_cast<std::size_t>(rank - 1) % cores.size()], &one);
  sched_setaffinity(0, sizeof one, &one);  // a refusal leaves the slave floating, as before
}

}  // namespace

const ProcessWorld& init_process_world(int argc, char** argv, const Config& config) {
  if (initialized) return world;
  if constexpr (!kSimulatedMpi) {
    prefer_eager_shared_memory_sends();
    poll_sockets_after_a_lost_peer();
    if (launcher_keeps_survivors()) watch_startup();
  }
  // A program that started MPI itself keeps its MPI (it asked for MPI_THREAD_SERIALIZED, which
  // the heartbeat thread needs, or more).
  int started = 0;
  MPI_Initialized(&started);
  int provided = 0;
  if (!started) MPI_Init_thread(&argc, &argv, MPI_THREAD_SERIALIZED, &provided);
  initialized = true;
  MPI_Comm_rank(MPI_COMM_WORLD, &world.rank);
  MPI_Comm_size(MPI_COMM_WORLD, &world.size);
  const int ranks_on_node = count_ranks_on_node(world.rank);
  switch (config.wait) {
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
  // Only when every rank is on this node is the master surely reached through shared memory,
  // and is every message one that rings a bell here.
  if (ranks_on_node == world.size) {
    world.eager_bytes_to_master = shared_memory_eager_limit();
    if (config.doorbells && !kSimulatedMpi) Doorbells::open(world.rank, world.size);
    if (config.pin_slaves && !kSimulatedMpi && world.rank != 0 && ranks_on_node > node_cores()) pin_to_core(world.rank);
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

void note_lost_rank() { lost_rank = true; }
bool lost_any_rank() { return lost_rank; }

void finalize_process_world() {
  int finalized = 0;
  MPI_Finalized(&finalized);
  if (initialized && !finalized && !lost_rank) MPI_Finalize();
}

bool launcher_keeps_survivors() {
  static const bool keeps = [] {
    auto is = [](const char* name, std::initializer_list<const char*> values) {
      const char* value = std::getenv(name);
      return value && std::any_of(values.begin(), values.end(), [value](const char* v) { return std::strcmp(value, v) == 0; });
    };
    return !kSimulatedMpi && is("OMPI_MCA_orte_enable_recovery", {"1", "true"}) &&
           is("OMPI_MCA_orte_abort_on_non_zero_status", {"0", "false"});
  }();
  return keeps;
}

void make_launcher_fail() {
  const pid_t parent = getppid();
  char exe[PATH_MAX] = {};
  const ssize_t length = readlink(("/proc/" + std::to_string(parent) + "/exe").c_str(), exe, sizeof exe - 1);
  if (length <= 0) return;
  const std::string name = std::string(exe, length).substr(std::string(exe, length).rfind('/') + 1);
  if (name == "mpirun" || name == "orterun" || name == "mpiexec" || name == "orted") kill(parent, SIGTERM);
}

}  // namespace mssp
