#include "hierarchical_exchange.h"

#include <algorithm>
#include <array>
#include <numeric>
#include <type_traits>

namespace radiosity {
namespace {

using Power = std::array<double, 3>;  // per channel; only the first `channels` are used

// Region power goes to its target region, or is stranded when none can shoot it.
void depositInRegion(std::int32_t target, const Power& amount, int channels, std::vector<double>& into,
                     double& stranded) {
  for (int c = 0; c < channels; ++c)
    if (target < 0) stranded += amount[c];
    else into[size_t(target) * channels + c] += amount[c];
}

// Shoots the shares of the iteration (the deferred part of both forms) and collects arrivals.
// The channel count is a template parameter so the per-channel loops unroll.
template <int kChannels>
class DeferredLedger {
 public:
  DeferredLedger(const RegionRouting& routing, const std::vector<double>& patchShare,
                 const std::vector<double>& incomingShare, const std::vector<double>& outgoingShare,
                 const std::vector<double>& reflectance, std::vector<double>& received,
                 std::vector<double>& incomingReceived, std::vector<double>& outgoingReceived, double& stranded)
      : routing_(routing), patchShare_(patchShare), incomingShare_(incomingShare), outgoingShare_(outgoingShare),
        reflectance_(reflectance), received_(received), incomingReceived_(incomingReceived),
        outgoingReceived_(outgoingReceived), stranded_(stranded) {}

  void emitPatch(std::int32_t p, double weight, Power& carried) {
    for (int c = 0; c < channels_; ++c) carried[c] = patchShare_[size_t(p) * channels_ + c] * weight;
  }
  void emitEntry(std::int32_t r, Power& entryShare, Power& entryFresh) {
    for (int c = 0; c < channels_; ++c) entryShare[c] = incomingShare_[size_t(r) * channels_ + c], entryFresh[c] = 0;
  }
  void returnEntry(std::int32_t, const Power&) {}
  void emitOutgoing(std::int32_t r, Power& carried) {
    for (int c = 0; c < channels_; ++c) carried[c] += outgoingShare_[size_t(r) * channels_ + c];
  }
  void depositPatch(std::int32_t p, const Power& amount) {
    const size_t at = size_t(p) * channels_;
    for (int c = 0; c < channels_; ++c) received_[at + c] += reflectance_[at + c] * amount[c];
  }
  void depositIncoming(std::int32_t r, const Power& amount) {
    deposit(routing_.incomingTarget[r], amount, incomingReceived_);
  }
  void depositOutgoing(std::int32_t r, const Power& amount) {
    deposit(routing_.outgoingTarget[r], amount, outgoingReceived_);
  }

 private:
  void deposit(std::int32_t target, const Power& amount, std::vector<double>& into) {
    depositInRegion(target, amount, channels_, into, stranded_);
  }

  const RegionRouting& routing_;
  const std::vector<double>&patchShare_, &incomingShare_, &outgoingShare_, &reflectance_;
  static constexpr int channels_ = kChannels;
  std::vector<double>&received_, &incomingReceived_, &outgoingReceived_;
  double& stranded_;
};

// The immediate form: arrivals go into fresh power (and patches' reflected power), which
// later crossings shoot at a fixed fraction each, besides the shares of the iteration.
template <int kChannels>
class ImmediateLedger {
 public:
  ImmediateLedger(const RegionRouting& routing, const FreshDivisors& divisors, const std::vector<double>& patchShare,
                  const std::vector<double>& incomingShare, const std::vector<double>& outgoingShare,
                  const std::vector<double>& reflectance, std::vector<double>& fresh,
                  std::vector<double>& incomingFresh, std::vector<double>& outgoingFresh, std::vector<double>& power,
                  double& stranded)
      : routing_(routing), divisors_(divisors), patchShare_(patchShare), incomingShare_(incomingShare),
        outgoingShare_(outgoingShare), reflectance_(reflectance), fresh_(fresh),
        incomingFresh_(incomingFresh), outgoingFresh_(outgoingFresh), power_(power), stranded_(stranded) {}

  void emitPatch(std::int32_t p, double weight, Power& carried) {
    const double fraction = std::min(1.0, weight / divisors_.patch[p]);
    for (int c = 0; c < channels_; ++c) {
      const size_t at = size_t(p) * channels_ + c;
      const double take = fresh_[at] * fraction;
      fresh_[at] -= take;
      carried[c] = patchShare_[at] * weight + take;
    }
  }
  void emitEntry(std::int32_t r, Power& entryShare, Power& entryFresh) {
    const double divisor = divisors_.incoming[r];
    const double fraction = divisor > 0 ? std::min(1.0, 1 / divisor) : 0;
    for (int c = 0; c < channels_; ++c) {
      const size_t at = size_t(r) * channels_ + c;
      entryShare[c] = incomingShare_[at];
      entryFresh[c] = incomingFresh_[at] * fraction;
      incomingFresh_[at] -= entryFresh[c];
    }
  }
  // The fresh power a line took at its near wall and carried across untouched goes back: it
  // was passed on by the parent line already.
  void returnEntry(std::int32_t r, const Power& entryFresh) {
    for (int c = 0; c < channels_; ++c) incomingFresh_[size_t(r) * channels_ + c] += entryFresh[c];
  }
  void emitOutgoing(std::int32_t r, Power& carried) {
    const double divisor = divisors_.outgoing[r];
    const double fraction = divisor > 0 ? std::min(1.0, 1 / divisor) : 0;
    for (int c = 0; c < channels_; ++c) {
      const size_t at = size_t(r) * channels_ + c;
      const double take = outgoingFresh_[at] * fraction;
      outgoingFresh_[at] -= take;
      carried[c] += outgoingShare_[at] + take;
    }
  }
  void depositPatch(std::int32_t p, const Power& amount) {
    const size_t at = size_t(p) * channels_;
    for (int c = 0; c < channels_; ++c) {
      const double reflected = reflectance_[at + c] * amount[c];
      fresh_[at + c] += reflected;
      power_[at + c] += reflected;
    }
  }
  void depositIncoming(std::int32_t r, const Power& amount) { deposit(routing_.incomingTarget[r], amount, incomingFresh_); }
  void depositOutgoing(std::int32_t r, const Power& amount) { deposit(routing_.outgoingTarget[r], amount, outgoingFresh_); }

