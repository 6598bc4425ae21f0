#include "slave/slave_loop.h"

#include <pthread.h>
#include <signal.h>
#include <sys/sysinfo.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <cstdio>
#include <deque>
#include <map>
#include <memory>
#include <thread>

#include "process/config.h"
#include "versions/field_generation.h"
#include "process/idle_waiter.h"
#include "process/startup_watch.h"
#include "wire/instance_access.h"
#include "partials/kept_partials.h"
#include "wire/mpi_channel.h"
#include "slave/block_output.h"
#include "wire/protocol.h"
#include "wire/wire_messages.h"
#include "wire/simulated_mpi.h"

namespace mssp {
namespace {

constexpr int kMaster = 0;
constexpr const char* kHeartbeatThreadName = "mssp-heartbeat";  // tests/faults waits for it
// Open MPI's eager limit counts its own header too (16 bytes in ob1): a margin for it.
constexpr std::size_t kEagerHeaderBytes = 64;

// While a block runs, tells the master that this slave is alive, every heartbeat period (a
// quarter of MSSP_SLAVE_TIMEOUT, at most 1 s: process/config.h), not on simulated MPI, where a slave is
// never lost and a second thread may not call MPI. And ends this slave when its master, on the
// same node, is gone: a launcher that keeps the other ranks running when one is lost
// (master/recovery.h) would keep the slaves waiting for it for ever.
class Heartbeat {
 public:
  Heartbeat() : period_(Config::from_environment().heartbeat_period()) {
    if constexpr (!kSimulatedMpi) {
      thread_ = std::thread([this] { beat(); });
      // Its name (top -H, gdb, /proc/PID/task/*/comm) says that this slave has said hello.
      pthread_setname_np(thread_.native_handle(), kHeartbeatThreadName);
    }
  }
  ~Heartbeat() {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      stopping_ = true;
    }
    wake_.notify_all();
    if (thread_.joinable()) thread_.join();
  }
  void set_busy(bool busy) { busy_ = busy; }
  // pid 0: no more.
  void watch_master(int pid, int my_rank) {
    rank_ = my_rank;
    master_pid_ = pid;
  }

 private:
  void beat() {
    MpiChannel channel;
    std::unique_lock<std::mutex> lock(mutex_);
    while (!wake_.wait_for(lock, period_, [this] { return stopping_; })) {
      const int master = master_pid_;
      if (master > 0 && kill(master, 0) != 0 && errno == ESRCH) {
        std::fprintf(stderr, "mssp: slave rank %d: the master (rank 0, pid %d) is gone; the slave ends\n", rank_.load(),
                     master);
        std::fflush(stderr);
        make_launcher_fail();
        std::_Exit(kMasterGoneStatus);
      }
      if (!busy_) continue;
      channel.send(kMaster, kHeartbeat, Buffer());
      channel.flush();
    }
  }
  const std::chrono::microseconds period_;
  std::mutex mutex_;
  std::condition_variable wake_;
  bool stopping_ = false;
  std::atomic<bool> busy_{false};
  std::atomic<int> master_pid_{0};  // 0: not known, or on another node
  std::atomic<int> rank_{0};
  std::thread thread_;
  static constexpr int kMasterGoneStatus = 3;
};

// Memory and swap of this node: no field of the master's can need more here.
std::uint64_t node_memory_bytes() {
  struct sysinfo info {};
  if (sysinfo(&info) != 0) return UINT64_MAX;
  return (static_cast<std::uint64_t>(info.totalram) + info.totalswap) * info.mem_unit;
}

class Slave {
 public:
  explicit Slave(const Program& program)
      : program_(program),
        read_whole_(fields_read_whole(program)),
        state_(program.state.create(), program.state.destroy),
        scratch_(program.state.create(), program.state.destroy),
        partials_([this](int field, Buffer& into, Buffer& from) {
          return add_partials(field_at(program_, field), scratch_.get(), into, from);
        }) {}

