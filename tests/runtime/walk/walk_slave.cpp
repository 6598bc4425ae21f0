// The translated slave of the walk program.
#include "walk_generated.h"

int main(int argc, char** argv) { return mssp::run_slave(argc, argv, walk_generated::program()); }
