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

// One direction of one line [first, last) (first is its LineStart).
template <int channels, class Ledger>
void sweep(const LineElement* first, const LineElement* last, bool forward, const Hierarchy& hierarchy,
           const std::vector<double>& transmittance, Ledger& ledger) {
  const double weight = hierarchy.boxes[first->a].lineWeight;
  Power carried{}, entryShare{}, entryFresh{};
  std::int32_t startRegion = -1;
  auto clear = [&] { carried = entryShare = entryFresh = Power{}; };
  const std::ptrdiff_t count = last - first - 1;
  for (std::ptrdiff_t i = 0; i < count; ++i) {
    const LineElement& e = forward ? first[1 + i] : first[count - i];
    switch (e.kind) {
      case ElementKind::LineStart: break;
      case ElementKind::OwnWallNear:
      case ElementKind::OwnWallFar:
        if ((e.kind == ElementKind::OwnWallNear) == forward) {
          if (e.inside) break;  // the wall's point is inside a solid: nothing enters here
          startRegion = e.a;
          ledger.emitEntry(e.a, entryShare, entryFresh);
        } else {
          ledger.depositOutgoing(e.a, carried);
          if (startRegion >= 0) ledger.returnEntry(startRegion, entryFresh);
        }
        break;
      case ElementKind::Patch:
        if ((e.b == 0) == forward) {  // its front faces against the travel: the power lands
          Power total;
          for (int c = 0; c < channels; ++c) total[c] = carried[c] + entryShare[c] + entryFresh[c];
          ledger.depositPatch(e.a, total);
          clear();
        } else {  // its back stops the power; its front shoots onwards
          clear();
          ledger.emitPatch(e.a, weight, carried);
        }
        break;
      case ElementKind::InnerBox: {
        const std::int32_t entry = forward ? e.a : e.b, exit = forward ? e.b : e.a;
        if (entersInside(e, forward)) clear();  // the power meets the back of a solid's face
        // Leaving inside a solid, this line is blocked whatever the region's transmittance.
        const double t = leavesInside(e, forward) ? 0 : transmittance[entry];
        Power absorbed;
        for (int c = 0; c < channels; ++c) {
          absorbed[c] = (1 - t) * (carried[c] + entryShare[c] + entryFresh[c]);
          carried[c] *= t;
          entryShare[c] *= t;
          entryFresh[c] *= t;
        }
        ledger.depositIncoming(entry, absorbed);
        if (!leavesInside(e, forward)) ledger.emitOutgoing(exit, carried);
        break;
      }
    }
  }
}

template <int channels, class Ledger>
void sweepRow(const std::vector<LineElement>& row, const Hierarchy& hierarchy, const std::vector<double>& transmittance,
              Ledger& ledger) {
  for (size_t begin = 0; begin < row.size();) {
    size_t end = begin + 1;
    while (end < row.size() && row[end].kind != ElementKind::LineStart) ++end;
    sweep<channels>(row.data() + begin, row.data() + end, true, hierarchy, transmittance, ledger);
    sweep<channels>(row.data() + begin, row.data() + end, false, hierarchy, transmittance, ledger);
    begin = end;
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

void exchangeDeferred(const std::vector<LineElement>& elements, const Hierarchy& hierarchy, const RegionRouting& routing,
                      const std::vector<double>& patchShare, const std::vector<double>& incomingShare,
                      const std::vector<double>& outgoingShare, const std::vector<double>& reflectance, int channels,
                      std::vector<double>& received, std::vector<double>& incomingReceived,
                      std::vector<double>& outgoingReceived, double& stranded) {
  auto run = [&](auto channelCount) {
    constexpr int kChannels = decltype(channelCount)::value;
    DeferredLedger<kChannels> ledger(routing, patchShare, incomingShare, outgoingShare, reflectance, received,
                                     incomingReceived, outgoingReceived, stranded);
    sweepRow<kChannels>(elements, hierarchy, routing.transmittance, ledger);
  };
  if (channels == 1) run(std::integral_constant<int, 1>{});
  else run(std::integral_constant<int, 3>{});
}

double exchangeImmediate(const std::vector<std::vector<LineElement>>& rows, const Hierarchy& hierarchy,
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
    for (const auto& row : rows) sweepRow<kChannels>(row, hierarchy, routing.transmittance, ledger);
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
