// A doorbell per rank, so that a rank with nothing to do can sleep until a message comes
// instead of waking every 100 us to look. This matters when ranks outnumber cores: a rank
// that sleeps on a timer finds its message late (CG on 2 cores, 3 ranks: 200 to 420 us from
// send to result around instances of 40 to 250 us of work), and one that wakes often takes
// turns from the busy slaves.
//
// The bells are one small shared-memory file per job and node (/dev/shm, named after Open
// MPI's job id, its name removed once every rank has mapped it), a futex word per rank. A sender rings the receiver's bell after starting a
// send; a sleeper waits on its own word (FUTEX_WAIT, bounded). Only when every rank of the job
// is on this node (a message from another node would ring no bell) and never on simulated MPI.
#pragma once

#include <chrono>
#include <cstdint>

namespace mssp {

class Doorbells {
 public:
  // Opens this node's bells (called by every rank at start-up, before its hello): false when
  // they cannot be used (see above), and then ring() and wait() do nothing.
  static bool open(int rank, int size);
  static bool available();
  // The file's name goes, the mappings stay: done by the last rank to open it, and by the
  // master once every slave said hello (every rank then started the runtime).
  static void forget_name();

  // After a message to `rank` was started. Cheap when `rank` is awake: no system call.
  // `wake` false: a sleeping `rank` is left asleep; it takes the message when a later one
  // wakes it (one that must come before the receiver has anything to do).
  static void ring(int rank, bool wake = true);
  // After this rank took a message: a ring it has not matched with one is a message on its way
  // (MPI may show it a little after the ring).
  static void note_received();
  // Sleeps until a ring or `longest` passed, and says true; false (at once) when a rung message
  // is still to be taken, or there are no bells: the caller then waits as it would without.
  static bool wait(std::chrono::nanoseconds longest);
};

}  // namespace mssp
