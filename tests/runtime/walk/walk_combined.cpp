// The walk program as one binary: rank 0 is the master, the other ranks are slaves.
#include "walk_driver.h"

int main(int argc, char** argv) {
  mssp::start_combined(argc, argv, walk_generated::program());
  return walk_generated::drive(argc, argv);
}
