// Lines to transfers: each crossing of a patch's front by a global line becomes one Transfer,
// from that patch to the patch its front faces along the line (or to nothing).
#pragma once

#include <cstdint>
#include <vector>

#include "embree_scene.h"
#include "global_lines.h"

namespace radiosity {

// Power leaving `from`'s front along a line lands on `to`'s front; to == kNowhere when it
// escapes the scene or meets the back of a one-sided face (where it is absorbed).
struct Transfer {
  std::int32_t from;
  std::int32_t to;
};
constexpr std::int32_t kNowhere = -1;

// One place where a line crosses a patch, at `distance` along it.
struct Crossing {
  double distance;
  std::int32_t patch;
  bool leavesFront;  // the patch's front faces along the line's direction
};

// Sorts crossings by distance and merges coincident ones (closer than `tolerance`): within a
// cluster, one of each facing survives, so a line through an edge of one surface counts once.
// Two surfaces in contact (back to back: normals more than 120 degrees apart) exchange nothing:
// the arriving one comes first. Otherwise the line passes an edge where two surfaces meet at
// an angle, and the two keep their order along the line: a line cutting a room's corner from
// outside leaves the first wall's front and lands on the second's (arriving first, the power
// the first wall shot along it left the room).
void mergeCoincident(std::vector<Crossing>& crossings, const std::vector<Patch>& patches, double tolerance);

// Appends the transfers of one line. Coincident crossings (closer than `tolerance` along the line:
// a line through a shared edge or vertex) count once.
void appendTransfers(const EmbreeScene& bvh, const std::vector<Patch>& patches, const Line& line,
                     double tolerance, std::vector<Transfer>& transfers);

// Transfers of the lines [firstLine, firstLine + count) in line order, crossings along each
// line in order.
std::vector<Transfer> castLines(const EmbreeScene& bvh, const std::vector<Patch>& patches,
                                const BoundingSphere& sphere, std::uint64_t seed,
                                std::int64_t firstLine, std::int64_t count);

// Adds one per transfer to crossings[from] (the actual count of lines leaving each patch).
void countCrossings(const std::vector<Transfer>& transfers, std::vector<double>& crossings);

}  // namespace radiosity