 private:
  void deposit(std::int32_t target, const Power& amount, std::vector<double>& into) {
    depositInRegion(target, amount, channels_, into, stranded_);
  }

  const RegionRouting& routing_;
  const FreshDivisors& divisors_;
  const std::vector<double>&patchShare_, &incomingShare_, &outgoingShare_, &reflectance_;
  static constexpr int channels_ = kChannels;
  std::vector<double>&fresh_, &incomingFresh_, &outgoingFresh_, &power_;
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
    if (hop.source == HopSource::Entry && hop.sink == HopSink::Patch) {
      Power share, fresh, total;
      ledger.emitEntry(hop.from, share, fresh);
      for (int c = 0; c < channels; ++c) total[c] = share[c] + fresh[c];
      ledger.depositPatch(hop.to, total);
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
      case HopSink::Nowhere: break;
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

void regionShares(const std::vector<double>& unshot, const std::vector<double>& divisors, int channels,
                  std::vector<double>& shares, double& stranded) {
  shares.assign(unshot.size(), 0.0);
  for (size_t i = 0; i < unshot.size(); ++i) {
    const double divisor = divisors[i / channels];
    if (divisor > 0) shares[i] = unshot[i] / divisor;
    else stranded += unshot[i];
  }
}

void exchangeDeferred(const std::vector<Hop>& hops, const Hierarchy& hierarchy, const RegionRouting& routing,
                      const std::vector<double>& patchShare, const std::vector<double>& incomingShare,
                      const std::vector<double>& outgoingShare, const std::vector<double>& reflectance, int channels,
                      std::vector<double>& received, std::vector<double>& incomingReceived,
                      std::vector<double>& outgoingReceived, double& stranded) {
  auto run = [&](auto channelCount) {
    constexpr int kChannels = decltype(channelCount)::value;
    DeferredLedger<kChannels> ledger(routing, patchShare, incomingShare, outgoingShare, reflectance, received,
                                     incomingReceived, outgoingReceived, stranded);
    followHops<kChannels>(hops, hierarchy, routing.transmittance, ledger);
  };
  if (channels == 1) run(std::integral_constant<int, 1>{});
  else run(std::integral_constant<int, 3>{});
}

double exchangeImmediate(const std::vector<std::vector<Hop>>& rows, const Hierarchy& hierarchy,
                         const RegionRouting& routing, const FreshDivisors& divisors,
                         const std::vector<double>& patchShare, const std::vector<double>& incomingShare,
                         const std::vector<double>& outgoingShare, const std::vector<double>& reflectance,
                         int channels, std::vector<double>& unshot, std::vector<double>& incomingUnshot,
                         std::vector<double>& outgoingUnshot, std::vector<double>& power, double& stranded) {
  std::vector<double> fresh(unshot.size(), 0.0), incomingFresh(incomingUnshot.size(), 0.0),
      outgoingFresh(outgoingUnshot.size(), 0.0);
  auto run = [&](auto channelCount) {
    constexpr int kChannels = decltype(channelCount)::value;
    ImmediateLedger<kChannels> ledger(routing, divisors, patchShare, incomingShare, outgoingShare, reflectance, fresh,
                                      incomingFresh, outgoingFresh, power, stranded);
    for (const auto& row : rows) followHops<kChannels>(row, hierarchy, routing.transmittance, ledger);
  };
  if (channels == 1) run(std::integral_constant<int, 1>{});
  else run(std::integral_constant<int, 3>{});
  unshot = std::move(fresh);
  incomingUnshot = std::move(incomingFresh);
  outgoingUnshot = std::move(outgoingFresh);
  return std::accumulate(unshot.begin(), unshot.end(), 0.0) +
         std::accumulate(incomingUnshot.begin(), incomingUnshot.end(), 0.0) +
         std::accumulate(outgoingUnshot.begin(), outgoingUnshot.end(), 0.0);
}

double absorbHierarchical(std::vector<double>& received, std::vector<double>& incomingReceived,
                          std::vector<double>& outgoingReceived, std::vector<double>& power,
                          std::vector<double>& unshot, std::vector<double>& incomingUnshot,
                          std::vector<double>& outgoingUnshot) {
  double left = absorbReceived(received, power, unshot);
  for (auto [from, to] : {std::pair{&incomingReceived, &incomingUnshot}, {&outgoingReceived, &outgoingUnshot}}) {
    for (size_t i = 0; i < from->size(); ++i) {
      (*to)[i] = (*from)[i];
      left += (*from)[i];
      (*from)[i] = 0;
    }
  }
  return left;
}

}  // namespace radiosity
