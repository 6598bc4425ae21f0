// The translated master of the walk program (MPMD: mpirun -np 1 walk_master : -np K walk_slave).
#include "walk_driver.h"

int main(int argc, char** argv) {
  mssp::start_master(argc, argv, walk_generated::program());
  return walk_generated::drive(argc, argv);
}
