// Whether this build runs on SimGrid's SMPI (compiled with smpicxx, whose mpi.h defines
// SMPI_H) instead of a real MPI. Simulated ranks are actors of one process: they wait with
// blocking MPI calls (they cost no real CPU there, while a polling loop stalls the
// simulation), run no heartbeat thread, and no slave is ever lost.
#pragma once

#include <mpi.h>

namespace mssp {
#ifdef SMPI_H
inline constexpr bool kSimulatedMpi = true;
#else
inline constexpr bool kSimulatedMpi = false;
#endif
}  // namespace mssp