  // An order about kept partials from the master, or a Partial from another slave: what
  // becomes ready to leave.
  std::vector<KeptPartials::Outgoing> partial_message(int tag, Buffer& body) {
    std::vector<KeptPartials::Outgoing> out;
    if (tag == kMerge) {
      const auto m = get_message<MergeOrder>(body);
      field_at(program_, m.field);  // checks the id
      out = partials_.merge(m.field, m.into, m.step, m.from, m.from_here != 0);
    } else if (tag == kSend) {
      const auto m = get_message<SendOrder>(body);
      field_at(program_, m.field);
      out = partials_.send(m.field, m.run, m.to_rank, m.into, m.step);
    } else if (tag == kGiveBack) {
      const auto m = get_message<GiveBackOrder>(body);
      field_at(program_, m.field);
      out = partials_.give_back(m.field, m.run);
    } else {  // kPartial
      const auto m = get_message<PartialHeader>(body);
      field_at(program_, m.field);
      out = partials_.contribution(m.field, m.into, m.step, get_bytes(body));
    }
    if (body.remaining() != 0) throw ProtocolError("partial-sum message has trailing bytes");
    return out;
  }
  void drop_partials(Buffer& body) { partials_.drop(get_message<DropOrder>(body).run); }
  // The program function's run was lost: the rows and partials kept for its runs go. The copy
  // of the state stays; the master's version cache starts empty and sends what a run lacks.
  void reset() {
    partials_.clear();
    peer_rows_.clear();
  }

  // `updated(run)`: called once the run's updates and peer rows are in the state, before the
  // block runs (what this slave relays down a broadcast tree leaves then).
  template <class Updated>
  Buffer run(Buffer& message, Heartbeat& heartbeat, Updated updated) {
    RunMessage header = get_message<RunMessage>(message);
    run_ = header.run;
    const BlockInfo& block = block_at(program_, header.block);
    const std::int64_t lo = header.lo, hi = header.hi;
    Buffer& locals = header.locals;
    const std::vector<Access> accesses = decode_halos(block.accesses, header.halos);
    keep_partials_ = header.keep_partials != 0;
    leaf_ = header.leaf;
    if (leaf_ < 0) throw ProtocolError("negative reduction leaf");
    chunk_ = header.chunk;
    if (chunk_ < 0 || (chunk_ > 0 && leaf_ > 0)) throw ProtocolError("bad chunk length in a run");
    keep_rows_ = header.keep_rows != 0;
    apply_updates(message);
    if (message.remaining() != 0) throw ProtocolError("run message has trailing bytes");
    load_peer_rows(run_, header.rows_from_peers);
    updated(run_);
    heartbeat.set_busy(true);
    printed_.begin();
    const auto started = std::chrono::steady_clock::now();
    const bool reduces = std::any_of(block.accesses.begin(), block.accesses.end(),
                                     [](const Access& a) { return a.mode == Mode::Reduce; });
    chunk_partials_.clear();
    if (reduces && leaf_ > 0 && hi - lo > leaf_) {
      run_leaves(block, locals, lo, hi);
    } else if (reduces && chunk_ > 0 && hi - lo > chunk_) {
      run_chunks(block, locals, lo, hi);
    } else {
      zero_reduced(block);  // the block adds into zero: its partial sum
      block.run(state_.get(), locals, lo, hi);
    }
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    heartbeat.set_busy(false);
    return result(accesses, lo, hi, seconds, printed_.take());
  }

  std::int64_t current_run() const { return run_; }
  // After a block threw: its output goes to the slave's own stderr and stdout again.
  void stop_capturing() { printed_.abandon(); }

