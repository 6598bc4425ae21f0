// The master side of a translated program: the events the generated step function raises.
//
// msspc turns the program function into a state machine over a trivially copyable
//   struct Frame { int pc; <the program function's locals> };
// and a step function
//   bool step(mssp::Master& m, State& s, Frame& f);
// The runtime calls step repeatedly. Each call runs the code of state f.pc up to and including
// at most one event (issue, branch or wait_for), sets f.pc to the next state and returns true;
// it returns false when the program function returns. Plain code on locals may precede the
// event inside a state: when the runtime restarts a state (wait_for not ready, or recovery from a
// control misprediction) it restores the frame as it was when that step call began.
//
//   case 2:                                   // for (i = 0; i < s.n; ++i) { block A }
//     if (!m.wait_for({kN})) return true;     // the master reads s.n: committed values only
//     f.i = 0; f.n = s.n; f.pc = 3; return true;
//   case 3:
//     if (!m.branch(0, {}, &cond_i_lt_n)) { f.pc = 5; return true; }
//     f.pc = 4; return true;
//   case 4:
//     m.issue(kA, mssp::pack(f.i)); ++f.i; f.pc = 3; return true;
//   case 5:
//     return false;
// A swap of two vector fields is an event too: `if (!m.swap(kCells, kNext)) return true;`.
#pragma once

#include <cstdint>
#include <functional>
#include <initializer_list>
#include <memory>
#include <type_traits>

#include "mssp/buffer.h"

namespace mssp {

// A branch condition: reads the state and the frame (the program's locals) and nothing else.
using Condition = bool (*)(const void* state, const void* frame);

// The first and last offset c of a partitioned access f[i + c] whose offsets are loop-invariant
// values (Access::offsets_at_issue), and its row length (f[i * n + c + j]), as one issue of the
// block sees them.
struct Halo {
  std::int64_t first_offset = 0;
  std::int64_t last_offset = 0;
  std::int64_t row_length = 1;
  // The halo covering every one of `offsets`: the step function lists the offsets the
  // block's code uses (`f[i - n]`, `f[i + 1]`, ...) and their signs decide the ends.
  static Halo covering(std::initializer_list<std::int64_t> offsets);
  // The same for rows of `row_length` elements: f[i * n + c + j] with 0 <= j < n, offsets c.
  static Halo rows(std::int64_t row_length, std::initializer_list<std::int64_t> offsets) {
    Halo halo = covering(offsets);
    halo.row_length = row_length > 0 ? row_length : 0;  // j < n holds for no j >= 0: no elements
    return halo;
  }
};

class MasterEngine;  // the implementation (reorder buffer, predictors, slaves)

class Master {
 public:
  explicit Master(MasterEngine& engine) : engine_(engine) {}

  // A block instance over iterations [lo, hi): a parallel_for's whole range (the runtime cuts
  // it into chunks of BlockInfo::chunk), one sequential_for iteration [k, k + 1), or [0, 1).
  // `halos`: one for each access with offsets_at_issue, in the order of BlockInfo::accesses.
  void issue(int block, std::int64_t lo, std::int64_t hi, Buffer locals, std::initializer_list<Halo> halos = {});
  void issue(int block, Buffer locals) { issue(block, 0, 1, std::move(locals)); }

  // A branch of the program's control flow at `site` (an index into Program::branch_sites),
  // whose condition reads the state fields `fields_read`. Evaluated now when those fields are
  // committed; otherwise predicted by the branch target buffer and checked when the producers
  // commit (a misprediction squashes younger work and restarts the step from this state).
  bool branch(int site, std::initializer_list<int> fields_read, Condition condition);

  // True when no in-flight instance writes any of `fields`: the master may read them now.
  // False: return from step at once (`return true;`); step is called again when they are.
  bool wait_for(std::initializer_list<int> fields);

  // The program swaps two vector fields of the same type (`std::swap(s.a, s.b)`,
  // `s.a.swap(s.b)`): the master and every slave rename them where they are, and no element
  // moves. It happens in program order, once every older instance has committed. False: as
  // for wait_for, return from step at once; step is called again.
  bool swap(int first, int second);

 private:
  MasterEngine& engine_;
};

// What one run of the program function did, as run_program returns it. MSSP_STATS=FILE writes
// the sum over every run of the job (program_runs says how many), when the master ends.
struct Stats {
  std::int64_t program_runs = 0;  // runs of the program function counted: 1 here, N in MSSP_STATS
  std::int64_t instances_issued = 0;     // sent to a slave, re-issues included
  std::int64_t instances_committed = 0;
  std::int64_t instances_squashed = 0;
  std::int64_t value_predictions = 0;
  std::int64_t value_mispredictions = 0;
  std::int64_t branch_predictions = 0;
  std::int64_t branch_mispredictions = 0;
  std::int64_t bytes_sent = 0;
  std::int64_t bytes_received = 0;
  std::int64_t rows_between_slaves = 0;  // elements of kept rows sent slave to slave on the master's order
  std::int64_t fields_relayed = 0;       // whole fields a slave relayed to another down a broadcast tree
  double master_idle_seconds = 0;
  double wall_seconds = 0;
  // Runs of the program function started again from its start after a lost slave, and the time
  // from the call's start to the start of the run that finished: the work thrown away, finding
  // the loss and resetting the other slaves (the figures above are the finished run's, but
  // wall_seconds, which is the whole call's).
  std::int64_t recoveries = 0;
  double recovery_seconds = 0;
};

namespace detail {
using StepFunction = std::function<bool(Master&, void* state, void* frame)>;
Stats run_program(void* state, const void* initial_frame, std::size_t frame_size, const StepFunction& step);
}  // namespace detail

// Replaces the body of the program function in the translated master:
//   void solve(Scene& s) { mssp::run_program<Scene, Frame>(s, &step); }
// Returns when every instance has committed; the state then holds the sequential result.
// It may run any number of times, except on SimGrid SMPI, where the first return releases
// the slaves (SMPI runs atexit handlers only after the simulation).
template <class State, class Frame>
Stats run_program(State& state, bool (*step)(Master&, State&, Frame&)) {
  static_assert(std::is_trivially_copyable_v<Frame>, "the Frame must be trivially copyable");
  const Frame initial{};
  return detail::run_program(&state, &initial, sizeof(Frame), [step](Master& m, void* s, void* f) {
    return step(m, *static_cast<State*>(s), *static_cast<Frame*>(f));
  });
}

}  // namespace mssp
