// The entry point of the simulated cluster solver. The generated master's main (compiled here
// with -Dmain=mssp_generated_main) leaves the slaves' shutdown to an atexit handler; under
// SMPI every rank is an actor of one process, a rank's main returning is not the process
// exiting, and the slaves would wait for the shutdown forever. So the master rank shuts the
// session down itself as soon as the program returns (shutdown() is safe to call again).
#include "master_session.h"

int mssp_generated_main(int argc, char** argv);

int main(int argc, char** argv) {
  const int status = mssp_generated_main(argc, argv);
  if (mssp::MasterSession* session = mssp::MasterSession::current()) session->shutdown();
  return status;
}
