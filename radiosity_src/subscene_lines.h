// Locally global lines: each subscene casts its own lines on its own sphere, clipped to its
// box. A line of subscene S is stored once as the sorted list of what it meets inside S: the
// patches (outside S's inner boxes), the inner boxes as single elements (their interiors are
// ignored: their own lines cover them), and S's own virtual walls at both ends.
#pragma once

#include <cstdint>
#include <vector>

#include "embree_scene.h"
#include "subscene_hierarchy.h"

namespace radiosity {

enum class ElementKind : std::int32_t {
  LineStart = 0,    // a: the subscene, b: unused; starts each stored line
  Patch = 1,        // a: the patch, b: 1 when its front faces along the line, else 0
  InnerBox = 2,     // a: the region where the line enters the inner box, b: where it leaves
  OwnWallNear = 3,  // a: the region of the subscene's wall at the line's start
  OwnWallFar = 4,   // a: the region of the subscene's wall at the line's end
};

struct LineElement {
  ElementKind kind;
  std::int32_t a;
  std::int32_t b;
};

// The elements of global lines [firstLine, firstLine + count), in line order. A line that
// misses its box, or meets nothing in the top box, is not stored.
std::vector<LineElement> castSubsceneLines(const EmbreeScene& bvh, const std::vector<Patch>& patches,
                                           const Hierarchy& hierarchy, std::uint64_t seed, std::int64_t firstLine,
                                           std::int64_t count);

// What the iterations divide by, summed over stored lines: per patch the line weight of every
// crossing (each crossing shoots once, in the direction its front faces); per region the lines
// entering a box there (its own lines, one per direction) and the lines of the parent leaving
// the box there.
void countSubsceneCrossings(const std::vector<LineElement>& elements, const Hierarchy& hierarchy,
                            std::vector<double>& crossingWeight, std::vector<double>& entering,
                            std::vector<double>& leaving);

}  // namespace radiosity
