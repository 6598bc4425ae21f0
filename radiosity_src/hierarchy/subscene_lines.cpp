#include "hierarchy/subscene_lines.h"

#include <algorithm>

#include "hierarchy/virtual_walls.h"
#include "line_casting.h"

namespace radiosity {
namespace {

struct InnerCrossing {
  BoxSpan span;
  std::int32_t box;
};

// Going from `from` along `direction` for at most `length`, is the first patch met from behind?
bool meetsBackFirst(const EmbreeScene& bvh, const std::vector<Patch>& patches, const Vec3& from,
                    const Vec3& direction, double length) {
  const RayHit hit = bvh.firstHit(from, direction, length);
  return hit.patch >= 0 && dot(patches[hit.patch].normal, direction) > 0;
}

// Appends the elements of one line of subscene `s`.
void appendSubsceneLine(const EmbreeScene& bvh, const std::vector<Patch>& patches, const Hierarchy& h,
                        std::int32_t s, const Line& line, double tolerance, std::vector<LineElement>& out,
                        std::vector<double>& entering, std::vector<double>& directWeight) {
  const SubsceneBox& box = h.boxes[s];
  BoxSpan own{0, line.length, 0, 0};
  // The line starts on the box; a grazing one (measure zero) is dropped.
  if (s != 0 && !spanThroughBox(line.origin, line.direction, box.lo, box.hi, own)) return;
  auto at = [&](double t) { return line.origin + line.direction * t; };

  thread_local std::vector<InnerCrossing> inner;
  inner.clear();
  for (int i = 0; i < box.childCount; ++i) {
    const std::int32_t c = h.children[box.firstChild + i];
    BoxSpan span;
    if (spanThroughBox(line.origin, line.direction, h.boxes[c].lo, h.boxes[c].hi, span)) inner.push_back({span, c});
  }
  std::sort(inner.begin(), inner.end(),
            [](const InnerCrossing& x, const InnerCrossing& y) { return x.span.enter < y.span.enter; });

  // Patches on the pieces of the line between inner boxes: their interiors are not traversed.
  thread_local std::vector<RayHit> hits;
  thread_local std::vector<Crossing> crossings;
  crossings.clear();
  double from = own.enter;
  for (size_t i = 0; i <= inner.size(); ++i) {
    const double to = i < inner.size() ? inner[i].span.enter : own.exit;
    hits.clear();
    if (to > from) bvh.allHits(at(from), line.direction, to - from, hits);
    for (const RayHit& hit : hits) {
      const double facing = dot(patches[hit.patch].normal, line.direction);
      if (facing != 0) crossings.push_back({from + hit.distance, hit.patch, facing > 0});
    }
    if (i < inner.size()) from = inner[i].span.exit;
  }
  mergeCoincident(crossings, patches, tolerance);
  if (crossings.empty() && inner.empty()) {
    // Meets nothing: it carries no power, only counts as a direct line, both ways.
    if (s != 0)
      for (const auto& [wall, t] : {std::pair{own.enterWall, own.enter}, {own.exitWall, own.exit}}) {
        const std::int32_t region = regionAt(h, s, wall, at(t), line.direction);
        entering[region] += 1;
        directWeight[region] += 1;
      }
    return;
  }

  const size_t lineStart = out.size();
  out.push_back({ElementKind::LineStart, 0, s, 0});
  if (s != 0)
    out.push_back({ElementKind::OwnWallNear, 0, regionAt(h, s, own.enterWall, at(own.enter), line.direction), 0});
  auto pushInner = [&](const InnerCrossing& ic) {
    const double depth = ic.span.exit - ic.span.enter;
    const std::uint8_t inside =
        (meetsBackFirst(bvh, patches, at(ic.span.enter), line.direction, depth) ? kNearInside : 0) |
        (meetsBackFirst(bvh, patches, at(ic.span.exit), -line.direction, depth) ? kFarInside : 0);
    out.push_back({ElementKind::InnerBox, inside,
                   regionAt(h, ic.box, ic.span.enterWall, at(ic.span.enter), line.direction),
                   regionAt(h, ic.box, ic.span.exitWall, at(ic.span.exit), line.direction)});
  };
  size_t next = 0;
  for (const Crossing& c : crossings) {
    for (; next < inner.size() && inner[next].span.enter < c.distance; ++next) pushInner(inner[next]);
    out.push_back({ElementKind::Patch, 0, c.patch, c.leavesFront ? 1 : 0});
  }
  for (; next < inner.size(); ++next) pushInner(inner[next]);
  if (s == 0) return;
  out.push_back({ElementKind::OwnWallFar, 0, regionAt(h, s, own.exitWall, at(own.exit), line.direction), 0});
  // Inward from an own wall, the first element past it tells whether a patch is met from
  // behind (a front facing away from the wall).
  const LineElement& first = out[lineStart + 2];
  const LineElement& last = out[out.size() - 2];
  if (first.kind == ElementKind::Patch && first.b == 1) out[lineStart + 1].inside = kNearInside;
  if (last.kind == ElementKind::Patch && last.b == 0) out.back().inside = kNearInside;
}

}  // namespace

std::vector<LineElement> castSubsceneLines(const EmbreeScene& bvh, const std::vector<Patch>& patches,
                                           const Hierarchy& hierarchy, std::uint64_t seed, std::int64_t firstLine,
                                           std::int64_t count, std::vector<double>& entering,
                                           std::vector<double>& directWeight) {
  // Built in a scratch vector kept between bundles and returned at its size, as castLines
  // builds a flat row (line_casting.cpp): grown anew by doubling, a bundle's steps fault in
  // fresh heap pages or not depending on what the run freed before.
  thread_local std::vector<LineElement> elements;
  elements.clear();
  const SubsceneBox& top = hierarchy.boxes[0];
  const double tolerance = 0.5e-6 * length(top.hi - top.lo);
  for (std::int64_t k = firstLine; k < firstLine + count; ++k) {
    const std::int32_t s = hierarchy.subsceneOfLine(k);
    const SubsceneBox& box = hierarchy.boxes[s];
    const Line line = subsceneLine(box.lo, box.hi, seed, s, static_cast<std::uint64_t>(k - box.firstLine));
    appendSubsceneLine(bvh, patches, hierarchy, s, line, tolerance, elements, entering, directWeight);
  }
  return std::vector<LineElement>(elements.begin(), elements.end());
}

void countSubsceneCrossings(const std::vector<LineElement>& elements, const Hierarchy& hierarchy,
                            std::vector<double>& crossingWeight, std::vector<double>& entering,
                            std::vector<double>& leaving) {
  double weight = 0;
  for (const LineElement& e : elements) {
    switch (e.kind) {
      case ElementKind::LineStart: weight = hierarchy.boxes[e.a].lineWeight; break;
      case ElementKind::Patch: crossingWeight[e.a] += weight; break;
      case ElementKind::InnerBox:
        if (!(e.inside & kNearInside)) leaving[e.a] += 1;
        if (!(e.inside & kFarInside)) leaving[e.b] += 1;
        break;
      case ElementKind::OwnWallNear:
      case ElementKind::OwnWallFar:
        if (!e.inside) entering[e.a] += 1;
        break;
    }
  }
}

}  // namespace radiosity
