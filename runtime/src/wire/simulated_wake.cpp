#include "wire/simulated_wake.h"

#include "wire/simulated_mpi.h"

#ifdef SMPI_H
#include <simgrid/s4u.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace mssp {
namespace {
// Properties of a rank's actor, set as it first waits: the simulation's actors are shared by
// every rank, while a rank's own globals are its own (SMPI gives each rank a copy).
constexpr const char* kRank = "mssp-rank";
constexpr const char* kBell = "mssp-bell";    // the address of the semaphore it waits on
constexpr const char* kRung = "mssp-rung";    // "1": the bell was released and not yet waited on

simgrid::s4u::SemaphorePtr& own_bell() {
  static simgrid::s4u::SemaphorePtr bell;  // this rank's
  return bell;
}

void register_self() {
  if (own_bell()) return;
  own_bell() = simgrid::s4u::Semaphore::create(0);
  int rank = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  const simgrid::s4u::ActorPtr self = simgrid::s4u::Actor::self();
  self->set_property(kBell, std::to_string(reinterpret_cast<std::uintptr_t>(own_bell().get())));
  self->set_property(kRank, std::to_string(rank));
}

// A rank's actor and its bell, once that rank has registered.
struct Waiter {
  simgrid::s4u::ActorPtr actor;
  simgrid::s4u::Semaphore* bell = nullptr;
};

const Waiter* waiter_of(int rank) {
  static std::vector<Waiter> found;  // [rank], this rank's
  if (rank < static_cast<int>(found.size()) && found[rank].actor) return &found[rank];
  for (const simgrid::s4u::ActorPtr& actor : simgrid::s4u::Engine::get_instance()->get_all_actors()) {
    const char* of = actor->get_property(kRank);
    if (of == nullptr || std::stoi(of) != rank) continue;
    if (rank >= static_cast<int>(found.size())) found.resize(rank + 1);
    found[rank] = {actor, reinterpret_cast<simgrid::s4u::Semaphore*>(std::stoull(actor->get_property(kBell)))};
    return &found[rank];
  }
  return nullptr;
}
}  // namespace

void simulated_wait(int source) {
  register_self();
  int found = 0;
  MPI_Status status;
  MPI_Iprobe(source, MPI_ANY_TAG, MPI_COMM_WORLD, &found, &status);
  if (found) return;
  // Nothing computed while it waits is this rank's: other actors run meanwhile.
  smpi_bench_end();
  own_bell()->acquire();
  simgrid::s4u::Actor::self()->set_property(kRung, "0");
  smpi_bench_begin();
}

void simulated_wake(int rank) {
  const Waiter* receiver = waiter_of(rank);
  if (!receiver) return;  // it has not waited yet: its first wait probes before it blocks
  const char* rung = receiver->actor->get_property(kRung);
  if (rung != nullptr && rung[0] == '1') return;  // rung already: one release is enough
  receiver->actor->set_property(kRung, "1");
  receiver->bell->release();
}

}  // namespace mssp
#endif
