#include "hierarchy/subscene_lines.h"

#include <algorithm>

#include "hierarchy/virtual_walls.h"
#include "line_casting.h"

namespace radiosity {
namespace {

// Going from `from` along `direction` for at most `length`, is the first patch met from behind?
bool meetsBackFirst(const EmbreeScene& bvh, const std::vector<Vec3>& normals, const Vec3& from,
                    const Vec3& direction, double length) {
  const RayHit hit = bvh.firstHit(from, direction, length);
  return hit.patch >= 0 && dot(normals[hit.patch], direction) > 0;
}

}  // namespace

SubsceneLineCaster::SubsceneLineCaster(const EmbreeScene& bvh, const std::vector<Patch>& patches,
                                       const Hierarchy& hierarchy, std::uint64_t seed, std::vector<double>& entering,
                                       std::vector<double>& directWeight)
    : bvh_(bvh),
      patches_(patches),
      hierarchy_(hierarchy),
      seed_(seed),
      tolerance_(0.5e-6 * length(hierarchy.boxes[0].hi - hierarchy.boxes[0].lo)),
      entering_(entering),
      directWeight_(directWeight) {
  normals_.reserve(patches.size());
  for (const Patch& p : patches) normals_.push_back(p.normal);
  for (const SubsceneBox& box : hierarchy.boxes) {
    const Vec3 half = (box.hi - box.lo) * 0.5;
    spheres_.push_back({box.lo + half, length(half)});
  }
}

bool SubsceneLineCaster::missesSphere(const Line& line, std::int32_t box) const {
  const BoundingSphere& sphere = spheres_[box];
  const Vec3 toCentre = sphere.centre - line.origin;
  const Vec3 off = cross(toCentre, line.direction);  // |off| / |direction|: the line's distance from the centre
  const double scale = dot(toCentre, toCentre) * dot(line.direction, line.direction);
  // Rounding moves |off|^2 by a few 1e-16 of `scale`: the margins keep every doubtful line
  // for the exact test.
  const double radius2 = sphere.radius * sphere.radius;
  return dot(off, off) > radius2 * dot(line.direction, line.direction) * (1 + 1e-9) + 1e-12 * scale;
}

const std::vector<LineElement>& SubsceneLineCaster::cast(std::int64_t k) {
  elements_.clear();
  const std::int32_t s = hierarchy_.subsceneOfLine(k);
  const SubsceneBox& box = hierarchy_.boxes[s];
  const Line line = subsceneLine(box.lo, box.hi, seed_, s, static_cast<std::uint64_t>(k - box.firstLine));
  BoxSpan own{0, line.length, 0, 0};
  // The line starts on the box; a grazing one (measure zero) is dropped.
  if (s != 0 && !spanThroughBox(line.origin, line.direction, box.lo, box.hi, own)) return elements_;
  auto at = [&](double t) { return line.origin + line.direction * t; };
  const Hierarchy& h = hierarchy_;

  inner_.clear();
  for (int i = 0; i < box.childCount; ++i) {
    const std::int32_t c = h.children[box.firstChild + i];
    BoxSpan span;
    if (!missesSphere(line, c) && spanThroughBox(line.origin, line.direction, h.boxes[c].lo, h.boxes[c].hi, span))
      inner_.push_back({span, c});
  }
  std::sort(inner_.begin(), inner_.end(),
            [](const InnerCrossing& x, const InnerCrossing& y) { return x.span.enter < y.span.enter; });

  // Patches on the pieces of the line between inner boxes: their interiors are not traversed.
  crossings_.clear();
  double from = own.enter;
  for (size_t i = 0; i <= inner_.size(); ++i) {
    const double to = i < inner_.size() ? inner_[i].span.enter : own.exit;
    hits_.clear();
    if (to > from) bvh_.allHits(at(from), line.direction, to - from, hits_);
    for (const RayHit& hit : hits_) {
      const double facing = dot(normals_[hit.patch], line.direction);
      if (facing == 0) continue;
      Crossing& crossing = crossings_.emplace_back();  // in place, as `append` below
      crossing.distance = from + hit.distance;
      crossing.patch = hit.patch;
      crossing.leavesFront = facing > 0;
    }
    if (i < inner_.size()) from = inner_[i].span.exit;
  }
  mergeCoincident(crossings_, patches_, tolerance_);
  if (crossings_.empty() && inner_.empty()) {
    // Meets nothing: it carries no power, only counts as a direct line, both ways.
    if (s != 0)
      for (const auto& [wall, t] : {std::pair{own.enterWall, own.enter}, {own.exitWall, own.exit}}) {
        const std::int32_t region = regionAt(h, s, wall, at(t), line.direction);
        entering_[region] += 1;
        directWeight_[region] += 1;
      }
    return elements_;
  }

  std::vector<LineElement>& out = elements_;
  // Written in place field by field: a braced temporary pushed back was stored in pieces and
  // loaded back whole, which waits for the stores to retire (a third of this function's time).
  auto append = [&out](ElementKind kind, std::uint8_t inside, std::int32_t a, std::int32_t b) {
    LineElement& e = out.emplace_back();
    e.kind = kind;
    e.inside = inside;
    e.a = a;
    e.b = b;
  };
  append(ElementKind::LineStart, 0, s, 0);
  if (s != 0)
    append(ElementKind::OwnWallNear, 0, regionAt(h, s, own.enterWall, at(own.enter), line.direction), 0);
  auto pushInner = [&](const InnerCrossing& ic) {
    const double depth = ic.span.exit - ic.span.enter;
    const std::uint8_t inside =
        (meetsBackFirst(bvh_, normals_, at(ic.span.enter), line.direction, depth) ? kNearInside : 0) |
        (meetsBackFirst(bvh_, normals_, at(ic.span.exit), -line.direction, depth) ? kFarInside : 0);
    append(ElementKind::InnerBox, inside, regionAt(h, ic.box, ic.span.enterWall, at(ic.span.enter), line.direction),
           regionAt(h, ic.box, ic.span.exitWall, at(ic.span.exit), line.direction));
  };
  size_t next = 0;
  for (const Crossing& c : crossings_) {
    for (; next < inner_.size() && inner_[next].span.enter < c.distance; ++next) pushInner(inner_[next]);
    append(ElementKind::Patch, 0, c.patch, c.leavesFront ? 1 : 0);
  }
  for (; next < inner_.size(); ++next) pushInner(inner_[next]);
  if (s == 0) return elements_;
  append(ElementKind::OwnWallFar, 0, regionAt(h, s, own.exitWall, at(own.exit), line.direction), 0);
  // Inward from an own wall, the first element past it tells whether a patch is met from
  // behind (a front facing away from the wall).
  const LineElement& first = out[2];
  const LineElement& last = out[out.size() - 2];
  if (first.kind == ElementKind::Patch && first.b == 1) out[1].inside = kNearInside;
  if (last.kind == ElementKind::Patch && last.b == 0) out.back().inside = kNearInside;
  return elements_;
}

std::vector<LineElement> castSubsceneLines(const EmbreeScene& bvh, const std::vector<Patch>& patches,
                                           const Hierarchy& hierarchy, std::uint64_t seed, std::int64_t firstLine,
                                           std::int64_t count, std::vector<double>& entering,
                                           std::vector<double>& directWeight) {
  SubsceneLineCaster caster(bvh, patches, hierarchy, seed, entering, directWeight);
  std::vector<LineElement> elements;
  for (std::int64_t k = firstLine; k < firstLine + count; ++k) {
    const std::vector<LineElement>& line = caster.cast(k);
    elements.insert(elements.end(), line.begin(), line.end());
  }
  return elements;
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
