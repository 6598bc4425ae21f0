#include "hierarchy/line_hops.h"

#include <stdexcept>
#include <string>

namespace radiosity {
namespace {

// The packed fields take no braced list.
Hop hopOf(std::int32_t from, std::int32_t to, std::int32_t subscene, HopSource source, HopSink sink,
          bool leavesSolid = false) {
  Hop hop;
  hop.from = from;
  hop.to = to;
  hop.subscene = subscene;
  hop.source = source;
  hop.sink = sink;
  hop.leavesSolid = leavesSolid ? 1 : 0;
  return hop;
}

// The hops of one direction of one line [first, last) (first is its LineStart).
class DirectionCompiler {
 public:
  DirectionCompiler(std::int32_t subscene, std::vector<Hop>& out) : subscene_(subscene), out_(out) {}

  void element(const LineElement& e, bool forward) {
    switch (e.kind) {
      case ElementKind::LineStart: break;
      case ElementKind::OwnWallNear:
      case ElementKind::OwnWallFar:
        if ((e.kind == ElementKind::OwnWallNear) == forward) {
          if (!e.inside) start(HopSource::Entry, e.a);  // else the wall's point is inside a solid
        } else if (active_) {
          finish(HopSink::Wall, e.a);
        }
        break;
      case ElementKind::Patch:
        if ((e.b == 0) == forward) {  // its front faces against the travel: the power lands
          if (active_) finish(HopSink::Patch, e.a);
        } else {  // its back stops the power; its front shoots onwards
          if (active_) finish(HopSink::Nowhere, -1);
          start(HopSource::Patch, e.a);
        }
        break;
      case ElementKind::InnerBox: {
        const std::int32_t entry = forward ? e.a : e.b, exit = forward ? e.b : e.a;
        const bool leaves = leavesInside(e, forward);
        if (active_ && !entersInside(e, forward)) {
          finish(HopSink::Box, entry, leaves);
          if (!leaves) start(HopSource::Through, exit);
        } else {  // nothing arrives (or it meets the back of a solid's face): the box only shoots
          if (active_) finish(HopSink::Nowhere, -1);
          if (!leaves) start(HopSource::Outgoing, exit);
        }
        break;
      }
    }
  }

  void end() {
    if (active_) finish(HopSink::Nowhere, -1);
  }

 private:
  void start(HopSource source, std::int32_t from) {
    source_ = source;
    from_ = from;
    active_ = true;
  }
  // The hop is put together only here, in registers: a pending hop kept in memory and completed
  // field by field made its copy into the row wait for those stores (half of compiling a line).
  void finish(HopSink sink, std::int32_t to, bool leavesSolid = false) {
    out_.push_back(hopOf(from_, to, subscene_, source_, sink, leavesSolid));
    active_ = false;
  }

  const std::int32_t subscene_;
  std::vector<Hop>& out_;
  HopSource source_ = HopSource::Patch;  // of the power on its way
  std::int32_t from_ = -1;
  bool active_ = false;  // some source's power is on its way (else nothing is carried)
};

bool entryTo(const Hop& h, std::int32_t region, std::int32_t patch) {
  return h.source == HopSource::Entry && h.sink == HopSink::Patch && h.from == region && h.to == patch;
}
bool wallFrom(const Hop& h, std::int32_t patch, std::int32_t region) {
  return h.source == HopSource::Patch && h.sink == HopSink::Wall && h.from == patch && h.to == region;
}

// Merges the hops of one line's ends into PatchThenWall hops: the line's forward hops are
// [begin, middle), its backward ones [middle, hops.size()). At the near end the forward entry
// comes first and the backward hop back to the wall last; at the far end the forward hop to the
// wall comes just before the backward entry.
void mergeEnds(std::vector<Hop>& hops, size_t begin, size_t middle) {
  if (begin == middle || middle == hops.size()) return;
  const Hop nearEntry = hops[begin];
  if (entryTo(nearEntry, nearEntry.from, nearEntry.to) && wallFrom(hops.back(), nearEntry.to, nearEntry.from)) {
    hops[begin].sink = HopSink::PatchThenWall;
    hops.pop_back();
    if (middle == hops.size()) return;
  }
  const Hop farWall = hops[middle - 1];
  if (wallFrom(farWall, farWall.from, farWall.to) && entryTo(hops[middle], farWall.to, farWall.from)) {
    hops[middle - 1] = hopOf(farWall.to, farWall.from, farWall.subscene, HopSource::Entry, HopSink::PatchThenWall);
    hops.erase(hops.begin() + static_cast<long>(middle));
  }
}

// Appends the hops of the line [begin, end) of `elements` (begin is its LineStart): forward,
// then backward, its ends merged.
void appendLineHops(const LineElement* elements, size_t begin, size_t end, std::vector<Hop>& hops) {
  const size_t lineBegin = hops.size();
  size_t middle = lineBegin;
  for (const bool forward : {true, false}) {
    DirectionCompiler direction(elements[begin].a, hops);
    for (size_t i = 1; i < end - begin; ++i) direction.element(elements[forward ? begin + i : end - i], forward);
    direction.end();
    if (forward) middle = hops.size();
  }
  mergeEnds(hops, lineBegin, middle);
}

}  // namespace

std::vector<Hop> compileHops(const std::vector<LineElement>& elements) {
  std::vector<Hop> hops;
  hops.reserve(elements.size());
  for (size_t begin = 0; begin < elements.size();) {
    size_t end = begin + 1;
    while (end < elements.size() && elements[end].kind != ElementKind::LineStart) ++end;
    appendLineHops(elements.data(), begin, end, hops);
    begin = end;
  }
  return hops;
}

std::vector<Hop> castSubsceneHops(const EmbreeScene& bvh, const std::vector<Patch>& patches,
                                  const Hierarchy& hierarchy, std::uint64_t seed, std::int64_t firstLine,
                                  std::int64_t count, const CastTallies& tallies) {
  // Built in a scratch vector kept between bundles and returned at its size, as castLines
  // builds a flat row (line_casting.cpp): grown anew by doubling, a bundle's steps fault in
  // fresh heap pages or not depending on what the run freed before.
  if (hierarchy.boxes.size() > kMaxHopSubscenes)
    throw std::length_error("a hierarchy of " + std::to_string(hierarchy.boxes.size()) +
                            " boxes: a hop names at most " + std::to_string(kMaxHopSubscenes) + " subscenes");
  thread_local std::vector<Hop> hops;
  hops.clear();
  SubsceneLineCaster caster(bvh, patches, hierarchy, seed, tallies.entering, tallies.directWeight);
  for (std::int64_t k = firstLine; k < firstLine + count; ++k) {
    const std::vector<LineElement>& line = caster.cast(k);
    if (line.empty()) continue;
    countSubsceneCrossings(line, hierarchy, tallies.crossingWeight, tallies.entering, tallies.leaving);
    appendLineHops(line.data(), 0, line.size(), hops);
  }
  return std::vector<Hop>(hops.begin(), hops.end());
}

double directWeightFrom(const std::vector<Hop>& hops, size_t entry, const std::vector<double>& transmittance) {
  double weight = 1;
  size_t at = entry;
  for (; hops[at].sink == HopSink::Box; ++at) {  // the next hop goes on from the box (Through)
    if (hops[at].leavesSolid) return 0;
    weight *= transmittance[hops[at].to];
  }
  return hops[at].sink == HopSink::Wall ? weight : 0;
}

}  // namespace radiosity
