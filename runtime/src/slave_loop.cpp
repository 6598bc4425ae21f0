#include "slave_loop.h"

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <memory>
#include <thread>

#include "config.h"
#include "field_generation.h"
#include "idle_waiter.h"
#include "mpi_channel.h"
#include "protocol.h"
#include "simulated_mpi.h"

namespace mssp {
namespace {

constexpr int kMaster = 0;
constexpr auto kHeartbeatPeriod = std::chrono::milliseconds(1000);

// While a block runs, tells the master every second that this slave is alive (not on
// simulated MPI, where a slave is never lost and a second thread may not call MPI).
class Heartbeat {
 public:
  Heartbeat() {
    if constexpr (!kSimulatedMpi) thread_ = std::thread([this] { beat(); });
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

 private:
  void beat() {
    MpiChannel channel;
    std::unique_lock<std::mutex> lock(mutex_);
    while (!wake_.wait_for(lock, kHeartbeatPeriod, [this] { return stopping_; })) {
      if (!busy_) continue;
      channel.send(kMaster, kHeartbeat, Buffer());
      channel.flush();
    }
  }
  std::mutex mutex_;
  std::condition_variable wake_;
  bool stopping_ = false;
  std::atomic<bool> busy_{false};
  std::thread thread_;
};

class Slave {
 public:
  explicit Slave(const Program& program)
      : program_(program), state_(program.state.create(), program.state.destroy) {}

  Buffer run(Buffer& message, Heartbeat& heartbeat) {
    run_ = message.get<std::int64_t>();
    const auto block_id = message.get<std::int32_t>();
    const BlockInfo& block = block_at(program_, block_id);
    const auto lo = message.get<std::int64_t>();
    const auto hi = message.get<std::int64_t>();
    Buffer locals = get_bytes(message);
    apply_updates(message);
    if (message.remaining() != 0) throw ProtocolError("run message has trailing bytes");
    for (const Access& a : block.accesses) {
      if (a.mode != Mode::Reduce) continue;
      const FieldInfo& f = field_at(program_, a.field);
      if (!f.zero) throw ProtocolError(std::string("reduce on field '") + f.name + "', which is not reducible");
      f.zero(state_.get());  // the block adds into zero: its partial sum
    }
    heartbeat.set_busy(true);
    const auto started = std::chrono::steady_clock::now();
    block.run(state_.get(), locals, lo, hi);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    heartbeat.set_busy(false);
    return result(block, lo, hi, seconds);
  }

  std::int64_t current_run() const { return run_; }

  // The kept rows the master asks back (a Fetch): what this slave's copy holds now.
  Buffer fetched(Buffer& request) {
    const auto count = request.get<std::uint32_t>();
    Buffer reply;
    reply.put(count);
    for (std::uint32_t i = 0; i < count; ++i) {
      const auto field = request.get<std::int32_t>();
      const auto lo = request.get<std::int64_t>();
      const auto hi = request.get<std::int64_t>();
      const FieldInfo& f = field_at(program_, field);
      if (lo < 0 || lo > hi || hi > f.size(state_.get()))
        throw ProtocolError(std::string("fetch of rows outside field '") + f.name + "'");
      reply.put(field);
      reply.put(lo);
      reply.put(hi);
      put_bytes_in_place(reply, [&](Buffer& data) { f.save_range(state_.get(), lo, hi, data); });
    }
    if (request.remaining() != 0) throw ProtocolError("fetch message has trailing bytes");
    return reply;
  }

 private:
  void apply_updates(Buffer& message) {
    const auto count = message.get<std::uint32_t>();
    for (std::uint32_t i = 0; i < count; ++i) {
      const auto update = get_record<UpdateKind>(message);
      const FieldInfo& f = field_at(program_, update.field);
      if (update.kind == UpdateKind::Resize) {
        if (update.a < 0) throw ProtocolError("negative length for field '" + std::string(f.name) + "'");
        f.resize(state_.get(), update.a);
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

  Buffer result(const BlockInfo& block, std::int64_t lo, std::int64_t hi, double seconds) {
    Buffer message;
    message.put(run_);
    message.put(seconds);
    message.put(static_cast<std::uint32_t>(
        std::count_if(block.accesses.begin(), block.accesses.end(), [](const Access& a) { return a.mode != Mode::Read; })));
    for (const Access& a : block.accesses) {
      if (a.mode == Mode::Read) continue;
      const FieldInfo& f = field_at(program_, a.field);
      const std::int64_t size = f.size(state_.get());
      WriteKind kind;
      ElementRange range{0, size};
      if (a.mode == Mode::Reduce) {
        kind = WriteKind::Partial;
      } else if (a.extent == Extent::Whole || f.shape == FieldShape::Whole) {
        kind = WriteKind::Whole;
      } else {
        range = access_range(a, lo, hi, size);
        kind = f.residence == Residence::Slaves ? WriteKind::Kept : WriteKind::Range;
      }
      put_record(message, FieldRecord<WriteKind>{a.field, kind, range.first, range.second});
      put_bytes_in_place(message, [&](Buffer& data) {
        if (kind == WriteKind::Range) {
          f.save_range(state_.get(), range.first, range.second, data);
        } else if (kind != WriteKind::Kept) {
          f.save(state_.get(), data);
        }
      });
      bump_field_generation(a.field);
    }
    return message;
  }

  const Program& program_;
  std::unique_ptr<void, void (*)(void*)> state_;
  std::int64_t run_ = 0;
};

}  // namespace

int serve_as_slave(const Program& program, const ProcessWorld& world) {
  MpiChannel channel;
  Buffer hello;
  hello.put<std::int32_t>(static_cast<std::int32_t>(getpid()));
  hello.put(fingerprint(program));
  put_string(hello, world.host);
  channel.send(kMaster, kHello, std::move(hello));

  Slave slave(program);
  Heartbeat heartbeat;
  IdleWaiter waiter(world.idle_policy);
  int status = 0;
  for (;;) {
    auto message = channel.try_receive(kMaster);
    if (!message) {
      channel.progress();
      channel.idle(waiter, kMaster);
      continue;
    }
    waiter.progressed();
    if (message->tag == kShutdown) break;
    try {
      if (message->tag == kFetch) {
        channel.send(kMaster, kFetched, slave.fetched(message->body));
        channel.flush();
        continue;
      }
      if (message->tag != kRun) throw ProtocolError("unexpected message tag " + std::to_string(message->tag));
      channel.send(kMaster, kResult, slave.run(message->body, heartbeat));
      // A large result goes by rendezvous: it moves only while this slave calls MPI, so it
      // must be through before the next block computes for milliseconds.
      channel.flush();
    } catch (const std::exception& e) {
      heartbeat.set_busy(false);
      Buffer failure;
      failure.put(slave.current_run());
      put_string(failure, e.what());
      channel.send(kMaster, kFailure, std::move(failure));
      std::fprintf(stderr, "mssp: slave rank %d: %s\n", world.rank, e.what());
      status = 1;
      break;
    }
  }
  channel.flush();
  return status;
}

}  // namespace mssp
