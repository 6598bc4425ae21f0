#include "hierarchy/hierarchical_exchange.h"

#include <algorithm>
#include <array>
#include <numeric>
#include <type_traits>

namespace radiosity {
namespace {

using Power = std::array<double, 3>;  // per channel; only the first `channels` are used

// Region power goes to its target region, or is stranded when none can shoot it.
template <int kChannels>
void depositInRegion(std::int32_t target, const Power& amount, Colours into, double& stranded) {
  for (int c = 0; c < kChannels; ++c)
    if (target < 0) stranded += amount[c];
    else into[target][c] += amount[c];
}

// Shoots the shares of the iteration (the deferred part of both forms) and collects arrivals.
// The channel count is a template parameter so the per-channel loops unroll.
template <int kChannels>
class DeferredLedger {
 public:
  DeferredLedger(const RegionRouting& routing, const HierarchyPower<ConstColours>& shares, ConstColours reflectance,
                 const HierarchyPower<Colours>& received, double& stranded)
      : routing_(routing), shares_(shares), reflectance_(reflectance), received_(received), stranded_(stranded) {}

  void emitPatch(std::int32_t p, double weight, Power& carried) {
    const auto share = shares_.patch[p];
    for (int c = 0; c < channels_; ++c) carried[c] = share[c] * weight;
  }
  void emitEntry(std::int32_t r, Power& entryShare, Power& entryFresh) {
    const auto share = shares_.incoming[r];
    for (int c = 0; c < channels_; ++c) entryShare[c] = share[c], entryFresh[c] = 0;
  }
  void returnEntry(std::int32_t, const Power&) {}
  void emitOutgoing(std::int32_t r, Power& carried) {
    const auto share = shares_.outgoing[r];
    for (int c = 0; c < channels_; ++c) carried[c] += share[c];
  }
  void depositPatch(std::int32_t p, const Power& amount) {
    const auto into = received_.patch[p];
    const auto rho = reflectance_[p];
    for (int c = 0; c < channels_; ++c) into[c] += rho[c] * amount[c];
  }
  void depositIncoming(std::int32_t r, const Power& amount) {
    deposit(routing_.incomingTarget[r], amount, received_.incoming);
  }
  void depositOutgoing(std::int32_t r, const Power& amount) {
    deposit(routing_.outgoingTarget[r], amount, received_.outgoing);
  }

 private:
  void deposit(std::int32_t target, const Power& amount, Colours into) {
    depositInRegion<kChannels>(target, amount, into, stranded_);
  }

  const RegionRouting& routing_;
  const HierarchyPower<ConstColours> shares_;  // views, held by value: one load less an access
  const ConstColours reflectance_;
  static constexpr int channels_ = kChannels;
  const HierarchyPower<Colours> received_;
  double& stranded_;
};

// The immediate form: arrivals go into fresh power (and patches' reflected power), which
// later crossings shoot at a fixed fraction each, besides the shares of the iteration. What a
// hop reads and writes of a patch or a region lies together in one slot, where the state keeps
// one table per quantity: an iteration is bound by fetching them, at random places, per hop
// (on the gallery at 1e6 lines the slots took a quarter off the iterations, same bits). Aligned
// to cache lines, a slot of three channels (104 or 120 bytes) spans two lines, never three
// (iterations 1 to 5 % faster).
template <int kChannels>
struct alignas(64) PatchSlot {
  double share[kChannels], fresh[kChannels], reflectance[kChannels], power[kChannels];
  double divisor;
};

template <int kChannels>
struct alignas(64) RegionSlot {
  double incomingShare[kChannels], incomingFresh[kChannels], outgoingShare[kChannels], outgoingFresh[kChannels];
  double incomingFraction, outgoingFraction;  // of the fresh power, per line that shoots it
  std::int32_t incomingTarget, outgoingTarget;
};

// The fraction of a region's fresh power each of its `divisor` lines shoots.
double freshFraction(double divisor) { return divisor > 0 ? std::min(1.0, 1 / divisor) : 0; }

template <int kChannels>
class ImmediateLedger {
 public:
  ImmediateLedger(std::vector<PatchSlot<kChannels>>& patches, std::vector<RegionSlot<kChannels>>& regions,
                  double& stranded)
      : patches_(patches), regions_(regions), stranded_(stranded) {}

