// MSSP_TRACE=FILE: a Chrome/Perfetto trace (open it in chrome://tracing or ui.perfetto.dev).
// One row per slave; one slice per run of an instance, from its send to its result, named
// after the block and its range, with how it ended (committed or squashed) and its bytes.
// A "master" row marks each misprediction (value or branch) at the moment it was found.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace mssp {

struct TraceSlice {
  std::string name;
  int slave_rank;
  double start_seconds, end_seconds;   // on the master's clock, since the runtime started
  double issued_seconds;               // when it entered the reorder buffer
  double ended_seconds;                // when it committed or was squashed
  const char* outcome;                 // "committed" or "squashed"
  bool predicted;
  std::int64_t sequence, bytes_sent, bytes_received;
  double slave_seconds;                // time the slave spent in the block
};

class TraceRecorder {
 public:
  void add(TraceSlice slice) { slices_.push_back(std::move(slice)); }
  void note_slave(int rank) { slave_ranks_.push_back(rank); }
  void mark(std::string what, double seconds) { marks_.push_back({std::move(what), seconds}); }
  // The trace file's text (the master writes it when it ends: report/output_file.h).
  std::string json() const;

 private:
  struct Mark {
    std::string what;
    double seconds;
  };
  std::vector<TraceSlice> slices_;
  std::vector<Mark> marks_;
  std::vector<int> slave_ranks_;
};

}  // namespace mssp
