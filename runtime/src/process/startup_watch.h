// A rank lost while the job starts, before the master knows its pid (master/recovery.h takes
// over from its hello on). Under mpirun's recovery settings a rank killed during MPI_Init left
// every other rank in MPI_Init for ever (Open MPI 4.1: in the TCP transport's add_procs, in a
// PMIx_Get of the dead rank's address), and one killed after it but before its hello kept the
// master waiting the handshake's 60 s. MPI cannot start without it, so the job ends: from before
// MPI_Init until the start-up is over, a thread watches the ranks that share this process's
// launcher (the children of mpirun or orted on this node, found by their OMPI_COMM_WORLD_RANK),
// every 0.1 s. When one has gone, the master prints
// `mssp: slave rank 2 (pid P on HOST) died while the job started, before its hello; the job ends`
// (a slave, when the master has gone, its usual `the master (rank 0, pid P) is gone` line), makes
// mpirun fail (process_world.h, make_launcher_fail) and ends with status 3. When every rank is
// on this node, a rank never seen within kUnseenSeconds is gone too (killed before the first
// look). Ranks on other nodes are not watched: the handshake's 60 s still judge them.
#pragma once

namespace mssp {

// Starts the watch (only where the launcher keeps survivors: launcher_keeps_survivors()).
void watch_startup();
// The start-up is over for this rank: the master has every hello, a slave has its welcome. The
// watch ends; from here on lost ranks are found by pid (master/session.h) or by the heartbeat
// thread (a slave's master).
void startup_over();

}  // namespace mssp
