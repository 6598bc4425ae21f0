#include "hierarchy/subscene_hierarchy.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <numeric>
#include <tuple>

#include "hierarchy/virtual_walls.h"
#include "scene.h"

namespace radiosity {
namespace {

constexpr double kInfinity = 1e300;

struct Bounds {
  Vec3 lo{kInfinity, kInfinity, kInfinity}, hi{-kInfinity, -kInfinity, -kInfinity};

  void add(const Vec3& v) {
    lo = {std::min(lo.x, v.x), std::min(lo.y, v.y), std::min(lo.z, v.z)};
    hi = {std::max(hi.x, v.x), std::max(hi.y, v.y), std::max(hi.z, v.z)};
  }
  void add(const Bounds& b) {
    add(b.lo);
    add(b.hi);
  }
  Bounds padded(double pad) const { return {lo - Vec3{pad, pad, pad}, hi + Vec3{pad, pad, pad}}; }
  Vec3 extent() const { return hi - lo; }
  double diagonal() const { return length(extent()); }
  // Closer than `gap` on every axis (or overlapping).
  bool near(const Bounds& o, double gap) const {
    for (int a = 0; a < 3; ++a)
      if (lo[a] > o.hi[a] + gap || o.lo[a] > hi[a] + gap) return false;
    return true;
  }
  bool contains(const Vec3& v) const {
    for (int a = 0; a < 3; ++a)
      if (v[a] < lo[a] || v[a] > hi[a]) return false;
    return true;
  }
};

double& component(Vec3& v, int axis) { return axis == 0 ? v.x : axis == 1 ? v.y : v.z; }

Bounds patchBounds(const Patch& p) {
  Bounds b;
  for (int c = 0; c < p.cornerCount; ++c) b.add(p.corners[c]);
  return b;
}

// The clustering unit of each polygon: its OBJ object, or (one object only) its connected
// component, polygons joined where they share a corner.
std::vector<int> clusteringUnits(const Scene& scene, double quantum, int& unitCount) {
  std::vector<int> unit(scene.polygons.size());
  if (scene.objectNames.size() > 1) {
    for (size_t p = 0; p < unit.size(); ++p) unit[p] = scene.polygons[p].object;
    unitCount = static_cast<int>(scene.objectNames.size());
    return unit;
  }
  std::vector<int> root(scene.polygons.size());
  std::iota(root.begin(), root.end(), 0);
  auto find = [&](int x) {
    while (root[x] != x) x = root[x] = root[root[x]];
    return x;
  };
  std::map<std::tuple<long long, long long, long long>, int> firstPolygonAt;
  for (size_t p = 0; p < scene.polygons.size(); ++p)
    for (const Vec3& v : scene.polygons[p].corners) {
      const auto key = std::make_tuple(std::llround(v.x / quantum), std::llround(v.y / quantum), std::llround(v.z / quantum));
      const auto [at, inserted] = firstPolygonAt.emplace(key, static_cast<int>(p));
      if (!inserted) root[find(static_cast<int>(p))] = find(at->second);
    }
  std::map<int, int> number;
  for (size_t p = 0; p < unit.size(); ++p) {
    const int r = find(static_cast<int>(p));
    unit[p] = number.emplace(r, static_cast<int>(number.size())).first->second;
  }
  unitCount = static_cast<int>(number.size());
  return unit;
}

// A node of the clustering forest: a box (children are nodes) or a clusterable unit (a leaf).
struct Node {
  Bounds bounds;  // padded box for a box node, the unit's own bounds for a leaf
  std::vector<int> children;
  bool isBox = false;
};

class Clustering {
 public:
  // `walls`: the bounds of the patches of the objects too large to cluster (room walls, floor).
  Clustering(const std::vector<Patch>& patches, std::vector<Bounds> walls, double pad)
      : walls_(std::move(walls)), pad_(pad) {
    // Only patches flat on an axis can lie in a wall's plane: found once, not per wall tried.
    for (const Patch& p : patches) {
      const Bounds b = patchBounds(p);
      for (int axis = 0; axis < 3; ++axis)
        if (b.hi[axis] - b.lo[axis] <= 0.1 * pad_) flatOnAxis_[axis].push_back(b);
    }
  }

