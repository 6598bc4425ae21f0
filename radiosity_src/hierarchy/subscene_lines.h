// Locally global lines: each subscene casts its own lines, drawn on its own box
// (subsceneLine). A line of subscene S is stored once as the sorted list of what it meets
// inside S: the patches (outside S's inner boxes), the inner boxes as single elements (their
// interiors are ignored: their own lines cover them), and S's own virtual walls at both ends.
#pragma once

#include <cstdint>
#include <vector>

#include "embree_scene.h"
#include "hierarchy/subscene_hierarchy.h"
#include "hierarchy/virtual_walls.h"
#include "line_casting.h"

namespace radiosity {

enum class ElementKind : std::uint8_t {
  LineStart = 0,    // a: the subscene, b: unused; starts each stored line
  Patch = 1,        // a: the patch, b: 1 when its front faces along the line, else 0
  InnerBox = 2,     // a: the region where the line enters the inner box, b: where it leaves
  OwnWallNear = 3,  // a: the region of the subscene's wall at the line's start
  OwnWallFar = 4,   // a: the region of the subscene's wall at the line's end
};

// Where the first patch a line meets going into a box from a virtual wall is met from behind
// (the wall's point is inside a solid, like a wall through the foot of a table leg, or faces
// the back of an open plate), no power can come out of the box there, and power going in
// meets the back of that face, where it is lost as in the flat solver. The parent's lines
// record this per crossing (one first-hit query per wall crossed) and block such power line
// by line; the box's own lines that start so shoot nothing and do not count in the
// transmittance, which is then that of the lines that do not meet a back first.
enum InsideFlags : std::uint8_t {
  kNearInside = 1,  // OwnWallNear, OwnWallFar, or the entry (near) wall of an InnerBox
  kFarInside = 2,   // the exit (far) wall of an InnerBox
};

struct LineElement {
  ElementKind kind;
  std::uint8_t inside;  // InsideFlags
  std::int32_t a;
  std::int32_t b;
};

// Whether travelling forward (or backward) through an InnerBox element enters, or leaves,
// it at such a point.
inline bool entersInside(const LineElement& e, bool forward) { return e.inside & (forward ? kNearInside : kFarInside); }
inline bool leavesInside(const LineElement& e, bool forward) { return e.inside & (forward ? kFarInside : kNearInside); }

// Casts the lines of a hierarchy one at a time, each into the elements it is stored as. A line
// that misses its box, or meets nothing in it, is not stored; one that crosses a box meeting
// nothing adds 1 to `entering` and to `directWeight` at both its walls (a direct line each way).
class SubsceneLineCaster {
 public:
  SubsceneLineCaster(const EmbreeScene& bvh, const std::vector<Patch>& patches, const Hierarchy& hierarchy,
                     std::uint64_t seed, std::vector<double>& entering, std::vector<double>& directWeight);

  // The elements of global line `line`, its LineStart first, or none when it is not stored;
  // valid until the next call.
  const std::vector<LineElement>& cast(std::int64_t line);

 private:
  struct InnerCrossing {
    BoxSpan span;
    std::int32_t box;
  };
  // Whether the line misses the box's circumscribed sphere, so the box too: found without the
  // six divisions of spanThroughBox (most of the top's lines miss a given inner box).
  bool missesSphere(const Line& line, std::int32_t box) const;

  const EmbreeScene& bvh_;
  const std::vector<Patch>& patches_;
  const Hierarchy& hierarchy_;
  const std::uint64_t seed_;
  const double tolerance_;  // crossings closer than this along a line are one (mergeCoincident)
  std::vector<double>& entering_;
  std::vector<double>& directWeight_;
  std::vector<BoundingSphere> spheres_;  // per box, circumscribed
  std::vector<Vec3> normals_;            // per patch: what a hit's facing needs, packed
  // Scratch kept between lines.
  std::vector<LineElement> elements_;
  std::vector<InnerCrossing> inner_;
  std::vector<RayHit> hits_;
  std::vector<Crossing> crossings_;
};

// The elements of global lines [firstLine, firstLine + count), in line order (SubsceneLineCaster).
std::vector<LineElement> castSubsceneLines(const EmbreeScene& bvh, const std::vector<Patch>& patches,
                                           const Hierarchy& hierarchy, std::uint64_t seed, std::int64_t firstLine,
                                           std::int64_t count, std::vector<double>& entering,
                                           std::vector<double>& directWeight);

// What the iterations divide by, summed over stored lines: per patch the line weight of every
// crossing (each crossing shoots once, in the direction its front faces); per region the lines
// entering a box there (its own lines, one per direction) and the lines of the parent leaving
// the box there, both only where the wall's point is not inside a solid.
void countSubsceneCrossings(const std::vector<LineElement>& elements, const Hierarchy& hierarchy,
                            std::vector<double>& crossingWeight, std::vector<double>& entering,
                            std::vector<double>& leaving);

}  // namespace radiosity