  // A Forward order: the Rows message for the slave it names, from this slave's copy as it is
  // now (once the order's after_run has started: the caller waits for it).
  Buffer forwarded(const ForwardOrder& order) {
    const RowsHeader& header = order.rows;
    const FieldInfo& field = field_at(program_, header.field);
    check_rows(field, header.lo, header.hi, "forward");
    Buffer rows;
    put_message(rows, header);
    put_bytes_in_place(rows, [&](Buffer& data) { field.save_range(state_.get(), header.lo, header.hi, data); });
    return rows;
  }
  // Rows from another slave, kept until the run they are for starts.
  void receive_rows(Buffer& body) {
    auto header = get_message<RowsHeader>(body);
    field_at(program_, header.field);  // checks the id
    peer_rows_[header.run].push_back({header, get_bytes(body)});
    if (body.remaining() != 0) throw ProtocolError("rows message has trailing bytes");
  }
  // The master swapped two fields; every run it sent before has ended here.
  void swap(const SwapOrder& order) {
    const FieldInfo& first = field_at(program_, order.first);
    const FieldInfo& second = field_at(program_, order.second);
    if (!first.swap_values || first.swap_values != second.swap_values)
      throw ProtocolError(std::string("swap of fields '") + first.name + "' and '" + second.name + "' of different types");
    first.swap_values(first.address(state_.get()), second.address(state_.get()));
    bump_field_generation(order.first);
    bump_field_generation(order.second);
  }
  // Whether a Run may start: every Rows message it waits for is in.
  bool can_start(Message& run_message) {
    if (run_message.tag != kRun) return true;
    const RunMessage header = run_header(run_message);
    const auto arrived = peer_rows_.find(header.run);
    return header.rows_from_peers == (arrived == peer_rows_.end() ? 0 : arrived->second.size());
  }
  static RunMessage run_header(Message& run_message) {
    const auto header = get_message<RunMessage>(run_message.body);
    run_message.body.rewind();
    return header;
  }

  // The kept rows the master asks back (a Fetch): what this slave's copy holds now.
  Buffer fetched(Buffer& request) {
    const auto count = request.get<std::uint32_t>();
    Buffer reply;
    reply.put(count);
    for (std::uint32_t i = 0; i < count; ++i) {
      const auto rows = get_message<RowRange>(request);
      const FieldInfo& f = field_at(program_, rows.field);
      check_rows(f, rows.lo, rows.hi, "fetch");
      put_message(reply, rows);
      put_bytes_in_place(reply, [&](Buffer& data) { f.save_range(state_.get(), rows.lo, rows.hi, data); });
    }
    if (request.remaining() != 0) throw ProtocolError("fetch message has trailing bytes");
    return reply;
  }

 private:
  void check_rows(const FieldInfo& f, std::int64_t lo, std::int64_t hi, const char* what) const {
    if (lo < 0 || lo > hi || hi > f.size(state_.get()))
      throw ProtocolError(std::string(what) + " of rows outside field '" + f.name + "'");
  }

  // After the run's updates (a vector's length first): the rows other slaves sent for it.
  void load_peer_rows(std::int64_t run, std::uint32_t expected) {
    const auto arrived = peer_rows_.find(run);
    if (expected == 0 && arrived == peer_rows_.end()) return;
    if (arrived == peer_rows_.end() || arrived->second.size() != expected)
      throw ProtocolError("run " + std::to_string(run) + " started without the rows other slaves send it");
    for (PeerRows& rows : arrived->second) {
      const FieldInfo& f = field_at(program_, rows.header.field);
      load_checked_range(f, state_.get(), rows.header.lo, rows.header.hi, rows.bytes);
      if (rows.bytes.remaining() != 0) throw ProtocolError("rows message has trailing bytes");
      bump_field_generation(rows.header.field);
    }
    peer_rows_.erase(arrived);
  }

  void zero_reduced(const BlockInfo& block) {
    for (const Access& a : block.accesses) {
      if (a.mode != Mode::Reduce) continue;
      const FieldInfo& f = field_at(program_, a.field);
      if (!f.zero) throw ProtocolError(std::string("reduce on field '") + f.name + "', which is not reducible");
      f.zero(state_.get());
    }
  }

