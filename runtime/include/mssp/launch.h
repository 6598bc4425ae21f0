// Starting the processes of a translated program. MPI_Init and MPI_Finalize happen inside.
//
// Separate programs (MPMD):  mpirun -np 1 NAME_master : -np K NAME_slave
//   master: int main(int argc, char** argv) { mssp::start_master(argc, argv, program); ... }
//   slave:  int main(int argc, char** argv) { return mssp::run_slave(argc, argv, program); }
// One combined program:      mpirun -np K+1 NAME   (rank 0 is the master)
//   int main(int argc, char** argv) { mssp::start_combined(argc, argv, program); ... }
//
// The master's main then runs as written (setup, output); its call of the program function
// runs the translated program through mssp::run_program. When main returns (or exit() is
// called) the runtime stops the slaves and finalizes MPI.
#pragma once

#include "mssp/program.h"

namespace mssp {

void start_master(int argc, char** argv, const Program& program);
// Returns on rank 0 only; every other rank runs the slave loop and exits with its status.
void start_combined(int argc, char** argv, const Program& program);
// The slave's whole life: receive instances, run them, send their writes; 0 on clean shutdown.
int run_slave(int argc, char** argv, const Program& program);

}  // namespace mssp
