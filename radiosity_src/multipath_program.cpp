// The multipath radiosity solver as an annotated program: one state struct, one program
// function made of control flow and blocks (docs/DESIGN.md). g++ ignores the pragmas and
// this is the sequential solver; msspc turns it into the cluster solver in generated/.
#include <algorithm>
#include <atomic>
#include <memory>

#include <mssp/progress.h>

#include "colour_table.h"
#include "embree_scene.h"
#include "first_shot.h"
#include "hierarchy/hierarchical_exchange.h"
#include "hierarchy/line_hops.h"
#include "hierarchy/region_grids.h"
#include "hierarchy/transmittance.h"
#include "line_casting.h"
#include "mesh.h"
#include "power_exchange.h"
#include "setting_words.h"
#include "solver.h"
#include "stopwatch.h"

namespace radiosity {

// Scalars fixed before the program starts.
struct SolverSettings {
  std::int64_t lines = 0;              // global lines cast and stored
  std::int64_t linesPerBundle = 0;
  std::int64_t bundleCount = 0;
  std::int64_t firstShotRays = 0;
  std::int64_t firstShotBundleCount = 0;
  std::int64_t maxIterations = 0;
  std::uint64_t seed = 0;
  std::int32_t channels = 3;
  UnshotMode unshotMode = UnshotMode::Immediate;
  ShareBy shareBy = ShareBy::ActualCrossings;
  bool iterate = true;        // some surface reflects: indirect light exists
  bool hierarchical = false;  // lines per subscene through virtual walls (else the flat solver)
  double tolerance = 0;
};

#pragma mssp state
struct MultipathState {
  SolverSettings settings;
  std::uint64_t geometryId = 0;  // identifies `patches`, so the scene BVH is built once per geometry
  std::vector<Patch> patches;
  BoundingSphere sphere;
  std::vector<double> reflectance;  // per patch and channel
  std::vector<double> emission;     // per patch and channel, W/m^2
  EmitterTable emitters;

  std::vector<std::vector<Transfer>> bundles;  // row b: the transfers of the lines of bundle b
  std::vector<double> crossings;               // per patch: stored lines leaving its front
  std::vector<double> shareDivisor;            // per patch

  std::vector<double> power;             // reflected power per patch and channel (W)
  std::vector<double> unshot;            // to be shot in the next iteration
  std::vector<double> received;          // received in this iteration
  std::vector<double> sharePerCrossing;  // deferred form: power per crossing, this iteration
  double emittedPower = 0;
  double unshotLeft = 0;
  double strandedPower = 0;
  std::int64_t iterations = 0;

  double firstShotSeconds = 0, castSeconds = 0, iterationSeconds = 0;
  double bvhSeconds = 0;  // building the scene's BVH, on each node that built one (not in the stages above)
  std::int64_t transfersStored = 0;  // the rows' lengths summed as they are cast (the rows are scratch)