  // An instance of a sized loop covers an aligned run of 2^k leaves (master/instance_sizing.h): each
  // leaf adds into zeroed partials of its own, and they merge as the master's ReductionTree
  // merges one-leaf instances, so the sum has the same bits however the loop was cut.
  void run_leaves(const BlockInfo& block, Buffer& locals, std::int64_t lo, std::int64_t hi) {
    std::vector<const FieldInfo*> reduced;  // in the block's order
    for (const Access& a : block.accesses)
      if (a.mode == Mode::Reduce) reduced.push_back(&program_.fields[a.field]);
    struct Subtree {
      std::vector<Buffer> partials;  // one per reduced field
      std::int64_t leaves = 1;
    };
    // A subtree's buffers are used again once it is merged: a leaf of a big loop runs for
    // microseconds, and allocating its partials had tripled a copy loop's time.
    std::vector<Subtree> subtrees, spare;
    auto merge_top_two = [&] {
      Subtree& right = subtrees.back();
      Subtree& left = subtrees[subtrees.size() - 2];
      for (std::size_t k = 0; k < reduced.size(); ++k) {
        left.partials[k].rewind();
        right.partials[k].rewind();
        add_partials_into(*reduced[k], scratch_.get(), left.partials[k], right.partials[k]);
      }
      left.leaves += right.leaves;
      spare.push_back(std::move(right));
      subtrees.pop_back();
    };
    for (std::int64_t first = lo; first < hi; first += leaf_) {
      if (spare.empty()) spare.emplace_back();
      subtrees.push_back(std::move(spare.back()));
      spare.pop_back();
      subtrees.back().leaves = 1;
      run_into_partials(block, locals, first, std::min(hi, first + leaf_), subtrees.back().partials);
      while (subtrees.size() >= 2 && subtrees[subtrees.size() - 2].leaves == subtrees.back().leaves) merge_top_two();
    }
    // The loop's last instance may leave a forest: folded from the right, as the master's
    // tree folds what is left at the loop's end.
    while (subtrees.size() >= 2) merge_top_two();
    for (std::size_t k = 0; k < reduced.size(); ++k) {
      subtrees.front().partials[k].rewind();
      reduced[k]->load(state_.get(), subtrees.front().partials[k]);
    }
  }

  // A run of several chunk() chunks: each adds into zeroed partials of its own, which go back
  // one by one, so the master adds them in chunk order exactly as if each chunk had been an
  // instance of its own.
  void run_chunks(const BlockInfo& block, Buffer& locals, std::int64_t lo, std::int64_t hi) {
    for (std::int64_t first = lo; first < hi; first += chunk_) {
      chunk_partials_.emplace_back();
      run_into_partials(block, locals, first, std::min(hi, first + chunk_), chunk_partials_.back());
    }
  }

  // Runs [first, last) into zeroed reduced fields and saves them into `partials`, one per
  // reduced field in the block's order (their storage reused).
  void run_into_partials(const BlockInfo& block, Buffer& locals, std::int64_t first, std::int64_t last,
                         std::vector<Buffer>& partials) {
    zero_reduced(block);
    locals.rewind();
    block.run(state_.get(), locals, first, last);
    std::size_t k = 0;
    for (const Access& a : block.accesses) {
      if (a.mode != Mode::Reduce) continue;
      if (k == partials.size()) partials.emplace_back();
      partials[k].clear();
      field_at(program_, a.field).save(state_.get(), partials[k]);
      ++k;
    }
  }

  void apply_updates(Buffer& message) {
    const auto count = message.get<std::uint32_t>();
    for (std::uint32_t i = 0; i < count; ++i) {
      const auto update = get_record<UpdateKind>(message);
      const FieldInfo& f = field_at(program_, update.field);
      if (update.kind == UpdateKind::Resize) {
        resize_checked(f, state_.get(), update.a, memory_bytes_);
        bump_field_generation(update.field);
        continue;
      }
      get_bytes_in_place(message, f, [&](Buffer& data) {
        if (update.kind == UpdateKind::Whole) {
          f.load(state_.get(), data);
        } else if (update.kind == UpdateKind::Range) {
          load_checked_range(f, state_.get(), update.a, update.b, data);
        } else {
          throw ProtocolError("unknown update kind " + std::to_string(static_cast<int>(update.kind)));
        }
      });
      bump_field_generation(update.field);
    }
  }