  int addLeaf(const Bounds& bounds) {
    nodes_.push_back({bounds, {}, false});
    return static_cast<int>(nodes_.size()) - 1;
  }

  // Groups `roots` whose bounds come closer than the padding (to a fixed point, since a
  // merged box is larger) and returns the new roots; a group of one keeps its node unless
  // `boxEveryGroup` (the first level turns every cluster of units into a box).
  std::vector<int> mergeTouching(std::vector<std::vector<int>> groups, bool boxEveryGroup) {
    std::vector<Bounds> boxes;  // boxOf each group, kept up to date as groups merge
    for (const auto& group : groups) boxes.push_back(boxOf(group));
    for (bool merged = true; merged;) {
      merged = false;
      for (size_t i = 0; i < groups.size() && !merged; ++i)
        for (size_t j = i + 1; j < groups.size() && !merged; ++j)
          if (boxes[i].near(boxes[j], 2 * pad_)) {
            groups[i].insert(groups[i].end(), groups[j].begin(), groups[j].end());
            groups.erase(groups.begin() + static_cast<long>(j));
            boxes.erase(boxes.begin() + static_cast<long>(j));
            boxes[i] = boxOf(groups[i]);
            merged = true;
          }
    }
    std::vector<int> roots;
    for (size_t g = 0; g < groups.size(); ++g) {
      const auto& group = groups[g];
      if (group.size() == 1 && !boxEveryGroup) {
        roots.push_back(group[0]);
        continue;
      }
      nodes_.push_back({boxes[g], group, true});
      roots.push_back(static_cast<int>(nodes_.size()) - 1);
    }
    return roots;
  }

  // One level up: the pair of groups whose union is smallest merges, until half as many are left.
  std::vector<int> mergeClosestPairs(const std::vector<int>& roots) {
    std::vector<std::vector<int>> groups;
    for (int r : roots) groups.push_back({r});
    const size_t target = (roots.size() + 1) / 2;
    while (groups.size() > target) {
      size_t bestI = 0, bestJ = 1;
      double best = kInfinity;
      for (size_t i = 0; i < groups.size(); ++i)
        for (size_t j = i + 1; j < groups.size(); ++j) {
          Bounds u = boxOf(groups[i]);
          u.add(boxOf(groups[j]));
          if (u.diagonal() < best) best = u.diagonal(), bestI = i, bestJ = j;
        }
      groups[bestI].insert(groups[bestI].end(), groups[bestJ].begin(), groups[bestJ].end());
      groups.erase(groups.begin() + static_cast<long>(bestJ));
    }
    return mergeTouching(groups, false);
  }

  const Node& node(int n) const { return nodes_[n]; }

 private:
  // The padded box around a group of nodes. A large face in the padding (the floor under a
  // table) pulls the wall back to the near side of that face: half-way to the group, or half
  // a padding into the group when it touches the face (the feet of the legs stay outside).
  // A box holding part of a room wall would pass power through it by its transmittance, out
  // of the room: 1.3 % of the office's light when boxes reached under the floor. Then the
  // wall is pushed out wherever it would lie on a face.
  Bounds boxOf(const std::vector<int>& group) const {
    Bounds inner;
    for (int n : group) inner.add(nodes_[n].bounds);
    Bounds box = inner.padded(pad_);
    for (int axis = 0; axis < 3; ++axis)
      for (int side = 0; side < 2; ++side) {
        double& wall = component(side == 0 ? box.lo : box.hi, axis);
        const double bound = side == 0 ? inner.lo[axis] : inner.hi[axis];
        const double outwards = side == 0 ? -1 : 1;
        for (const Bounds& face : walls_) {
          const double plane = face.lo[axis];
          const double beyond = (plane - bound) * outwards;  // how far the face lies outside the group
          if (face.hi[axis] - plane > 0.1 * pad_ || beyond < -0.1 * pad_ || (plane - wall) * outwards > 0 ||
              !overlapsWall(face, box, axis))
            continue;
          wall = beyond > 0.1 * pad_ ? 0.5 * (plane + bound) : plane - 0.5 * pad_ * outwards;
        }
        for (int attempt = 0; attempt < 8 && wallOnFace(box, axis, side); ++attempt) wall += 0.25 * pad_ * outwards;
      }
    return box;
  }

