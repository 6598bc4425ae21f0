#include "run_resources.h"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <limits>
#include <sstream>

#include "global_lines.h"
#include "hierarchy/region_grids.h"
#include "hierarchy/subscene_hierarchy.h"
#include "mesh.h"
#include "patch.h"
#include "polygon_geometry.h"

namespace radiosity {
namespace {

// Peak bytes per item, measured on the built-in scenes (about 650 bytes per patch with all three
// outputs, 8 per stored transfer) and rounded up: vectors grow by doubling, Embree's build needs
// room of its own, and the outputs render from a second BVH.
constexpr double kBytesPerPatch = 1000;
constexpr double kBytesPerTransfer = 16;
// Hierarchical lines are stored as 16-byte hops (line_hops.h), with their crossings of virtual
// walls about 1.5 per crossing a flat line would store, in vectors that grow by doubling.
constexpr double kBytesPerHop = 2 * 1.5 * 16;
// Per region: five doubles and two indices, six doubles per channel (power in transit), and
// the region frames built while transmittances are measured.
constexpr double kBytesPerRegion = 256;
constexpr double kBytesPerPixel = 40;  // linear RGB in doubles, luminance, sRGB bytes, the PNG
constexpr double kBaseBytes = 32e6;    // the program, Embree and the libraries

bool anyReflects(const Scene& scene) {
  for (const Material& m : scene.materials)
    if (m.reflects()) return true;
  return false;
}

std::string gigabytes(double bytes) {
  char text[32];
  std::snprintf(text, sizeof text, bytes < 100e9 ? "%.1f GB" : "%.0f GB", bytes / 1e9);
  return text;
}

// The number after `key` in a "key value" text file such as /proc/meminfo; -1 when absent.
double numberAfter(const std::string& path, const std::string& key) {
  std::ifstream in(path);
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream fields(line);
    std::string name;
    double value = 0;
    if (fields >> name >> value && name == key) return value;
  }
  return -1;
}

// The whole content of a one-number file such as /sys/fs/cgroup/memory.max; -1 when absent or
// not a number ("max": no limit).
double numberIn(const std::string& path) {
  std::ifstream in(path);
  double value = 0;
  return in >> value ? value : -1;
}

}  // namespace

ResourceEstimate estimateResources(const Scene& scene, const SolverOptions& options, std::int64_t imagePixels) {
  ResourceEstimate need;
  need.patches = estimatedPatchCount(scene, options.patchArea);
  if (anyReflects(scene)) {  // else no line is cast
    double area = 0;
    for (const Polygon& polygon : scene.polygons) area += polygonArea(polygon.corners);
    need.storedCrossings = expectedCrossings(double(options.lines), area, boundingSphere(scene.polygons));
  }
  const bool hierarchical = options.hierarchy.mode != HierarchyRequest::Mode::Off;
  need.bytes = kBaseBytes + kBytesPerPatch * need.patches +
               (hierarchical ? kBytesPerHop : kBytesPerTransfer) * need.storedCrossings +
               kBytesPerPixel * double(imagePixels);
  return need;
}

void addHierarchyRegions(ResourceEstimate& need, const Scene& scene, const HierarchyPlan& plan,
                         const SolverOptions& options) {
  if (!plan.hierarchical || !anyReflects(scene)) return;
  Hierarchy hierarchy = plan.hierarchy;
  if (options.hierarchy.gridsByBudget()) {  // as the solver will size them
    shareLines(hierarchy, options.lines, options.hierarchy.sharing);
    sizeRegionGrids(hierarchy);
  }
  const double grid = double(hierarchy.vpGrid) * hierarchy.arGrid;
  // In doubles: the hierarchy's own 32-bit count may have wrapped.
  need.regions = double(hierarchy.boxes.size() - 1) * 6 * grid * grid;
  need.bytes += kBytesPerRegion * need.regions;
}

AvailableMemory availableMemory() {
  AvailableMemory available;
  const double kilobytes = numberAfter("/proc/meminfo", "MemAvailable:");
  if (kilobytes >= 0) {
    available = {kilobytes * 1024, "MemAvailable"};
  } else {
    available = {double(sysconf(_SC_AVPHYS_PAGES)) * double(sysconf(_SC_PAGESIZE)), "free physical memory"};
  }
  const double limit = numberIn("/sys/fs/cgroup/memory.max");
  const double used = numberIn("/sys/fs/cgroup/memory.current");
  if (limit >= 0 && used >= 0 && limit - used < available.bytes)
    available = {std::max(0.0, limit - used), "the cgroup's memory.max less memory.current"};
  return available;
}

void requireResources(const ResourceEstimate& need, const AvailableMemory& available) {
  char counts[160];
  std::snprintf(counts, sizeof counts, "%.3g patches, %.3g stored line crossings", need.patches,
                need.storedCrossings);
  if (need.regions > 0)
    std::snprintf(counts + std::strlen(counts), sizeof counts - std::strlen(counts), ", %.3g angular regions",
                  need.regions);
  // Patch and region indices are 32-bit (in the stored transfers, in Embree, in the hierarchy).
  constexpr double kMostIndexed = std::numeric_limits<std::int32_t>::max();
  if (need.patches > kMostIndexed)
    throw InputError("the run would cut " + std::string(counts) + "; the solver indexes at most 2^31 - 1 patches " +
                     "(raise --patch-area)");
  if (need.regions > kMostIndexed)
    throw InputError("the run would lay out " + std::string(counts) + "; the solver indexes at most 2^31 - 1 " +
                     "regions (lower --vp-grid or --ar-grid)");
  if (need.bytes > available.bytes)
    throw InputError("the run needs about " + gigabytes(need.bytes) + " of memory (" + counts + ") but " +
                     gigabytes(available.bytes) + " is available (" + available.source +
                     "): raise --patch-area or lower --lines" +
                     (need.regions > 0 ? ", --vp-grid or --ar-grid" : ""));
}

}  // namespace radiosity
