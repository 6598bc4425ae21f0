#include "embree_scene.h"

#include <stdexcept>
#include <string>

namespace radiosity {
namespace {

// Embree calls this for every candidate hit; recording and rejecting it makes traversal go on,
// so one rtcIntersect1 collects all crossings (the documented all-hits idiom).
struct AllHitsContext {
  RTCIntersectContext embree;  // first member: Embree hands back a pointer to it
  std::vector<RayHit>* hits;
};

void recordAndReject(const RTCFilterFunctionNArguments* args) {
  auto* context = reinterpret_cast<AllHitsContext*>(args->context);
  context->hits->push_back({RTCRayN_tfar(args->ray, args->N, 0),
                            static_cast<std::int32_t>(RTCHitN_primID(args->hit, args->N, 0))});
  args->valid[0] = 0;
}

RTCRay makeRay(const Vec3& o, const Vec3& d, double maxDistance) {
  RTCRay ray{};
  ray.org_x = float(o.x), ray.org_y = float(o.y), ray.org_z = float(o.z);
  ray.dir_x = float(d.x), ray.dir_y = float(d.y), ray.dir_z = float(d.z);
  ray.tnear = 0;
  ray.tfar = float(maxDistance);
  ray.mask = ~0u;
  ray.flags = 0;
  return ray;
}

void throwOnEmbreeError(RTCDevice device, const char* what) {
  const RTCError error = rtcGetDeviceError(device);
  if (error != RTC_ERROR_NONE)
    throw std::runtime_error(std::string("Embree failed to ") + what + " (error " + std::to_string(error) + ")");
}

}  // namespace

EmbreeScene::EmbreeScene(const std::vector<Patch>& patches) : patchCount_(patches.size()) {
  device_ = rtcNewDevice("threads=1");
  if (!device_) throw std::runtime_error("Embree: cannot create a device");
  scene_ = rtcNewScene(device_);
  // Robust mode makes triangle tests watertight: a line through a shared edge cannot slip
  // between two patches (no leak); duplicates at an edge are merged by the caller.
  rtcSetSceneFlags(scene_, RTC_SCENE_FLAG_ROBUST | RTC_SCENE_FLAG_CONTEXT_FILTER_FUNCTION);
  rtcSetSceneBuildQuality(scene_, RTC_BUILD_QUALITY_HIGH);

  RTCGeometry quads = rtcNewGeometry(device_, RTC_GEOMETRY_TYPE_QUAD);
  auto* vertices = static_cast<float*>(rtcSetNewGeometryBuffer(
      quads, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float), 4 * patches.size()));
  auto* indices = static_cast<unsigned*>(rtcSetNewGeometryBuffer(
      quads, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT4, 4 * sizeof(unsigned), patches.size()));
  throwOnEmbreeError(device_, "allocate the patch buffers");
  for (size_t p = 0; p < patches.size(); ++p)
    for (int c = 0; c < 4; ++c) {
      const Vec3& v = patches[p].corners[c];
      vertices[12 * p + 3 * c + 0] = float(v.x);
      vertices[12 * p + 3 * c + 1] = float(v.y);
      vertices[12 * p + 3 * c + 2] = float(v.z);
      indices[4 * p + c] = static_cast<unsigned>(4 * p + c);
    }
  rtcCommitGeometry(quads);
  rtcAttachGeometry(scene_, quads);
  rtcReleaseGeometry(quads);
  rtcCommitScene(scene_);
  throwOnEmbreeError(device_, "build the scene");
}

EmbreeScene::~EmbreeScene() {
  rtcReleaseScene(scene_);
  rtcReleaseDevice(device_);
}

void EmbreeScene::allHits(const Vec3& origin, const Vec3& direction, double maxDistance,
                          std::vector<RayHit>& hits) const {
  AllHitsContext context;
  rtcInitIntersectContext(&context.embree);
  context.embree.filter = recordAndReject;
  context.hits = &hits;
  RTCRayHit query{};
  query.ray = makeRay(origin, direction, maxDistance);
  query.hit.geomID = RTC_INVALID_GEOMETRY_ID;
  rtcIntersect1(scene_, &context.embree, &query);
}

RayHit EmbreeScene::firstHit(const Vec3& origin, const Vec3& direction, double maxDistance) const {
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  RTCRayHit query{};
  query.ray = makeRay(origin, direction, maxDistance);
  query.hit.geomID = RTC_INVALID_GEOMETRY_ID;
  rtcIntersect1(scene_, &context, &query);
  if (query.hit.geomID == RTC_INVALID_GEOMETRY_ID) return {0, -1};
  return {query.ray.tfar, static_cast<std::int32_t>(query.hit.primID)};
}

}  // namespace radiosity
