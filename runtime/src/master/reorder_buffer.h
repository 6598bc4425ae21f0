// The master's reorder buffer: block instances and predicted branches in program order.
// Entries enter at the tail (in-order issue), finish in any order, and leave from the head
// (in-order commit); a control misprediction drops everything younger than the branch.
#pragma once

#include <algorithm>
#include <cstdint>
#include <string>
#include <deque>
#include <memory>
#include <stdexcept>
#include <vector>

#include "slave/block_output.h"
#include "mssp/buffer.h"
#include "mssp/master.h"
#include "mssp/program.h"

namespace mssp {

enum class EntryKind { Instance, Branch };
// Waiting: in its slot until its inputs are ready and a slave is free; Running: sent;
// Done: its writes came back.
enum class InstanceStatus { Waiting, Running, Done };

struct ConsumedPrediction {
  int field;
  std::vector<std::uint8_t> bytes;  // the value sent instead of the uncommitted one
};

struct Entry {
  std::int64_t sequence = 0;  // program order
  EntryKind kind = EntryKind::Instance;
  std::int64_t occurrence = 0;  // the issue event it came from: chunks of one parallel_for share it

  // Instance
  int block = -1;
  std::int64_t lo = 0, hi = 0;
  std::int64_t leaf = 0;  // iterations per reduction leaf of a sized loop (master/instance_sizing.h), or 0
  std::int64_t chunk = 0;  // iterations per chunk when it may run several chunks (LoopCut::chunk), or 0
  // The slave owning this part of its loop's range (block_is_homed_), or -1: the same part of
  // every such loop of the same length goes to the same slave, so the rows one writes are
  // where the next reads.
  int home = -1;
  Buffer locals;
  // The block's accesses with the offsets of this issue (Access::offsets_at_issue resolved):
  // what every range of this instance is computed from on the master.
  std::shared_ptr<const std::vector<Access>> accesses;
  InstanceStatus status = InstanceStatus::Waiting;
  // The master's readiness epoch when this waiting instance was last found not ready: until
  // something commits or is squashed, it stays not ready and is not examined again.
  std::int64_t unready_at_epoch = -1;
  // Sequence of an older entry this one cannot go before (it writes an input no guess may
  // replace): not examined again while that one is in the buffer, or 0. With hundreds of
  // entries for a big cluster, re-examining every waiting one at every commit was quadratic.
  std::int64_t waits_for = 0;
  std::int64_t waits_for_sending = 0;  // likewise until that one is sent (KeptRows::wait_for_writers), or 0
  int slave = -1;       // index of the slave it runs on
  std::int64_t run = 0; // id of the current run; results of older runs are discarded
  std::vector<ConsumedPrediction> predictions;
  Buffer result;
  CapturedOutput printed;  // what the run printed on its slave
  double issued_at = 0, sent_at = 0, done_at = 0, slave_seconds = 0;
  std::int64_t bytes_sent = 0;

  // Branch
  int site = -1;
  Condition condition = nullptr;
  std::vector<int> fields_read;  // the condition's: resolved only once they are committed
  bool predicted_outcome = false;
  std::vector<std::uint8_t> restart_frame;   // the frame when the step that branched began
  std::vector<std::uint8_t> condition_frame; // the frame at the branch, for the condition
};

class ReorderBuffer {
 public:
  explicit ReorderBuffer(std::size_t capacity) : capacity_(capacity) {}

  bool full() const { return entries_.size() >= capacity_; }
  bool empty() const { return entries_.empty(); }
  std::size_t size() const { return entries_.size(); }

  Entry& push(Entry entry) {
    if (full()) throw std::logic_error("reorder buffer: push into a full buffer");
    entry.sequence = next_sequence_++;
    entries_.push_back(std::move(entry));
    return entries_.back();
  }
  Entry& head() { return entries_.front(); }
  // Whether the entry of this sequence is still here (entries are in sequence order).
  bool holds(std::int64_t sequence) const { return find(sequence) != entries_.end(); }
  void pop_head() { entries_.pop_front(); }
  // Whether the instance of this sequence is here and not sent yet.
  bool waiting(std::int64_t sequence) const {
    const auto it = find(sequence);
    return it != entries_.end() && it->kind == EntryKind::Instance && it->status == InstanceStatus::Waiting;
  }
  // Takes out a branch whose guess was checked before it reached the head, and was right.
  void erase_confirmed_branch(std::int64_t sequence) {
    const auto it = find(sequence);
    if (it == entries_.end() || it->kind != EntryKind::Branch)
      throw std::logic_error("reorder buffer: no branch " + std::to_string(sequence) + " to take out");
    entries_.erase(it);
  }

  // The oldest instance older than `entry` with an access to `field` for which
  // matches(access, instance) holds, or 0: what every "older ..." query scans.
  template <class Matches>
  std::int64_t oldest_older_access(const Entry& entry, int field, Matches matches) const {
    for (auto it = entries_.begin(); it != entries_.end() && it->sequence < entry.sequence; ++it) {
      if (it->kind != EntryKind::Instance) continue;
      for (const Access& a : *it->accesses)
        if (a.field == field && matches(a, *it)) return it->sequence;
    }
    return 0;
  }

  // Whether nothing can squash the instance any more, so that its run ends with the rows it
  // writes: it was sent, it consumed no guess, and no predicted branch is older than it (a
  // branch stays here until it resolves, and what enters later is younger). Younger instances
  // may then read its rows as its slave leaves them, and rewrite rows it reads once it has them
  // (master/kept_rows.h).
  bool settled(const Entry& instance) const {
    if (instance.kind != EntryKind::Instance || instance.status == InstanceStatus::Waiting ||
        !instance.predictions.empty())
      return false;
    for (auto it = entries_.begin(); it != entries_.end() && it->sequence < instance.sequence; ++it)
      if (it->kind == EntryKind::Branch) return false;
    return true;
  }

  // Removes every entry younger than `sequence`, returning them oldest first.
  std::vector<Entry> drop_younger_than(std::int64_t sequence) {
    std::vector<Entry> dropped;
    while (!entries_.empty() && entries_.back().sequence > sequence) {
      dropped.push_back(std::move(entries_.back()));
      entries_.pop_back();
    }
    return {std::make_move_iterator(dropped.rbegin()), std::make_move_iterator(dropped.rend())};
  }

  std::deque<Entry>::iterator begin() { return entries_.begin(); }
  std::deque<Entry>::iterator end() { return entries_.end(); }
  std::deque<Entry>::const_iterator begin() const { return entries_.begin(); }
  std::deque<Entry>::const_iterator end() const { return entries_.end(); }

 private:
  // The entry of this sequence, or end() (entries are in sequence order).
  std::deque<Entry>::const_iterator find(std::int64_t sequence) const {
    const auto it = std::lower_bound(entries_.begin(), entries_.end(), sequence,
                                     [](const Entry& e, std::int64_t s) { return e.sequence < s; });
    return it != entries_.end() && it->sequence == sequence ? it : entries_.end();
  }

  std::size_t capacity_;
  std::int64_t next_sequence_ = 1;
  std::deque<Entry> entries_;
};

}  // namespace mssp
