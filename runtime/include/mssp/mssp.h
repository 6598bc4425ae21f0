// libmssp: the MPI speculation runtime that msspc's generated code calls. Include this one.
//
//   mssp/buffer.h   Buffer, ProtocolError       bytes with bounds checks
//   mssp/codec.h    Codec<T>, Reduce<T>, pack   how values travel; reduce(+)
//   mssp/program.h  Program, FieldInfo, ...     the generated tables, mssp::field<&S::m>()
//   mssp/master.h   Master, run_program, Stats  the generated step function's events
//   mssp/launch.h   start_master, start_combined, run_slave
//   mssp/cached.h   cached<&build>()            per-node derived caches
//
// Environment: MSSP_STATS=FILE (JSON counters), MSSP_TRACE=FILE (Chrome/Perfetto trace),
// MSSP_SPECULATION=off, MSSP_PREDICT=always, MSSP_ROB=N (reorder buffer entries),
// MSSP_SLAVE_QUEUE=N (instances in flight per slave), MSSP_WAIT=spin|yield|sleep (default:
// spin when ranks do not outnumber cores, else yield), MSSP_SLAVE_TIMEOUT=SECONDS, MSSP_CACHE=off (no
// version cache: for measuring it), MSSP_FCM_ORDER=K. See runtime/README.md.
#pragma once

#include "mssp/buffer.h"
#include "mssp/cached.h"
#include "mssp/codec.h"
#include "mssp/launch.h"
#include "mssp/master.h"
#include "mssp/program.h"
