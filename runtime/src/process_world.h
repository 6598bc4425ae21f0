// This process's place in the MPI job, and the MPI lifetime (init once, finalize once).
#pragma once

#include <string>

namespace mssp {

struct ProcessWorld {
  int rank = 0;
  int size = 1;
  bool may_spin = false;  // ranks on this node do not outnumber its cores
  std::string host;
};

// MPI_Init_thread (serialized) and the spin decision; later calls return the same world.
const ProcessWorld& init_process_world(int argc, char** argv, bool spin_allowed_by_config,
                                       bool sleep_forced_by_config);
void finalize_process_world();

}  // namespace mssp
