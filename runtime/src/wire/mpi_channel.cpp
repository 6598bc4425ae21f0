#include "wire/mpi_channel.h"

#include <atomic>
#include <chrono>
#include <climits>
#include <thread>

#include "mssp/huge_pages.h"
#include "process/doorbells.h"
#include "wire/simulated_mpi.h"
#include "wire/simulated_wake.h"

namespace mssp {
namespace {
// Sends started and not yet complete, over every channel of the process (a slave has several,
// and its heartbeat thread sends too): while one is, the process must keep calling MPI.
std::atomic<std::size_t> unfinished_sends{0};
constexpr auto kWholeMessageWait = std::chrono::milliseconds(20);
}  // namespace

std::unique_lock<std::mutex> MpiChannel::lock_mpi() {
  static std::mutex mutex;
  if constexpr (kSimulatedMpi) return std::unique_lock<std::mutex>(mutex, std::defer_lock);
  return std::unique_lock<std::mutex>(mutex);
}

void MpiChannel::idle(IdleWaiter& waiter, int source) {
#ifdef SMPI_H
  (void)waiter;
  simulated_wait(source);
#else
  (void)source;
  waiter.pause(unfinished_sends.load() == 0);
#endif
}

std::optional<Message> MpiChannel::try_receive() {
  const auto lock = lock_mpi();
#ifdef SMPI_H  // simulated ranks never die mid-message
  int flag = 0;
  MPI_Status status;
  MPI_Iprobe(MPI_ANY_SOURCE, MPI_ANY_TAG, MPI_COMM_WORLD, &flag, &status);
  if (!flag) return std::nullopt;
  int count = 0;
  MPI_Get_count(&status, MPI_BYTE, &count);
  std::vector<std::uint8_t> bytes;
  resize_on_huge_pages(bytes, count);
  MPI_Recv(bytes.data(), count, MPI_BYTE, status.MPI_SOURCE, status.MPI_TAG, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
  Doorbells::note_received();
  return Message{status.MPI_SOURCE, status.MPI_TAG, Buffer(std::move(bytes))};
#else
  for (;;) {  // everything that has begun to arrive is matched, each into a buffer of its own
    int flag = 0;
    MPI_Message matched;
    MPI_Status status;
    MPI_Improbe(MPI_ANY_SOURCE, MPI_ANY_TAG, MPI_COMM_WORLD, &flag, &matched, &status);
    if (!flag) break;
    int count = 0;
    MPI_Get_count(&status, MPI_BYTE, &count);
    std::list<Incoming>& from = incoming_[status.MPI_SOURCE];
    from.push_back(Incoming{MPI_REQUEST_NULL, status.MPI_SOURCE, status.MPI_TAG, {}});
    resize_on_huge_pages(from.back().bytes, count);
    MPI_Imrecv(from.back().bytes.data(), count, MPI_BYTE, &matched, &from.back().request);
    // As MPI_Recv did, but for a while only: a large message by rendezvous moves while this
    // rank calls MPI, and its sender waits for it to be through.
    const auto started = std::chrono::steady_clock::now();
    for (int done = 0; !done && std::chrono::steady_clock::now() - started < kWholeMessageWait;)
      MPI_Test(&from.back().request, &done, MPI_STATUS_IGNORE);
  }
  for (auto& [source, from] : incoming_) {
    if (from.empty()) continue;
    int done = 0;
    MPI_Test(&from.front().request, &done, MPI_STATUS_IGNORE);
    if (!done) continue;
    Incoming whole = std::move(from.front());
    from.pop_front();
    Doorbells::note_received();
    return Message{whole.source, whole.tag, Buffer(std::move(whole.bytes))};
  }
  return std::nullopt;
#endif
}

void MpiChannel::abandon_receives_from(int source) {
  const auto from = incoming_.find(source);
  if (from == incoming_.end()) return;
  for (std::size_t i = 0; i < from->second.size(); ++i) Doorbells::note_received();  // each rang its bell
  abandoned_receives_.splice(abandoned_receives_.end(), from->second);
}

void MpiChannel::send(int destination, Tag tag, GatheredBody body, bool wake) {
  if (body.size() > static_cast<std::size_t>(INT_MAX))
    throw ProtocolError("message of " + std::to_string(body.size()) + " bytes exceeds MPI's int count");
  outbox_.push_back(Outgoing{MPI_REQUEST_NULL, std::move(body), destination});
  ++unfinished_sends;
  start_send(outbox_.back(), tag);
#ifdef SMPI_H
  if (wake) simulated_wake(destination);
#else
  Doorbells::ring(destination, wake);
#endif
}

void MpiChannel::start_send(Outgoing& out, Tag tag) {
  const int destination = out.destination;
  const auto pieces = out.body.pieces();
  const auto lock = lock_mpi();
  if (pieces.size() <= 1) {
    const void* data = pieces.empty() ? nullptr : pieces.front().first;
    const int size = pieces.empty() ? 0 : static_cast<int>(pieces.front().second);
    MPI_Isend(data, size, MPI_BYTE, destination, tag, MPI_COMM_WORLD, &out.request);
    return;
  }
  // One message from several places: an hindexed type of byte blocks, placed from the first.
  std::vector<int> lengths;
  std::vector<MPI_Aint> displacements;
  MPI_Aint base = 0;
  MPI_Get_address(pieces.front().first, &base);
  for (const auto& [data, size] : pieces) {
    MPI_Aint at = 0;
    MPI_Get_address(data, &at);
    lengths.push_back(static_cast<int>(size));
    displacements.push_back(MPI_Aint_diff(at, base));
  }
  MPI_Datatype gathered;
  MPI_Type_create_hindexed(static_cast<int>(pieces.size()), lengths.data(), displacements.data(), MPI_BYTE, &gathered);
  MPI_Type_commit(&gathered);
  MPI_Isend(pieces.front().first, 1, gathered, destination, tag, MPI_COMM_WORLD, &out.request);
  MPI_Type_free(&gathered);  // freed when the send no longer needs it
}

void MpiChannel::progress() {
  if (outbox_.empty()) return;
  const auto lock = lock_mpi();
  // One call for every send in flight, not one each: a master with sends to 64 slaves tested
  // them all at every pass, and each MPI call costs a simulated rank its measurement
  // (wire/simulated_mpi.h).
  testing_.clear();
  for (const Outgoing& out : outbox_) testing_.push_back(out.request);
  completed_.resize(testing_.size());
  int count = 0;
  MPI_Testsome(static_cast<int>(testing_.size()), testing_.data(), &count, completed_.data(), MPI_STATUSES_IGNORE);
  if (count == MPI_UNDEFINED || count == 0) return;
  std::size_t index = 0;  // a completed send's request is now MPI_REQUEST_NULL
  for (auto it = outbox_.begin(); it != outbox_.end(); ++index) {
    if (testing_[index] != MPI_REQUEST_NULL) {
      ++it;
      continue;
    }
    --unfinished_sends;
    it = outbox_.erase(it);
  }
}

void MpiChannel::abandon_sends_to(int destination) {
  for (auto it = outbox_.begin(); it != outbox_.end();) {
    const auto next = std::next(it);
    if (it->destination == destination) {
      abandoned_.splice(abandoned_.end(), outbox_, it);
      --unfinished_sends;  // never tested again: no reason to stay awake for it
    }
    it = next;
  }
}

void MpiChannel::adopt_sends_of(MpiChannel& other) {
  outbox_.splice(outbox_.end(), other.outbox_);
  abandoned_.splice(abandoned_.end(), other.abandoned_);
}

void MpiChannel::flush() {
  if constexpr (kSimulatedMpi) {
    for (Outgoing& out : outbox_) MPI_Wait(&out.request, MPI_STATUS_IGNORE);
    unfinished_sends -= outbox_.size();
    outbox_.clear();
  }
  while (!outbox_.empty()) {
    progress();
    if (!outbox_.empty()) std::this_thread::yield();
  }
}

}  // namespace mssp