  static bool overlapsWall(const Bounds& face, const Bounds& box, int axis) {
    for (int a = 0; a < 3; ++a)
      if (a != axis && (face.lo[a] > box.hi[a] || face.hi[a] < box.lo[a])) return false;
    return true;
  }

  // Some patch lies in the wall's plane (within a tenth of the padding) and overlaps the wall.
  bool wallOnFace(const Bounds& box, int axis, int side) const {
    const double plane = side == 0 ? box.lo[axis] : box.hi[axis];
    for (const Bounds& b : flatOnAxis_[axis])
      if (std::abs(b.lo[axis] - plane) <= 0.1 * pad_ && overlapsWall(b, box, axis)) return true;
    return false;
  }

  std::vector<Bounds> walls_;
  double pad_;
  std::vector<Bounds> flatOnAxis_[3];  // bounds of the patches flat on each axis
  std::vector<Node> nodes_;
};

Bounds sceneBounds(const std::vector<Patch>& patches) {
  Bounds b;
  for (const Patch& p : patches) b.add(patchBounds(p));
  return b;
}

// Lays out boxes (given as parent-first specs) into a Hierarchy: box order, children
// ranges, regions, the patches each holds, and which are empty.
Hierarchy layOut(const std::vector<Patch>& patches, const std::vector<BoxSpec>& specs, int vpGrid, int arGrid) {
  Hierarchy h;
  h.vpGrid = vpGrid;
  h.arGrid = arGrid;
  const int specCount = static_cast<int>(specs.size());
  // Breadth-first order from box 0, so siblings are contiguous and parents come first.
  std::vector<int> order = {0}, newIndex(specCount + 1, -1);
  newIndex[0] = 0;
  for (size_t at = 0; at < order.size(); ++at)
    for (int s = 0; s < specCount; ++s)
      if (specs[s].parent == order[at]) {
        newIndex[s + 1] = static_cast<int>(order.size());
        order.push_back(s + 1);
      }
  for (int s = 0; s < specCount; ++s)
    if (newIndex[s + 1] < 0)
      throw std::invalid_argument("box " + std::to_string(s + 1) + ": its parent " + std::to_string(specs[s].parent) +
                                  " is not a box listed before it");

  Bounds all = sceneBounds(patches);
  for (const BoxSpec& spec : specs) all.add(Bounds{spec.lo, spec.hi});
  h.boxes.resize(order.size());
  for (size_t b = 0; b < order.size(); ++b) {
    SubsceneBox& box = h.boxes[b];
    if (b == 0) {
      // The slack of the scene's sphere: a line starting on the box starts off every face.
      const Bounds padded = all.padded(5e-4 * all.diagonal());
      box.lo = padded.lo;
      box.hi = padded.hi;
      continue;
    }
    const BoxSpec& spec = specs[order[b] - 1];
    box.lo = spec.lo;
    box.hi = spec.hi;
    box.parent = newIndex[spec.parent];
    box.level = h.boxes[box.parent].level + 1;
    h.levels = std::max(h.levels, box.level + 1);
    const Bounds parent{h.boxes[box.parent].lo, h.boxes[box.parent].hi};
    if (box.parent != 0 && !(parent.contains(box.lo) && parent.contains(box.hi)))
      throw std::invalid_argument("box " + std::to_string(order[b]) + " does not lie inside its parent");
  }
  for (size_t b = 0; b < h.boxes.size(); ++b) {
    h.boxes[b].firstChild = static_cast<std::int32_t>(h.children.size());
    for (size_t c = 1; c < h.boxes.size(); ++c)
      if (h.boxes[c].parent == static_cast<int>(b)) h.children.push_back(static_cast<std::int32_t>(c));
    h.boxes[b].childCount = static_cast<std::int32_t>(h.children.size()) - h.boxes[b].firstChild;
    for (int i = 0; i < h.boxes[b].childCount; ++i)
      for (int j = i + 1; j < h.boxes[b].childCount; ++j) {
        const SubsceneBox& u = h.boxes[h.children[h.boxes[b].firstChild + i]];
        const SubsceneBox& v = h.boxes[h.children[h.boxes[b].firstChild + j]];
        if (Bounds{u.lo, u.hi}.near(Bounds{v.lo, v.hi}, 0))
          throw std::invalid_argument("sibling boxes overlap: a line would be inside both");
      }
  }
  assignRegions(h);
  for (size_t b = 1; b < h.boxes.size(); ++b) {
    SubsceneBox& box = h.boxes[b];
    bool somethingInside = box.childCount > 0;
    for (size_t p = 0; p < patches.size() && !somethingInside; ++p)
      somethingInside = patchBounds(patches[p]).near(Bounds{box.lo, box.hi}, 0);
    box.empty = !somethingInside;
  }
  for (const Patch& p : patches) {
    int at = 0;
    for (bool deeper = true; deeper;) {
      deeper = false;
      const SubsceneBox& box = h.boxes[at];
      for (int i = 0; i < box.childCount && !deeper; ++i) {
        const int c = h.children[box.firstChild + i];
        if (Bounds{h.boxes[c].lo, h.boxes[c].hi}.contains(p.centroid)) at = c, deeper = true;
      }
    }
    h.boxes[at].patchCount += 1;
    h.boxes[at].typicalPatchArea += p.area;
  }
  for (SubsceneBox& box : h.boxes)
    if (box.patchCount > 0) box.typicalPatchArea /= box.patchCount;
  return h;
}

// The box nodes below `root` (whose spec is number `rootBox`, 0 being the whole scene) as
// specs, each after its parent; an explicit stack, as everywhere in the solver.
void collectSpecs(const Clustering& clustering, int root, int rootBox, std::vector<BoxSpec>& specs) {
  std::vector<std::pair<int, int>> pending = {{root, rootBox}};  // a node and its spec number
  while (!pending.empty()) {
    const auto [node, box] = pending.back();
    pending.pop_back();
    for (int child : clustering.node(node).children) {
      const Node& n = clustering.node(child);
      if (!n.isBox) continue;
      specs.push_back({n.bounds.lo, n.bounds.hi, box});
      pending.push_back({child, static_cast<int>(specs.size())});
    }
  }
}

}  // namespace

void assignRegions(Hierarchy& hierarchy) {
  hierarchy.regionCount = 0;
  for (size_t b = 1; b < hierarchy.boxes.size(); ++b) {
    SubsceneBox& box = hierarchy.boxes[b];
    box.firstRegion = hierarchy.regionCount;
    box.regionCount = 6 * hierarchy.regionsPerWall();
    hierarchy.regionCount += box.regionCount;
  }
}

std::int32_t Hierarchy::boxOfRegion(std::int32_t region) const {
  const auto after = std::upper_bound(boxes.begin() + 1, boxes.end(), region,
                                      [](std::int32_t r, const SubsceneBox& b) { return r < b.firstRegion; });
  return static_cast<std::int32_t>(after - boxes.begin()) - 1;
}

std::int32_t Hierarchy::subsceneOfLine(std::int64_t line) const {
  auto after = std::upper_bound(boxes.begin(), boxes.end(), line,
                                [](std::int64_t l, const SubsceneBox& b) { return l < b.firstLine; });
  std::int32_t box = static_cast<std::int32_t>(after - boxes.begin()) - 1;
  while (box > 0 && boxes[box].lineCount == 0) --box;
  return box;
}

Hierarchy hierarchyFromBoxes(const std::vector<Patch>& patches, const std::vector<BoxSpec>& boxes, int vpGrid,
                             int arGrid) {
  return layOut(patches, boxes, vpGrid, arGrid);
}

HierarchyPlan planHierarchy(const Scene& scene, const std::vector<Patch>& patches, const HierarchyRequest& request) {
  HierarchyPlan plan;
  if (request.mode == HierarchyRequest::Mode::Off) {
    plan.reason = "--hierarchy off";
    return plan;
  }
  if (request.mode == HierarchyRequest::Mode::Levels && request.levels <= 1) {
    plan.reason = "--hierarchy 1: a single level is the flat solver";
    return plan;
  }
  constexpr size_t kFewestPatches = 200;
  if (request.mode == HierarchyRequest::Mode::Auto && patches.size() < kFewestPatches) {
    plan.reason = "scene too small for a hierarchy: " + std::to_string(patches.size()) + " patches (auto needs " +
                  std::to_string(kFewestPatches) + ")";
    return plan;
  }

  const Bounds all = sceneBounds(patches);
  const double pad = 1e-3 * all.diagonal();
  int unitCount = 0;
  const std::vector<int> unitOfPolygon = clusteringUnits(scene, 1e-7 * all.diagonal(), unitCount);
  std::vector<Bounds> unitBounds(unitCount);
  std::vector<size_t> unitPatches(unitCount, 0);
  for (const Patch& p : patches) {
    unitBounds[unitOfPolygon[p.polygon]].add(patchBounds(p));
    unitPatches[unitOfPolygon[p.polygon]] += 1;
  }
  std::vector<char> clusterable(unitCount, 0);
  for (int u = 0; u < unitCount; ++u) {
    clusterable[u] = unitPatches[u] > 0;
    // Small on every axis, and not flat: a box around a lone flat polygon (a lamp under the
    // ceiling) only blocks or passes light, and its walls would straddle the slit behind it.
    for (int a = 0; a < 3; ++a)
      clusterable[u] = clusterable[u] && unitBounds[u].extent()[a] < 0.7 * all.extent()[a] + pad &&
                       unitBounds[u].extent()[a] > 2 * pad;
  }
  std::vector<Bounds> walls;
  for (const Patch& p : patches)
    if (!clusterable[unitOfPolygon[p.polygon]]) walls.push_back(patchBounds(p));
  Clustering clustering(patches, std::move(walls), pad);
  std::vector<std::vector<int>> leaves;
  size_t clusteredPatches = 0;
  for (int u = 0; u < unitCount; ++u) {
    if (!clusterable[u]) continue;
    leaves.push_back({clustering.addLeaf(unitBounds[u])});
    clusteredPatches += unitPatches[u];
  }
  const std::string units = scene.objectNames.size() > 1 ? "objects" : "connected components";
  if (leaves.empty()) {
    plan.reason = "scene too uniform for a hierarchy: all " + std::to_string(unitCount) + " " + units +
                  " are flat or span 70 % of the scene or more";
    return plan;
  }
  const double clusteredFraction = double(clusteredPatches) / double(patches.size());
  if (request.mode == HierarchyRequest::Mode::Auto && clusteredFraction < 0.1) {
    plan.reason = "scene too uniform for a hierarchy: the small " + units + " hold " +
                  std::to_string(int(std::lround(100 * clusteredFraction))) + " % of the patches (auto needs 10 %)";
    return plan;
  }

  // Only patches much smaller inside the boxes than outside call for other densities there.
  double areaIn = 0, areaOut = 0;
  size_t countOut = 0;
  for (const Patch& p : patches) {
    const bool in = clusterable[unitOfPolygon[p.polygon]];
    (in ? areaIn : areaOut) += p.area;
    countOut += in ? 0 : 1;
  }
  const double typicalIn = areaIn / double(clusteredPatches);
  const double typicalOut = countOut > 0 ? areaOut / double(countOut) : typicalIn;
  constexpr double kSmallerPatches = 10;
  if (request.mode == HierarchyRequest::Mode::Auto && typicalOut < kSmallerPatches * typicalIn) {
    char sizes[200];
    std::snprintf(sizes, sizeof sizes, "%.3g in the small %s against %.3g outside them, %.2g times smaller",
                  typicalIn, units.c_str(), typicalOut, typicalOut / typicalIn);
    plan.reason = std::string("patch sizes too alike for a hierarchy: typical patch area ") + sizes +
                  " (auto needs " + std::to_string(int(kSmallerPatches)) + ")";
    return plan;
  }

  std::vector<int> roots = clustering.mergeTouching(leaves, true);
  // auto: one level of boxes. A middle level averages power over two sets of regions on its
  // way in and out: on the office (1e6 lines) it raised the error from 0.070 to 0.075.
  const int wanted = request.mode == HierarchyRequest::Mode::Levels ? request.levels : 2;
  for (int level = 2; level < wanted && roots.size() > 1; ++level) roots = clustering.mergeClosestPairs(roots);

  std::vector<BoxSpec> specs;
  for (int r : roots) {
    specs.push_back({clustering.node(r).bounds.lo, clustering.node(r).bounds.hi, 0});
    collectSpecs(clustering, r, static_cast<int>(specs.size()), specs);
  }
  plan.hierarchy = layOut(patches, specs, request.vpGridOrDefault(), request.arGridOrDefault());
  plan.hierarchical = true;
  const int got = plan.hierarchy.levels;
  plan.reason = std::string(request.mode == HierarchyRequest::Mode::Auto ? "auto: " : "") + std::to_string(got) +
                " levels, " + std::to_string(plan.hierarchy.boxes.size() - 1) +
                (plan.hierarchy.boxes.size() == 2 ? " box around " : " boxes around ") +
                std::to_string(leaves.size()) + " small " + units + " holding " +
                std::to_string(int(std::lround(100 * clusteredFraction))) + " % of the patches";
  if (request.mode == HierarchyRequest::Mode::Levels && got < wanted)
    plan.reason += " (" + std::to_string(wanted) + " levels asked: there were too few boxes to merge further)";
  else if (request.mode == HierarchyRequest::Mode::Auto)
    plan.reason += ", " + std::to_string(int(std::lround(typicalOut / typicalIn))) +
                   " times smaller on average than the others' (auto takes one level of boxes: a middle level only "
                   "adds averaging)";
  return plan;
}

void shareLines(Hierarchy& hierarchy, std::int64_t lines, HierarchyRequest::Sharing sharing) {
  const int virtualPatchesPerBox = 6 * hierarchy.vpGrid * hierarchy.vpGrid;
  std::vector<double> share(hierarchy.boxes.size(), 0.0);
  std::vector<double> relativeDensity(hierarchy.boxes.size(), 1.0);  // Need: against the top box's
  double total = 0;
  for (size_t b = 0; b < hierarchy.boxes.size(); ++b) {
    const SubsceneBox& box = hierarchy.boxes[b];
    const double topArea = hierarchy.boxes[0].typicalPatchArea;
    if (b > 0)
      relativeDensity[b] = box.typicalPatchArea > 0 && topArea > 0
                               ? std::sqrt(topArea / box.typicalPatchArea)
                               : relativeDensity[box.parent];
    if (box.empty) continue;
    const double measure = lineMeasure(box.lo, box.hi);
    const double holds = double(box.patchCount) + double(box.childCount) * virtualPatchesPerBox;
    switch (sharing) {
      case HierarchyRequest::Sharing::Density: share[b] = measure; break;
      case HierarchyRequest::Sharing::Patches: share[b] = std::sqrt(measure * holds); break;
      case HierarchyRequest::Sharing::Need: share[b] = measure * relativeDensity[b]; break;
    }
    total += share[b];
  }
  std::int64_t given = 0;
  for (size_t b = 1; b < hierarchy.boxes.size(); ++b) {
    SubsceneBox& box = hierarchy.boxes[b];
    box.lineCount = static_cast<std::int64_t>(std::floor(double(lines) * share[b] / total));
    given += box.lineCount;
  }
  hierarchy.boxes[0].lineCount = lines - given;
  std::int64_t first = 0;
  for (SubsceneBox& box : hierarchy.boxes) {
    box.firstLine = first;
    first += box.lineCount;
    box.lineWeight = box.lineCount > 0 ? lineMeasure(box.lo, box.hi) / double(box.lineCount) : 0;
  }
  hierarchy.lineCount = first;
}

std::string sharingRule(HierarchyRequest::Sharing sharing) {
  switch (sharing) {
    case HierarchyRequest::Sharing::Density:
      return "density: lines per subscene in proportion to half its box's surface M (one density everywhere)";
    case HierarchyRequest::Sharing::Patches:
      return "patches: lines per subscene in proportion to sqrt(M x patches held)";
    case HierarchyRequest::Sharing::Need:
      return "need: a box's density is the top's times the square root of how much smaller its patches are";
  }
  return "";
}

}  // namespace radiosity
