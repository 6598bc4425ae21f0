// The line-casting stage (lines to sorted, merged transfers) against a bare Embree all-hits
// loop over the same scene and the same lines, and one multipath iteration over the stored
// transfers against one casting pass. Scene: the built-in office at --patch-area 0.05.
#include <benchmark/benchmark.h>

#include <embree3/rtcore.h>

#include "embree_scene.h"
#include "line_casting.h"
#include "mesh.h"
#include "power_exchange.h"
#include "scene.h"

using namespace radiosity;

namespace {

constexpr std::int64_t kLines = 100000;

struct Office {
  std::vector<Patch> patches = meshScene(loadScene(resolveScenePath("office")), 0.05);
  EmbreeScene bvh{patches};
  BoundingSphere sphere = boundingSphere(patches);
};

const Office& office() {
  static const Office scene;
  return scene;
}

// The reference: Embree's all-hits idiom on the same lines, keeping only (distance, patch).
void BM_BareEmbreeAllHits(benchmark::State& state) {
  const Office& o = office();
  std::vector<RayHit> hits;
  std::int64_t first = 0;
  size_t total = 0;
  for (auto _ : state) {
    for (std::int64_t k = first; k < first + kLines; ++k) {
      const Line line = globalLine(o.sphere, 1, static_cast<std::uint64_t>(k));
      hits.clear();
      o.bvh.allHits(line.origin, line.direction, line.length, hits);
      total += hits.size();
    }
    first += kLines;
  }
  benchmark::DoNotOptimize(total);
  state.SetItemsProcessed(state.iterations() * kLines);
}
BENCHMARK(BM_BareEmbreeAllHits)->Unit(benchmark::kMillisecond)->MinTime(2);

// Our stage: the same lines to transfers (facing, sorting, merging coincident hits, storing).
void BM_CastLines(benchmark::State& state) {
  const Office& o = office();
  std::int64_t first = 0;
  size_t total = 0;
  for (auto _ : state) {
    total += castLines(o.bvh, o.patches, o.sphere, 1, first, kLines).size();
    first += kLines;
  }
  benchmark::DoNotOptimize(total);
  state.SetItemsProcessed(state.iterations() * kLines);
}
BENCHMARK(BM_CastLines)->Unit(benchmark::kMillisecond)->MinTime(2);

// One deferred iteration over the stored transfers of the same number of lines.
void BM_DeferredIteration(benchmark::State& state) {
  const Office& o = office();
  const auto transfers = castLines(o.bvh, o.patches, o.sphere, 1, 0, kLines);
  const size_t values = o.patches.size() * 3;
  const std::vector<double> share(values, 1e-3), reflectance(values, 0.5);
  std::vector<double> received(values, 0.0);
  for (auto _ : state) {
    shootDeferred(transfers, {share, 3}, {reflectance, 3}, {received, 3});
    benchmark::DoNotOptimize(received.data());
  }
  state.SetItemsProcessed(state.iterations() * kLines);
}
BENCHMARK(BM_DeferredIteration)->Unit(benchmark::kMillisecond)->MinTime(2);

}  // namespace

BENCHMARK_MAIN();