  void emitPatch(std::int32_t p, double weight, Power& carried) {
    PatchSlot<kChannels>& slot = patches_[p];
    const double fraction = std::min(1.0, weight / slot.divisor);
    for (int c = 0; c < kChannels; ++c) {
      const double take = slot.fresh[c] * fraction;
      slot.fresh[c] -= take;
      carried[c] = slot.share[c] * weight + take;
    }
  }
  void emitEntry(std::int32_t r, Power& entryShare, Power& entryFresh) {
    RegionSlot<kChannels>& slot = regions_[r];
    for (int c = 0; c < kChannels; ++c) {
      entryShare[c] = slot.incomingShare[c];
      entryFresh[c] = slot.incomingFresh[c] * slot.incomingFraction;
      slot.incomingFresh[c] -= entryFresh[c];
    }
  }
  // The fresh power a line took at its near wall and carried across untouched goes back: it
  // was passed on by the parent line already.
  void returnEntry(std::int32_t r, const Power& entryFresh) {
    for (int c = 0; c < kChannels; ++c) regions_[r].incomingFresh[c] += entryFresh[c];
  }
  void emitOutgoing(std::int32_t r, Power& carried) {
    RegionSlot<kChannels>& slot = regions_[r];
    for (int c = 0; c < kChannels; ++c) {
      const double take = slot.outgoingFresh[c] * slot.outgoingFraction;
      slot.outgoingFresh[c] -= take;
      carried[c] += slot.outgoingShare[c] + take;
    }
  }
  void depositPatch(std::int32_t p, const Power& amount) {
    PatchSlot<kChannels>& slot = patches_[p];
    for (int c = 0; c < kChannels; ++c) {
      const double reflected = slot.reflectance[c] * amount[c];
      slot.fresh[c] += reflected;
      slot.power[c] += reflected;
    }
  }
  void depositIncoming(std::int32_t r, const Power& amount) {
    const std::int32_t target = regions_[r].incomingTarget;
    for (int c = 0; c < kChannels; ++c)
      if (target < 0) stranded_ += amount[c];
      else regions_[target].incomingFresh[c] += amount[c];
  }
  void depositOutgoing(std::int32_t r, const Power& amount) {
    const std::int32_t target = regions_[r].outgoingTarget;
    for (int c = 0; c < kChannels; ++c)
      if (target < 0) stranded_ += amount[c];
      else regions_[target].outgoingFresh[c] += amount[c];
  }