  // `accesses`: the block's, with this halos (the rows its partitioned writes cover).
  Buffer result(const std::vector<Access>& accesses, std::int64_t lo, std::int64_t hi, double seconds, CapturedOutput printed) {
    Buffer message;
    put_message(message, ResultMessage{run_, seconds, std::move(printed.out), std::move(printed.err),
                                       std::move(printed.progress)});
    const auto writes = std::count_if(accesses.begin(), accesses.end(),
                                      [](const Access& a) { return a.mode != Mode::Read; });
    const auto reduces = std::count_if(accesses.begin(), accesses.end(),
                                       [](const Access& a) { return a.mode == Mode::Reduce; });
    const auto extra_partials = chunk_partials_.empty() ? 0 : reduces * (chunk_partials_.size() - 1);
    message.put(static_cast<std::uint32_t>(writes + extra_partials));
    std::size_t reduced = 0;  // index of the reduce access among the block's
    for (const Access& a : accesses) {
      if (a.mode == Mode::Read) continue;
      const FieldInfo& f = field_at(program_, a.field);
      if (a.mode == Mode::Reduce && !chunk_partials_.empty()) {
        for (std::vector<Buffer>& partials : chunk_partials_) {
          put_record(message, FieldRecord<WriteKind>{a.field, WriteKind::Partial, 0, f.size(state_.get())});
          put_bytes(message, partials[reduced]);
        }
        ++reduced;
        bump_field_generation(a.field);
        continue;
      }
      if (a.mode == Mode::Reduce) ++reduced;
      const std::int64_t size = f.size(state_.get());
      WriteKind kind;
      ElementRange range{0, size};
      if (a.mode == Mode::Reduce) {
        Buffer partial;
        f.save(state_.get(), partial);
        // A loop cut into leaves adds every partial in its tree's order, whatever its size.
        if (partial.size() < kTreePartialBytes && leaf_ == 0) {
          kind = WriteKind::Partial;
        } else if (keep_partials_) {
          partials_.keep(a.field, run_, std::move(partial));
          kind = WriteKind::KeptPartial;
        } else {
          kind = WriteKind::TreePartial;
        }
      } else if (a.extent == Extent::Whole || f.shape == FieldShape::Whole) {
        kind = WriteKind::Whole;
      } else {
        range = access_range(a, lo, hi, size);
        const bool kept = f.residence == Residence::Slaves || (keep_rows_ && !read_whole_[a.field]);
        kind = kept ? WriteKind::Kept : WriteKind::Range;
      }
      put_record(message, FieldRecord<WriteKind>{a.field, kind, range.first, range.second});
      put_bytes_in_place(message, [&](Buffer& data) {
        if (kind == WriteKind::Range) {
          f.save_range(state_.get(), range.first, range.second, data);
        } else if (kind != WriteKind::Kept && kind != WriteKind::KeptPartial) {
          f.save(state_.get(), data);
        }
      });
      bump_field_generation(a.field);
    }
    return message;
  }

  const Program& program_;
  const std::vector<bool> read_whole_;  // [field]: fields_read_whole(program_)
  const std::uint64_t memory_bytes_ = node_memory_bytes();  // what no Resize may exceed
  std::unique_ptr<void, void (*)(void*)> state_;
  // Merges add in a state of their own: the slave's copy of a field must stay what the
  // master's version cache believes it is.
  std::unique_ptr<void, void (*)(void*)> scratch_;
  KeptPartials partials_;
  std::int64_t run_ = 0;
  bool keep_partials_ = false;  // the master's choice for the current run
  std::int64_t leaf_ = 0;       // the current run's iterations per reduction leaf; 0: one partial
  std::int64_t chunk_ = 0;      // iterations per chunk of a run of chunks; 0: one partial
  BlockOutput printed_;         // what the current run prints
  std::vector<std::vector<Buffer>> chunk_partials_;  // [chunk][reduce access] of run_chunks
  bool keep_rows_ = false;      // the current run's partitioned writes stay here (MSSP_RESIDENCE=owner)
  struct PeerRows {
    RowsHeader header;
    Buffer bytes;
  };
  std::map<std::int64_t, std::vector<PeerRows>> peer_rows_;  // run -> rows other slaves sent for it
};

}  // namespace

