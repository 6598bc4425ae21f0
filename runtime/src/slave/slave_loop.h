// A slave's life: keep a copy of the state with the fields the master sent, run the instances
// it receives, send back what each one wrote.
#pragma once

#include "mssp/program.h"
#include "process/process_world.h"

namespace mssp {

// Says hello to the master, serves until shutdown; 0 then, non-zero after a failure (which it
// reports to the master first).
int serve_as_slave(const Program& program, const ProcessWorld& world);

}  // namespace mssp
