#include "report/trace_recorder.h"

#include <nlohmann/json.hpp>

namespace mssp {

std::string TraceRecorder::json() const {
  nlohmann::json events = nlohmann::json::array();
  events.push_back({{"name", "process_name"}, {"ph", "M"}, {"pid", 0}, {"args", {{"name", "mssp slaves"}}}});
  events.push_back({{"name", "thread_name"}, {"ph", "M"}, {"pid", 0}, {"tid", 0}, {"args", {{"name", "master"}}}});
  for (const Mark& m : marks_)
    events.push_back({{"name", m.what}, {"ph", "i"}, {"s", "t"}, {"pid", 0}, {"tid", 0}, {"ts", m.seconds * 1e6}});
  for (int rank : slave_ranks_)
    events.push_back({{"name", "thread_name"},
                      {"ph", "M"},
                      {"pid", 0},
                      {"tid", rank},
                      {"args", {{"name", "slave rank " + std::to_string(rank)}}}});
  for (const TraceSlice& s : slices_) {
    events.push_back({{"name", s.name},
                      {"cat", s.outcome},
                      {"ph", "X"},
                      {"pid", 0},
                      {"tid", s.slave_rank},
                      {"ts", s.start_seconds * 1e6},
                      {"dur", (s.end_seconds - s.start_seconds) * 1e6},
                      {"args",
                       {{"outcome", s.outcome},
                        {"predicted", s.predicted},
                        {"sequence", s.sequence},
                        {"issued_us", s.issued_seconds * 1e6},
                        {"ended_us", s.ended_seconds * 1e6},
                        {"slave_run_us", s.slave_seconds * 1e6},
                        {"bytes_sent", s.bytes_sent},
                        {"bytes_received", s.bytes_received}}}});
  }
  return nlohmann::json{{"traceEvents", events}, {"displayTimeUnit", "ms"}}.dump(1) + "\n";
}

}  // namespace mssp
