// Whether this build runs on SimGrid's SMPI (compiled with smpicxx, whose mpi.h defines
// SMPI_H) instead of a real MPI. Simulated ranks are actors of one process: they wait without
// polling (wire/simulated_wake.h; a polling loop stalls the simulation), run no heartbeat
// thread, and no slave is ever lost.
#pragma once

#include <mpi.h>
#ifdef SMPI_H
#include <simgrid/engine.h>
#endif

namespace mssp {
#ifdef SMPI_H
inline constexpr bool kSimulatedMpi = true;
#else
inline constexpr bool kSimulatedMpi = false;
#endif

// MPI's clock, in seconds. Under SMPI each MPI call ends the rank's measured computation and
// begins the next, and each such measurement adds what reading the thread's CPU clock costs
// to the simulated time: 1.2 us a read on this VM, where that read is a system call, against
// 0.02 us for MPI_Wtime under Open MPI. The master stamps every instance several times, so
// there the clock is SimGrid's own, read without ending the measurement: it lags by the
// computation since the rank's last MPI call.
inline double mpi_clock_seconds() {
#ifdef SMPI_H
  return simgrid_get_clock();
#else
  return MPI_Wtime();
#endif
}
}  // namespace mssp
