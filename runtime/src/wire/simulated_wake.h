// How a rank on SMPI waits for a message without polling.
//
// SMPI's MPI_Probe is MPI_Iprobe in a loop, and every failed MPI_Iprobe of any rank makes the
// next one, of every rank, cost 1e-7 s more of simulated time until one succeeds (one count
// for the whole simulation; smpi/grow-injected-times). So a waiting rank woke up to one grown
// charge late, and slaves waiting made the master's probes dearer, the more so the more slaves
// (sim/README.md). Here a rank whose probe found nothing blocks on a semaphore of the
// simulation, and a send to it releases that semaphore: SMPI shows a message to MPI_Iprobe as
// soon as its send is posted, so the woken rank finds it. (Suspending the rank's actor
// instead deadlocks: SimGrid suspends the actor's communications with it.)
#pragma once

namespace mssp {

// Until a message from `source` (or MPI_ANY_SOURCE) can be received, or a wake came.
void simulated_wait(int source);
// After a send to `rank` was started.
void simulated_wake(int rank);

}  // namespace mssp