 private:
  std::vector<PatchSlot<kChannels>>& patches_;
  std::vector<RegionSlot<kChannels>>& regions_;
  double& stranded_;
};

// Follows a row of hops in order (as lines and directions were compiled): each hop's source
// gives what is carried (a Through hop goes on with what passed the box before it), and its
// sink takes it.
template <int channels, class Ledger>
void followHops(const std::vector<Hop>& hops, const Hierarchy& hierarchy, const std::vector<double>& transmittance,
                Ledger& ledger) {
  // What passed the last inner box: power carried from patches and boxes, and power that
  // entered at the own wall, which does not leave at the far wall (the parent's line passed
  // it on already), with the region it entered at.
  Power passed{}, passedEntryShare{}, passedEntryFresh{};
  std::int32_t passedStart = -1;
  for (const Hop& hop : hops) {
    const double weight = hierarchy.boxes[hop.subscene].lineWeight;
    // Most hops carry one source's power to a patch or a wall: no state to keep (in the general
    // case below the other parts are zero, and adding zeros changes no bit).
    if (hop.source == HopSource::Patch && hop.sink != HopSink::Box) {
      Power carried;
      ledger.emitPatch(hop.from, weight, carried);
      if (hop.sink == HopSink::Patch) ledger.depositPatch(hop.to, carried);
      else if (hop.sink == HopSink::Wall) ledger.depositOutgoing(hop.to, carried);
      continue;
    }
    if (hop.source == HopSource::Entry && (hop.sink == HopSink::Patch || hop.sink == HopSink::PatchThenWall)) {
      Power share, fresh, total;
      ledger.emitEntry(hop.from, share, fresh);
      for (int c = 0; c < channels; ++c) total[c] = share[c] + fresh[c];
      ledger.depositPatch(hop.to, total);
      if (hop.sink == HopSink::PatchThenWall) {
        Power carried;
        ledger.emitPatch(hop.to, weight, carried);
        ledger.depositOutgoing(hop.from, carried);
      }
      continue;
    }
    Power carried{}, entryShare{}, entryFresh{};
    std::int32_t startRegion = -1;
    switch (hop.source) {
      case HopSource::Patch: ledger.emitPatch(hop.from, weight, carried); break;
      case HopSource::Entry:
        startRegion = hop.from;
        ledger.emitEntry(hop.from, entryShare, entryFresh);
        break;
      case HopSource::Outgoing: ledger.emitOutgoing(hop.from, carried); break;
      case HopSource::Through:
        carried = passed;
        entryShare = passedEntryShare;
        entryFresh = passedEntryFresh;
        startRegion = passedStart;
        ledger.emitOutgoing(hop.from, carried);
        break;
    }
    switch (hop.sink) {
      case HopSink::Patch: {
        Power total;
        for (int c = 0; c < channels; ++c) total[c] = carried[c] + entryShare[c] + entryFresh[c];
        ledger.depositPatch(hop.to, total);
        break;
      }
      case HopSink::Nowhere:
      case HopSink::PatchThenWall:  // comes from an Entry only: done above
        break;
      case HopSink::Wall:
        ledger.depositOutgoing(hop.to, carried);
        if (startRegion >= 0) ledger.returnEntry(startRegion, entryFresh);
        break;
      case HopSink::Box: {
        // Leaving inside a solid, this line is blocked whatever the region's transmittance.
        const double t = hop.leavesSolid ? 0 : transmittance[hop.to];
        Power absorbed;
        for (int c = 0; c < channels; ++c) {
          absorbed[c] = (1 - t) * (carried[c] + entryShare[c] + entryFresh[c]);
          passed[c] = carried[c] * t;
          passedEntryShare[c] = entryShare[c] * t;
          passedEntryFresh[c] = entryFresh[c] * t;
        }
        passedStart = startRegion;
        ledger.depositIncoming(hop.to, absorbed);
        break;
      }
    }
  }
}

}  // namespace

std::vector<double> subsceneShareDivisors(ShareBy rule, const std::vector<double>& crossingWeight,
                                          const std::vector<Patch>& patches) {
  std::vector<double> divisors(patches.size());
  for (size_t p = 0; p < patches.size(); ++p)
    divisors[p] = crossingWeight[p] == 0 ? 0 : rule == ShareBy::ActualCrossings ? crossingWeight[p] : patches[p].area;
  return divisors;
}

std::vector<double> incomingDivisors(const std::vector<double>& entering, const std::vector<double>& directWeight) {
  std::vector<double> divisors(entering.size());
  for (size_t r = 0; r < entering.size(); ++r) {
    const double hitting = entering[r] - directWeight[r];
    divisors[r] = hitting > 1e-9 * entering[r] ? hitting : 0;
  }
  return divisors;
}

void exchangeDeferred(const std::vector<Hop>& hops, const Hierarchy& hierarchy, const RegionRouting& routing,
                      const HierarchyPower<ConstColours>& shares, ConstColours reflectance,
                      const HierarchyPower<Colours>& received, double& stranded) {
  auto run = [&](auto channelCount) {
    constexpr int kChannels = decltype(channelCount)::value;
    DeferredLedger<kChannels> ledger(routing, shares, reflectance, received, stranded);
    followHops<kChannels>(hops, hierarchy, routing.transmittance, ledger);
  };
  if (reflectance.channels() == 1) run(std::integral_constant<int, 1>{});
  else run(std::integral_constant<int, 3>{});
}

double exchangeImmediate(const std::vector<std::vector<Hop>>& rows, const Hierarchy& hierarchy,
                         const RegionRouting& routing, const FreshDivisors& divisors,
                         const HierarchyPower<ConstColours>& shares, ConstColours reflectance,
                         const HierarchyPower<Colours>& unshot, Colours power, double& stranded) {
  auto run = [&](auto channelCount) {
    constexpr int k = decltype(channelCount)::value;
    std::vector<PatchSlot<k>> patches(divisors.patch.size());
    for (size_t p = 0; p < patches.size(); ++p) {
      PatchSlot<k>& slot = patches[p];
      for (int c = 0; c < k; ++c) {
        slot.share[c] = shares.patch[p][c];
        slot.fresh[c] = 0;
        slot.reflectance[c] = reflectance[p][c];
        slot.power[c] = power[p][c];
      }
      slot.divisor = divisors.patch[p];
    }
    std::vector<RegionSlot<k>> regions(divisors.incoming.size());
    for (size_t r = 0; r < regions.size(); ++r) {
      RegionSlot<k>& slot = regions[r];
      for (int c = 0; c < k; ++c) {
        slot.incomingShare[c] = shares.incoming[r][c];
        slot.outgoingShare[c] = shares.outgoing[r][c];
        slot.incomingFresh[c] = slot.outgoingFresh[c] = 0;
      }
      slot.incomingFraction = freshFraction(divisors.incoming[r]);
      slot.outgoingFraction = freshFraction(divisors.outgoing[r]);
      slot.incomingTarget = routing.incomingTarget[r];
      slot.outgoingTarget = routing.outgoingTarget[r];
    }
    ImmediateLedger<k> ledger(patches, regions, stranded);
    for (const auto& row : rows) followHops<k>(row, hierarchy, routing.transmittance, ledger);
    for (size_t p = 0; p < patches.size(); ++p)
      for (int c = 0; c < k; ++c) {
        unshot.patch[p][c] = patches[p].fresh[c];
        power[p][c] = patches[p].power[c];
      }
    for (size_t r = 0; r < regions.size(); ++r)
      for (int c = 0; c < k; ++c) {
        unshot.incoming[r][c] = regions[r].incomingFresh[c];
        unshot.outgoing[r][c] = regions[r].outgoingFresh[c];
      }
  };
  if (reflectance.channels() == 1) run(std::integral_constant<int, 1>{});
  else run(std::integral_constant<int, 3>{});
  double left = 0;
  for (const Colours& table : {unshot.patch, unshot.incoming, unshot.outgoing})
    left += std::accumulate(table.values(), table.values() + table.valueCount(), 0.0);
  return left;
}

double absorbHierarchical(const HierarchyPower<Colours>& received, Colours power, const HierarchyPower<Colours>& unshot) {
  double* const patchPower = power.values();
  const double* const patchReceived = received.patch.values();
  for (size_t i = 0; i < received.patch.valueCount(); ++i) patchPower[i] += patchReceived[i];
  double left = 0;
  for (auto [from, to] : {std::pair{received.patch, unshot.patch}, {received.incoming, unshot.incoming},
                          {received.outgoing, unshot.outgoing}}) {
    double* const first = from.values();
    double* const last = first + from.valueCount();
    std::copy(first, last, to.values());
    left = std::accumulate(first, last, left);
    std::fill(first, last, 0.0);
  }
  return left;
}

}  // namespace radiosity
