// The benchmark program of the runtime, as msspc would emit it: a chain of dependent blocks
// (issue-to-commit latency; with speculate(token: stride) the chain is predicted, which shows
// what value speculation buys), and a parallel_for of independent instances that each read a
// large read-only field and burn a fixed amount of computation (throughput, bytes with and
// without the version cache).
//
// The sequential original:
//   #pragma mssp state
//   struct Bench { int64_t work, token; int predicted; vector<double> geometry, out; };
//   #pragma mssp program
//   void bench(Bench& s) {
//     for (int64_t i = 0; i < chain; ++i)
//       if (!s.predicted)
//   #pragma mssp block step
//         { burn(s.work); s.token += 1; }
//       else
//   #pragma mssp block predicted_step speculate(token: stride)
//         { burn(s.work); s.token += 1; }
//   #pragma mssp parallel_for work chunk(1)
//     for (int64_t i = 0; i < count; ++i) s.out[i] = burn(s.work) + s.geometry.size();
//   }
#pragma once

#include <cstdint>
#include <vector>

#include "mssp/mssp.h"

namespace block_cost {

struct Bench {
  std::int64_t work = 0;  // iterations of burn() per instance
  std::int64_t token = 0;
  int predicted = 0;      // the chain uses predicted_step
  std::vector<double> geometry;
  std::vector<double> out;
};

enum FieldId : int { kWork, kToken, kPredicted, kGeometry, kOut };
enum BlockId : int { kStep, kBurn, kPredictedStep };

// A fixed amount of computation, so a slave that loses its core takes longer.
inline double burn(std::int64_t iterations) {
  volatile double x = 1.0;
  for (std::int64_t i = 0; i < iterations; ++i) x = x * 1.0000001 + 1e-9;
  return x;
}

inline void step_slave(void* state, mssp::Buffer&, std::int64_t, std::int64_t) {
  auto& s = *static_cast<Bench*>(state);
  burn(s.work);
  s.token += 1;
}

inline void burn_slave(void* state, mssp::Buffer&, std::int64_t lo, std::int64_t hi) {
  auto& s = *static_cast<Bench*>(state);
  for (std::int64_t i = lo; i < hi; ++i) s.out[i] = burn(s.work) + static_cast<double>(s.geometry.size());
}

inline const mssp::Program& program() {
  static const mssp::Program tables = {
      "block_cost",
      mssp::state_type<Bench>(),
      {mssp::field<&Bench::work>("work"), mssp::field<&Bench::token>("token"),
       mssp::field<&Bench::predicted>("predicted"), mssp::field<&Bench::geometry>("geometry"),
       mssp::field<&Bench::out>("out")},
      {{"step",
        mssp::BlockKind::Block,
        1,
        {{kWork, mssp::Mode::Read}, {kToken, mssp::Mode::Read}, {kToken, mssp::Mode::Write}},
        {},
        "block_cost_program.h:16:1",
        &step_slave},
       {"work",
        mssp::BlockKind::ParallelFor,
        1,
        {{kWork, mssp::Mode::Read},
         {kGeometry, mssp::Mode::Read},
         {kOut, mssp::Mode::Write, mssp::Extent::Partitioned}},
        {},
        "block_cost_program.h:21:1",
        &burn_slave},
       {"predicted_step",
        mssp::BlockKind::Block,
        1,
        {{kWork, mssp::Mode::Read}, {kToken, mssp::Mode::Read}, {kToken, mssp::Mode::Write}},
        {{kToken, mssp::Predictor::Stride}},
        "block_cost_program.h:19:1",
        &step_slave}},
      {"block_cost_program.h:14:5 (for)"}};
  return tables;
}

struct Frame {
  int pc;
  int predicted;
  std::int64_t i, chain, count;
};

inline bool chain_continues(const void*, const void* frame) {
  const auto& f = *static_cast<const Frame*>(frame);
  return f.i < f.chain;
}

// The loop bounds come in as the state's token (chain length) and out.size() (count).
inline bool step(mssp::Master& m, Bench& s, Frame& f) {
  switch (f.pc) {
    case 0:
      if (!m.wait_for({kToken, kOut, kPredicted})) return true;
      f.i = 0;
      f.predicted = s.predicted;
      f.chain = s.token;
      f.count = static_cast<std::int64_t>(s.out.size());
      f.pc = 1;
      return true;
    case 1:
      f.pc = m.branch(0, {}, &chain_continues) ? 2 : 3;
      return true;
    case 2:
      m.issue(f.predicted ? kPredictedStep : kStep, mssp::pack());
      ++f.i;
      f.pc = 1;
      return true;
    case 3:
      m.issue(kBurn, 0, f.count, mssp::pack());
      f.pc = 4;
      return true;
    default:
      return false;
  }
}

}  // namespace block_cost