  // The hierarchy (settings.hierarchical): subscenes, their lines, and per angular region
  // (r * channels + c for power) the tables and the power in transit through virtual walls.
  Hierarchy hierarchy;
  std::vector<std::vector<Hop>> hopRows;           // row b: the lines of bundle b, compiled into hops
  std::vector<double> crossingWeight;              // per patch: line weight of its crossings
  std::vector<double> entering, leaving, directWeight, transmittance, incomingDivisor;
  std::vector<std::int32_t> incomingTarget, outgoingTarget;
  std::vector<double> incomingUnshot, outgoingUnshot, incomingReceived, outgoingReceived;
  std::vector<double> incomingShare, outgoingShare;
  double strandedInTransit = 0;  // deposited in a region nothing can shoot from
};

#pragma mssp cached(patches, geometryId)
const EmbreeScene& sceneBvh(const MultipathState& s);

const EmbreeScene& sceneBvh(const MultipathState& s) {
  static std::unique_ptr<EmbreeScene> bvh;
  static std::uint64_t builtFor = 0;
  if (!bvh || builtFor != s.geometryId) {
    bvh = std::make_unique<EmbreeScene>(s.patches);
    builtFor = s.geometryId;
  }
  return *bvh;
}

// The size of the last bundle of `total` items cut into bundles of `size`.
std::int64_t bundleLength(std::int64_t total, std::int64_t size, std::int64_t bundle) {
  return std::min(size, total - bundle * size);
}

#pragma mssp program scratch(bundles, hopRows)
void solveMultipath(MultipathState& s) {
  // Direct light: rays from the emitters.
#pragma mssp parallel_for first_shot chunk(1) reduce(+: received, firstShotSeconds, bvhSeconds)
  for (std::int64_t b = 0; b < s.settings.firstShotBundleCount; ++b) {
    const Stopwatch bvhWatch;  // the first call on a node builds the BVH; later ones find it
    const EmbreeScene& bvh = sceneBvh(s);
    s.bvhSeconds += bvhWatch.seconds();
    const Stopwatch watch;
    const int channels = s.settings.channels;
    const FirstShotScene scene{bvh, s.patches, {s.emission, channels}, {s.reflectance, channels}, s.emitters, s.sphere};
    const RayRange rays{s.settings.seed, s.settings.firstShotRays, b * s.settings.linesPerBundle,
                        bundleLength(s.settings.firstShotRays, s.settings.linesPerBundle, b)};
    shootFromEmitters(scene, rays, {s.received, channels});
    s.firstShotSeconds += watch.seconds();
  }

#pragma mssp block accept_first_shot
  s.unshotLeft = absorbReceived(s.received, s.power, s.unshot);

  if (s.settings.iterate && s.settings.hierarchical) {
    // Locally global lines of every subscene, numbered globally, cast once.
#pragma mssp parallel_for cast_subscene_lines chunk(1) reduce(+: crossingWeight, entering, leaving, directWeight, castSeconds, transfersStored, bvhSeconds)
    for (std::int64_t b = 0; b < s.settings.bundleCount; ++b) {
      const Stopwatch bvhWatch;
      const EmbreeScene& bvh = sceneBvh(s);
      s.bvhSeconds += bvhWatch.seconds();
      const Stopwatch watch;
      s.hopRows[b] =
          castSubsceneHops(bvh, s.patches, s.hierarchy, s.settings.seed, b * s.settings.linesPerBundle,
                           bundleLength(s.settings.lines, s.settings.linesPerBundle, b),
                           {s.crossingWeight, s.entering, s.leaving, s.directWeight});
      s.transfersStored += static_cast<std::int64_t>(s.hopRows[b].size());
      s.castSeconds += watch.seconds();
      mssp::report_progress("casting lines", b + 1, s.settings.bundleCount);
    }

    // Transmittance per angular region, deepest boxes first (a line crossing a deeper box
    // counts that box's transmittance).
#pragma mssp sequential_for transmittance_levels
    for (std::int32_t level = s.hierarchy.levels - 1; level >= 1; --level) {
      const RegionCrossings crossings{s.entering, s.leaving};
      const RegionTables tables{s.directWeight, s.transmittance, s.incomingTarget, s.outgoingTarget};
      transmittanceOfLevel(level, s.hopRows, s.hierarchy, crossings, tables);
    }

#pragma mssp block hierarchy_divisors
    {
      s.shareDivisor = subsceneShareDivisors(s.settings.shareBy, s.crossingWeight, s.patches);
      s.incomingDivisor = incomingDivisors(s.entering, s.directWeight);
    }

    while (s.unshotLeft > s.settings.tolerance * s.emittedPower && s.iterations < s.settings.maxIterations) {
#pragma mssp block hierarchy_shares
      {
        const int channels = s.settings.channels;
        s.sharePerCrossing = sharesPerCrossing({s.unshot, channels}, s.shareDivisor, s.strandedPower);
        s.incomingShare = sharesPerCrossing({s.incomingUnshot, channels}, s.incomingDivisor, s.strandedPower);
        s.outgoingShare = sharesPerCrossing({s.outgoingUnshot, channels}, s.leaving, s.strandedPower);
      }
      if (s.settings.unshotMode == UnshotMode::Deferred) {
#pragma mssp parallel_for hierarchy_deferred_exchange chunk(1) reduce(+: received, incomingReceived, outgoingReceived, strandedInTransit, iterationSeconds)
        for (std::int64_t b = 0; b < s.settings.bundleCount; ++b) {
          const Stopwatch watch;
          const int channels = s.settings.channels;
          const RegionRouting routing{s.transmittance, s.incomingTarget, s.outgoingTarget};
          const HierarchyPower<ConstColours> shares{
              {s.sharePerCrossing, channels}, {s.incomingShare, channels}, {s.outgoingShare, channels}};
          const HierarchyPower<Colours> received{
              {s.received, channels}, {s.incomingReceived, channels}, {s.outgoingReceived, channels}};
          exchangeDeferred(s.hopRows[b], s.hierarchy, routing, shares, {s.reflectance, channels}, received,
                           s.strandedInTransit);
          s.iterationSeconds += watch.seconds();
        }

#pragma mssp block hierarchy_deferred_absorb
        {
          const int channels = s.settings.channels;
          const HierarchyPower<Colours> received{
              {s.received, channels}, {s.incomingReceived, channels}, {s.outgoingReceived, channels}};
          const HierarchyPower<Colours> unshot{
              {s.unshot, channels}, {s.incomingUnshot, channels}, {s.outgoingUnshot, channels}};
          s.unshotLeft = absorbHierarchical(received, {s.power, channels}, unshot);
          s.strandedPower += s.strandedInTransit;
          s.strandedInTransit = 0;
          s.iterations += 1;
        }
      } else {
#pragma mssp block hierarchy_immediate_iteration
        {
          const Stopwatch watch;
          const int channels = s.settings.channels;
          const RegionRouting routing{s.transmittance, s.incomingTarget, s.outgoingTarget};
          const FreshDivisors divisors{s.shareDivisor, s.incomingDivisor, s.leaving};
          const HierarchyPower<ConstColours> shares{
              {s.sharePerCrossing, channels}, {s.incomingShare, channels}, {s.outgoingShare, channels}};
          const HierarchyPower<Colours> unshot{
              {s.unshot, channels}, {s.incomingUnshot, channels}, {s.outgoingUnshot, channels}};
          s.unshotLeft = exchangeImmediate(s.hopRows, s.hierarchy, routing, divisors, shares, {s.reflectance, channels},
                                           unshot, {s.power, channels}, s.strandedPower);
          s.iterations += 1;
          s.iterationSeconds += watch.seconds();
        }
      }
    }
  } else if (s.settings.iterate) {
    // Global lines, cast once; their transfers are reused by every iteration.
#pragma mssp parallel_for cast_lines chunk(1) reduce(+: crossings, castSeconds, transfersStored, bvhSeconds)
    for (std::int64_t b = 0; b < s.settings.bundleCount; ++b) {
      const Stopwatch bvhWatch;
      const EmbreeScene& bvh = sceneBvh(s);
      s.bvhSeconds += bvhWatch.seconds();
      const Stopwatch watch;
      s.bundles[b] = castLines(bvh, s.patches, s.sphere, s.settings.seed, b * s.settings.linesPerBundle,
                               bundleLength(s.settings.lines, s.settings.linesPerBundle, b));
      countCrossings(s.bundles[b], s.crossings);
      s.transfersStored += static_cast<std::int64_t>(s.bundles[b].size());
      s.castSeconds += watch.seconds();
      mssp::report_progress("casting lines", b + 1, s.settings.bundleCount);
    }

#pragma mssp block share_divisors
    s.shareDivisor = shareDivisors(s.settings.shareBy, s.crossings, s.patches,
                                   static_cast<double>(s.settings.lines), s.sphere);

    // Indirect light: iterate until the unshot power left is small.
    while (s.unshotLeft > s.settings.tolerance * s.emittedPower && s.iterations < s.settings.maxIterations) {
      if (s.settings.unshotMode == UnshotMode::Deferred) {
#pragma mssp block deferred_shares
        s.sharePerCrossing = sharesPerCrossing({s.unshot, s.settings.channels}, s.shareDivisor, s.strandedPower);

#pragma mssp parallel_for deferred_exchange chunk(1) reduce(+: received, iterationSeconds)
        for (std::int64_t b = 0; b < s.settings.bundleCount; ++b) {
          const Stopwatch watch;
          const int channels = s.settings.channels;
          shootDeferred(s.bundles[b], {s.sharePerCrossing, channels}, {s.reflectance, channels}, {s.received, channels});
          s.iterationSeconds += watch.seconds();
        }

#pragma mssp block deferred_absorb
        {
          s.unshotLeft = absorbReceived(s.received, s.power, s.unshot);
          s.iterations += 1;
        }
      } else {
#pragma mssp block immediate_iteration
        {
          const Stopwatch watch;
          const int channels = s.settings.channels;
          s.sharePerCrossing = sharesPerCrossing({s.unshot, channels}, s.shareDivisor, s.strandedPower);
          s.unshotLeft = shootImmediate(s.bundles, {s.sharePerCrossing, channels}, s.shareDivisor,
                                        {s.reflectance, channels}, {s.unshot, channels}, {s.power, channels});
          s.iterations += 1;
          s.iterationSeconds += watch.seconds();
        }
      }
    }
  }
}

namespace {

bool allGrey(const Scene& scene) {
  return std::all_of(scene.materials.begin(), scene.materials.end(), [](const Material& m) { return m.isGrey(); });
}

std::uint64_t newGeometryId() {
  static std::atomic<std::uint64_t> next{1};
  return next++;
}

// The hierarchy the run uses: boxes given by the caller, or what planHierarchy decides.
HierarchyPlan chooseHierarchy(const Scene& scene, const std::vector<Patch>& patches, const SolverOptions& options) {
  if (options.hierarchy.mode == HierarchyRequest::Mode::Off || options.explicitBoxes.empty())
    return planHierarchy(scene, patches, options.hierarchy);
  HierarchyPlan plan;
  plan.hierarchical = true;
  plan.hierarchy = hierarchyFromBoxes(patches, options.explicitBoxes, options.hierarchy.vpGridOrDefault(),
                                      options.hierarchy.arGridOrDefault());
  plan.reason = std::to_string(plan.hierarchy.levels) + " levels, " + std::to_string(options.explicitBoxes.size()) +
                " boxes given by the caller";
  return plan;
}

void allocateHierarchy(MultipathState& s, HierarchyPlan& plan, std::int64_t lines, const HierarchyRequest& request) {
  shareLines(plan.hierarchy, lines, request.sharing);
  if (request.gridsByBudget()) sizeRegionGrids(plan.hierarchy);
  s.hierarchy = plan.hierarchy;
  s.settings.hierarchical = true;
  s.hopRows.resize(s.settings.bundleCount);
  s.crossingWeight.assign(s.patches.size(), 0);
  const size_t regions = static_cast<size_t>(s.hierarchy.regionCount);
  for (auto* field : {&s.entering, &s.leaving, &s.directWeight, &s.incomingDivisor}) field->assign(regions, 0);
  s.transmittance.assign(regions, 1);
  s.incomingTarget.assign(regions, -1);
  s.outgoingTarget.assign(regions, -1);
  for (auto* field : {&s.incomingUnshot, &s.outgoingUnshot, &s.incomingReceived, &s.outgoingReceived,
                      &s.incomingShare, &s.outgoingShare})
    field->assign(regions * s.settings.channels, 0);
}

MultipathState initialState(const Scene& scene, const SolverOptions& options, PreparedScene& prepared,
                            HierarchyPlan& plan) {
  MultipathState s;
  s.patches = std::move(prepared.patches);
  s.geometryId = newGeometryId();
  s.sphere = boundingSphere(s.patches);
  const size_t patchCount = s.patches.size();

  SolverSettings& settings = s.settings;
  settings.channels = allGrey(scene) ? 1 : 3;
  const int channels = settings.channels;
  s.reflectance.resize(patchCount * channels);
  s.emission.resize(patchCount * channels);
  const Colours reflectance(s.reflectance, channels), emission(s.emission, channels);
  bool anyReflects = false;
  for (size_t p = 0; p < patchCount; ++p) {
    const Material& m = scene.materials[s.patches[p].material];
    anyReflects = anyReflects || m.reflects();
    for (int c = 0; c < channels; ++c) {
      reflectance[p][c] = m.reflectance[c];
      emission[p][c] = m.emission[c];
      s.emittedPower += m.emission[c] * s.patches[p].area;
    }
  }
  if (s.emittedPower <= 0)
    throw InputError(scene.source + ": no face emits light (give some material a Ke > 0): nothing to solve");

  settings.lines = options.lines;
  settings.linesPerBundle = options.linesPerBundle;
  settings.firstShotRays = options.firstShotLines >= 0 ? options.firstShotLines : options.lines;
  settings.firstShotBundleCount = (settings.firstShotRays + settings.linesPerBundle - 1) / settings.linesPerBundle;
  settings.iterate = anyReflects;
  settings.bundleCount = settings.iterate ? (settings.lines + settings.linesPerBundle - 1) / settings.linesPerBundle : 0;
  settings.maxIterations = options.maxIterations;
  settings.seed = options.seed;
  settings.unshotMode = options.unshot;
  settings.shareBy = options.shareBy;
  settings.tolerance = options.tolerance;

  s.emitters = tabulateEmitters(s.patches, emission, settings.firstShotRays);
  plan = std::move(prepared.plan);
  if (plan.hierarchical && !settings.iterate) {
    plan.hierarchical = false;
    plan.reason = "no indirect light, so no lines and no hierarchy";
  }
  if (plan.hierarchical) allocateHierarchy(s, plan, settings.lines, options.hierarchy);
  else s.bundles.resize(settings.bundleCount);
  s.crossings.assign(patchCount, 0);
  for (auto* field : {&s.power, &s.unshot, &s.received, &s.sharePerCrossing}) field->assign(patchCount * channels, 0);
  return s;
}

HierarchySummary summarizeHierarchy(const MultipathState& s, const HierarchyPlan& plan) {
  HierarchySummary h;
  h.hierarchical = plan.hierarchical;
  h.reason = plan.reason;
  if (!plan.hierarchical) return h;
  const Hierarchy& hierarchy = s.hierarchy;
  h.levels = hierarchy.levels;
  h.boxes = static_cast<int>(hierarchy.boxes.size()) - 1;
  h.vpGrid = hierarchy.vpGrid;
  h.arGrid = hierarchy.arGrid;
  h.virtualPatches = h.boxes * 6 * hierarchy.vpGrid * hierarchy.vpGrid;
  h.regions = hierarchy.regionCount;
  double transmittanceSum = 0;
  for (std::int32_t r = 0; r < hierarchy.regionCount; ++r) {
    if (s.entering[r] == 0) h.regionsWithoutLines += 1;
    transmittanceSum += s.transmittance[r];
  }
  h.meanTransmittance = hierarchy.regionCount > 0 ? transmittanceSum / hierarchy.regionCount : 1;
  for (const SubsceneBox& box : hierarchy.boxes)
    h.subscenes.push_back({box.level, box.parent, box.lineCount, box.patchCount, box.childCount, box.empty,
                           box.lo, box.hi});
  return h;
}

RunSummary summarize(const MultipathState& s, const Scene& scene, const SolverOptions& options,
                     const HierarchyPlan& plan) {
  RunSummary summary;
  summary.patches = static_cast<std::int64_t>(s.patches.size());
  summary.channels = s.settings.channels;
  summary.firstShotRays = s.settings.firstShotRays;
  summary.linesCast = s.settings.iterate ? s.settings.lines : 0;
  summary.transfersStored = s.transfersStored;
  summary.hierarchy = summarizeHierarchy(s, plan);
  summary.iterations = s.iterations;
  summary.emittedPower = s.emittedPower;
  summary.unshotPowerLeft = s.unshotLeft;
  summary.strandedPower = s.strandedPower;
  summary.firstShotSeconds = s.firstShotSeconds;
  summary.castSeconds = s.castSeconds;
  summary.iterationSeconds = s.iterationSeconds;
  summary.bvhSeconds = s.bvhSeconds;

  auto& effects = summary.effects;
  effects.push_back("first shot: " + std::to_string(s.settings.firstShotRays) + " rays from " +
                    std::to_string(s.emitters.patch.size()) + " emitting patches (direct light)");
  if (s.settings.iterate) {
    effects.push_back(std::string("multipath: ") + std::to_string(s.iterations) + " iterations, " +
                      wordFor(options.unshot) + " unshot power (indirect light)");
  } else {
    effects.push_back("multipath skipped: every reflectance is zero, so there is no indirect light");
  }
  effects.push_back(s.settings.channels == 1 ? "one channel: every material is grey"
                                             : "three channels: some material is coloured");
  if (plan.hierarchical) {
    const HierarchySummary& h = summary.hierarchy;
    effects.push_back("hierarchy: " + plan.reason + "; " + std::to_string(h.virtualPatches) + " virtual patches, " +
                      std::to_string(h.regions) + " angular regions (" + std::to_string(h.regionsWithoutLines) +
                      " crossed by no line: transmittance interpolated), lines shared by " +
                      sharingRule(options.hierarchy.sharing));
  } else {
    effects.push_back("flat multipath: " + plan.reason);
  }
  if (scene.droppedDegenerateFaces > 0)
    effects.push_back(std::to_string(scene.droppedDegenerateFaces) + " zero-area faces dropped");
  return summary;
}

}  // namespace

PreparedScene prepareScene(const Scene& scene, const SolverOptions& options) {
  PreparedScene prepared;
  const Stopwatch meshWatch;
  prepared.patches = meshScene(scene, options.patchArea);
  prepared.meshSeconds = meshWatch.seconds();
  const Stopwatch planWatch;
  prepared.plan = chooseHierarchy(scene, prepared.patches, options);
  prepared.planSeconds = planWatch.seconds();
  return prepared;
}

Solution solve(const Scene& scene, const SolverOptions& options) {
  return solve(scene, options, prepareScene(scene, options));
}

Solution solve(const Scene& scene, const SolverOptions& options, PreparedScene prepared) {
  HierarchyPlan plan;
  const double meshSeconds = prepared.meshSeconds, planSeconds = prepared.planSeconds;
  const Stopwatch prepareWatch;
  MultipathState s = initialState(scene, options, prepared, plan);
  const double prepareSeconds = planSeconds + prepareWatch.seconds();
  solveMultipath(s);

  Solution solution;
  solution.summary = summarize(s, scene, options, plan);
  solution.summary.meshSeconds = meshSeconds;
  solution.summary.prepareSeconds = prepareSeconds;
  const int channels = s.settings.channels;
  const ConstColours emission(s.emission, channels), power(s.power, channels);
  solution.radiosity.resize(s.patches.size());
  for (size_t p = 0; p < s.patches.size(); ++p)
    for (int c = 0; c < 3; ++c) {
      const int channel = channels == 1 ? 0 : c;  // a grey scene's one channel is all three
      solution.radiosity[p][c] = emission[p][channel] + power[p][channel] / s.patches[p].area;
    }
  solution.patches = std::move(s.patches);
  return solution;
}

}  // namespace radiosity
