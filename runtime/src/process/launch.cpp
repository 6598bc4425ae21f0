// start_master, start_combined, run_slave: MPI's lifetime and the roles of the ranks.
#include "mssp/launch.h"

#include <mpi.h>

#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "master/session.h"
#include "process/config.h"
#include "process/idle_waiter.h"
#include "process/process_world.h"
#include "slave/slave_loop.h"
#include "wire/mpi_channel.h"
#include "wire/wire_messages.h"

namespace mssp {
namespace {

[[noreturn]] void abort_job(const std::string& message) {
  std::fprintf(stderr, "mssp: %s\n", message.c_str());
  std::fflush(stderr);
  MPI_Abort(MPI_COMM_WORLD, 2);
  std::_Exit(2);
}

// A setting refused on a slave: the master prints it, once for the job (every rank usually
// has the same environment, and each would print it), and ends the job.
[[noreturn]] void report_to_master(const std::string& error) {
  MpiChannel channel;
  Buffer failure;
  put_message(failure, FailureMessage{-1, error});
  channel.send(0, kFailure, std::move(failure));
  channel.flush();
  IdleWaiter waiter(IdlePolicy::Sleep);
  for (;;) channel.idle(waiter);  // until the master's abort ends this process
}

const ProcessWorld& start_world(int argc, char** argv) {
  Config config;
  std::string error;
  try {
    config = Config::from_environment();
  } catch (const std::exception& e) {
    error = e.what();
    error.erase(0, error.find(' ') + 1);  // "mssp: " is the printer's
    // One line: Open MPI's banner about MPI_Abort would only repeat it.
    setenv("OMPI_MCA_orte_execute_quiet", "1", 0);
  }
  const ProcessWorld& world = init_process_world(argc, argv, config);
  if (!error.empty()) {
    if (world.rank == 0) abort_job(error);
    report_to_master(error);
  }
  return world;
}

void become_master(const Program& program, const ProcessWorld& world, int argc, char** argv) {
  if (world.size < 2)
    abort_job(std::string("'") + program.name + "' has no slaves: start it with at least 2 ranks "
              "(mpirun -np 1 NAME_master : -np K NAME_slave, or mpirun -np K+1 NAME)");
  MasterSession::start(program, world, std::vector<std::string>(argv + 1, argv + argc));
}

int slave_life(const Program& program, const ProcessWorld& world) {
  const int status = serve_as_slave(program, world);
  finalize_process_world();
  return status;
}

}  // namespace

void start_master(int argc, char** argv, const Program& program) {
  const ProcessWorld& world = start_world(argc, argv);
  if (world.rank != 0)
    abort_job("the master of '" + std::string(program.name) + "' is rank " + std::to_string(world.rank) +
              "; it must be rank 0: mpirun -np 1 NAME_master : -np K NAME_slave");
  become_master(program, world, argc, argv);
}

void start_combined(int argc, char** argv, const Program& program) {
  const ProcessWorld& world = start_world(argc, argv);
  if (world.rank == 0) {
    become_master(program, world, argc, argv);
    return;
  }
  std::exit(slave_life(program, world));
}

int run_slave(int argc, char** argv, const Program& program) {
  const ProcessWorld& world = start_world(argc, argv);
  if (world.rank == 0)
    abort_job("a slave of '" + std::string(program.name) +
              "' is rank 0, where the master must be: mpirun -np 1 NAME_master : -np K NAME_slave");
  return slave_life(program, world);
}

}  // namespace mssp