int serve_as_slave(const Program& program, const ProcessWorld& world) {
  MpiChannel channel;
  Buffer hello;
  put_message(hello, HelloMessage{static_cast<std::int32_t>(getpid()), fingerprint(program), world.host});
  channel.send(kMaster, kHello, std::move(hello));

  Slave slave(program);
  Heartbeat heartbeat;
  IdleWaiter waiter(world.idle_policy);
  // Partial sums to other slaves go out on a channel of their own: they may wait for a busy
  // receiver, and flushing what goes to the master must not wait for them.
  MpiChannel peers;
  auto send_partials = [&](std::vector<KeptPartials::Outgoing> out) {
    for (KeptPartials::Outgoing& o : out) {
      GatheredBody body;
      if (o.to_rank >= 0) {
        put_message(body.own(), PartialHeader{o.field, o.into, o.step});
      } else {
        put_message(body.own(), GivenHeader{o.field, o.into});
      }
      body.put_shared_bytes(std::make_shared<const Buffer>(std::move(o.bytes)));
      if (o.to_rank >= 0) {
        peers.send(o.to_rank, kPartial, std::move(body));
      } else {
        channel.send(kMaster, kGiven, std::move(body));
        channel.flush();  // the master waits for it
      }
    }
  };
  // Rows for other slaves go on a channel of their own too; each one sent is a Forwarded to
  // the master, which judges this slave by its silence until then (the slave waiting for the
  // rows counts as busy and cannot be judged).
  MpiChannel rows_out;
  std::size_t rows_unreported = 0;
  // Sends of a lost run of the program function (master/recovery.h) to slaves that are left:
  // they complete here, and nobody waits for them.
  MpiChannel lost_run_sends;
  // On simulated MPI a send always ends, and a slave with nothing to do blocks until a message
  // comes, where it would never see its rows go: each is reported as it leaves (else the master,
  // waiting for the word, and the relay, waiting for a message, wait for ever: the office's
  // last pass on 128 simulated slaves).
  auto report_rows_sent = [&] {
    rows_out.progress();
    const std::size_t in_flight = kSimulatedMpi ? 0 : rows_out.sends_in_flight();
    for (; rows_unreported > in_flight; --rows_unreported) channel.send(kMaster, kForwarded, Buffer());
  };
  // Forwards of a field this slave relays down a broadcast tree wait for the queued run that
  // brings it here (ForwardOrder::after_run), and rows a queued run writes for the run that
  // writes them (after_run_ends): run -> orders.
  std::map<std::int64_t, std::vector<ForwardOrder>> forwards_after;
  std::map<std::int64_t, std::vector<ForwardOrder>> forwards_after_end;
  auto forward = [&](const ForwardOrder& order) {
    rows_out.send(order.to_rank, kRows, slave.forwarded(order));
    ++rows_unreported;
    report_rows_sent();
  };
  auto forward_waiting = [&](std::map<std::int64_t, std::vector<ForwardOrder>>& waiting_for, std::int64_t run) {
    const auto waiting = waiting_for.find(run);
    if (waiting == waiting_for.end()) return;
    for (const ForwardOrder& order : waiting->second) forward(order);
    waiting_for.erase(waiting);
  };
  auto run_updated = [&](std::int64_t run) { forward_waiting(forwards_after, run); };
  auto partial_traffic = [](const Message& m) {
    return m.tag == kMerge || m.tag == kSend || m.tag == kGiveBack || m.tag == kPartial;
  };
  // Everything the master sends is handled in order, but partial-sum traffic and forwards of
  // kept rows at once: a merge queued behind a block would wait the block's whole run, and the
  // sum the master waits for at the end of the loop with it; rows another slave waits for are
  // committed here already (no writer of kept rows goes while an older reader is in flight).
  std::deque<Message> in_order;
  int status = 0;
  for (;;) {
    try {
      while (auto message = channel.try_receive()) {
        waiter.progressed();
        if (message->source != kMaster && message->tag != kPartial && message->tag != kRows)
          throw ProtocolError("unexpected message tag " + std::to_string(message->tag) + " from rank " +
                              std::to_string(message->source));
        if (partial_traffic(*message)) {
          send_partials(slave.partial_message(message->tag, message->body));
        } else if (message->tag == kRows) {
          slave.receive_rows(message->body);
        } else if (message->tag == kWelcome) {
          const auto welcome = get_message<WelcomeMessage>(message->body);
          startup_over();  // the heartbeat thread watches the master from here on
          if (welcome.host == world.host) heartbeat.watch_master(welcome.pid, world.rank);
        } else if (message->tag == kReset) {
          const auto reset = get_message<ResetOrder>(message->body);
          note_lost_rank();
          in_order.clear();
          forwards_after.clear();  // relays after runs that will never come
          forwards_after_end.clear();
          slave.reset();
          for (MpiChannel* sends : {&peers, &rows_out}) {
            sends->abandon_sends_to(reset.lost_rank);
            lost_run_sends.adopt_sends_of(*sends);
          }
          channel.abandon_receives_from(reset.lost_rank);  // what it began to send will not end
          rows_unreported = 0;
          Buffer done;
          put_message(done, ResetDone{reset.epoch});
          channel.send(kMaster, kResetDone, std::move(done));
          channel.progress();
        } else if (message->tag == kSwap) {
          slave.swap(get_message<SwapOrder>(message->body));
        } else if (message->tag == kForward) {
          const auto order = get_message<ForwardOrder>(message->body);
          if (message->body.remaining() != 0) throw ProtocolError("forward order has trailing bytes");
          const bool queued = std::any_of(in_order.begin(), in_order.end(), [&](Message& m) {
            return m.tag == kRun && Slave::run_header(m).run == order.after_run;
          });
          if (queued) {
            (order.after_run_ends ? forwards_after_end : forwards_after)[order.after_run].push_back(order);
          } else {  // ran already (or 0): the rows are here as it left them
            forward(order);
          }
        } else {
          in_order.push_back(std::move(*message));
        }
      }
      // A run waiting for rows from another slave counts as busy: the master must not take the
      // wait for silence.
      const bool waiting_for_rows = !in_order.empty() && !slave.can_start(in_order.front());
      heartbeat.set_busy(waiting_for_rows);
      if (in_order.empty() || waiting_for_rows) {
        channel.progress();
        peers.progress();
        lost_run_sends.progress();
        report_rows_sent();
        channel.idle(waiter);
        continue;
      }
      Message message = std::move(in_order.front());
      in_order.pop_front();
      if (message.tag == kShutdown) {
        if (get_message<ShutdownMessage>(message.body).lost_rank != 0) note_lost_rank();
        heartbeat.watch_master(0, world.rank);  // it may end before this slave does, without a fence
        break;
      }
      if (message.tag == kDrop) {
        slave.drop_partials(message.body);
        continue;
      }
      if (message.tag == kFetch) {
        channel.send(kMaster, kFetched, slave.fetched(message.body));
        channel.flush();
        continue;
      }
      if (message.tag != kRun) throw ProtocolError("unexpected message tag " + std::to_string(message.tag));
      Buffer result = slave.run(message.body, heartbeat, run_updated);
      forward_waiting(forwards_after_end, slave.current_run());  // before anything rewrites them
      // A result sent eagerly is out whole at once: waiting until the master has taken it
      // would only wait for the master to get a core (3 ranks on 2 cores: about 0.15 ms a
      // result). A larger one goes by rendezvous: it moves only while this slave calls MPI,
      // so it must be through before the next block computes for milliseconds. Partials on
      // their way to other slaves move on too, as far as their receivers let them.
      const bool eager = result.size() + kEagerHeaderBytes <= world.eager_bytes_to_master;
      channel.send(kMaster, kResult, std::move(result));
      if (eager) {
        channel.progress();
      } else {
        channel.flush();
      }
      peers.progress();
      report_rows_sent();
    } catch (const std::exception& e) {
      heartbeat.set_busy(false);
      slave.stop_capturing();
      Buffer failure;
      put_message(failure, FailureMessage{slave.current_run(), e.what()});
      channel.send(kMaster, kFailure, std::move(failure));
      std::fprintf(stderr, "mssp: slave rank %d: %s\n", world.rank, e.what());
      status = 1;
      break;
    }
  }
  rows_out.flush();
  report_rows_sent();
  channel.flush();
  peers.flush();
  lost_run_sends.flush();
  return status;
}

}  // namespace mssp
