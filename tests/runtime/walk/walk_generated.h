// What msspc emits for walk_sequential.h (written by hand until the translator exists):
// the tables, the slave entries of the blocks and the master's step function.
#pragma once

#include <chrono>
#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <thread>
#include <unistd.h>

#include "mssp/mssp.h"
#include "walk_sequential.h"

namespace walk_generated {

enum FieldId : int { kLimit, kCounter, kBias, kCells, kTotal, kSpectrum };
enum BlockId : int { kAdvance, kRelax, kSettle };

// Test hooks (not generated): slow blocks, so a slave can be killed while it runs one, or
// one is still running when the program's result is complete.
inline void test_hooks() {
  static const long sleep_us = std::getenv("WALK_SLEEP_US") ? std::atol(std::getenv("WALK_SLEEP_US")) : 0;
  static bool pid_written = false;
  if (!pid_written && std::getenv("WALK_PIDFILE")) {
    std::ofstream(std::getenv("WALK_PIDFILE")) << getpid() << "\n";
    pid_written = true;
  }
  if (sleep_us > 0) std::this_thread::sleep_for(std::chrono::microseconds(sleep_us));
}

inline void advance_slave(void* state, mssp::Buffer&, std::int64_t, std::int64_t) {
  test_hooks();
  advance_bias(*static_cast<Walk*>(state));
}

inline void relax_slave(void* state, mssp::Buffer& locals, std::int64_t lo, std::int64_t hi) {
  test_hooks();
  auto& s = *static_cast<Walk*>(state);
  std::int64_t round;
  mssp::unpack(locals, round);
  for (std::int64_t j = lo; j < hi; ++j) {
    s.cells[j] = relaxed_cell(s.cells[j], s.bias, j, round);
    s.total += s.cells[j];
    s.spectrum[(j * 7 + round) % kSpectrumBins] += s.cells[j];
  }
}

inline void settle_slave(void* state, mssp::Buffer&, std::int64_t lo, std::int64_t hi) {
  for (std::int64_t k = lo; k < hi; ++k) settle_total(*static_cast<Walk*>(state), k);
}

inline const mssp::Program& program() {
  static const mssp::Program tables = {
      "walk",
      mssp::state_type<Walk>(),
      {mssp::field<&Walk::limit>("limit"), mssp::field<&Walk::counter>("counter"),
       mssp::field<&Walk::bias>("bias"), mssp::field<&Walk::cells>("cells"),
       mssp::field<&Walk::total>("total"), mssp::field<&Walk::spectrum>("spectrum")},
      {{"advance",
        mssp::BlockKind::Block,
        1,
        {{kLimit, mssp::Mode::Read}, {kBias, mssp::Mode::Read}, {kCounter, mssp::Mode::Read},
         {kBias, mssp::Mode::Write}, {kCounter, mssp::Mode::Write}},
        {{kBias, mssp::Predictor::Stride}, {kCounter, mssp::Predictor::Stride}},
        "walk_sequential.h:45:1",
        &advance_slave},
       {"relax",
        mssp::BlockKind::ParallelFor,
        8,
        {{kCells, mssp::Mode::Read, mssp::Extent::Partitioned},
         {kBias, mssp::Mode::Read},
         {kCells, mssp::Mode::Write, mssp::Extent::Partitioned},
         {kTotal, mssp::Mode::Reduce},
         {kSpectrum, mssp::Mode::Reduce}},
        {{kBias, mssp::Predictor::Stride}},
        "walk_sequential.h:47:1",
        &relax_slave},
       {"settle",
        mssp::BlockKind::SequentialFor,
        1,
        {{kTotal, mssp::Mode::Read},
         {kCells, mssp::Mode::Read, mssp::Extent::Partitioned},
         {kTotal, mssp::Mode::Write}},
        {},
        "walk_sequential.h:55:1",
        &settle_slave}},
      {"walk_sequential.h:44:3 (while)", "walk_sequential.h:56:3 (for)"}};
  return tables;
}

// The program function's locals, and the state it is in.
struct Frame {
  int pc;
  std::int64_t round;
  std::int64_t n;
  std::int64_t k;
};

inline bool loop_condition(const void* state, const void*) {
  const auto& s = *static_cast<const Walk*>(state);
  return s.counter < s.limit;
}

inline bool settle_continues(const void*, const void* frame) {
  const auto& f = *static_cast<const Frame*>(frame);
  return f.k < 4 && f.k < f.n;
}

inline bool step(mssp::Master& m, Walk& s, Frame& f) {
  switch (f.pc) {
    case 0:
      if (!m.wait_for({kCells})) return true;
      f.round = 0;
      f.n = static_cast<std::int64_t>(s.cells.size());
      f.pc = 1;
      return true;
    case 1:
      f.pc = m.branch(0, {kCounter, kLimit}, &loop_condition) ? 2 : 4;
      return true;
    case 2:
      m.issue(kAdvance, mssp::pack());
      f.pc = 3;
      return true;
    case 3:
      m.issue(kRelax, 0, f.n, mssp::pack(f.round));
      ++f.round;
      f.pc = 1;
      return true;
    case 4:
      f.k = 0;
      f.pc = 5;
      return true;
    case 5:
      f.pc = m.branch(1, {}, &settle_continues) ? 6 : 7;
      return true;
    case 6:
      m.issue(kSettle, f.k, f.k + 1, mssp::pack());
      ++f.k;
      f.pc = 5;
      return true;
    default:
      return false;
  }
}

// The translated program function: what the master's call of walk(s) becomes.
inline mssp::Stats walk(Walk& s) { return mssp::run_program<Walk, Frame>(s, &step); }

}  // namespace walk_generated
