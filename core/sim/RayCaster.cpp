#include "core/sim/RayCaster.h"

#include "core/util/Error.h"

#include <embree3/rtcore.h>

#include <cmath>
#include <cstring>

namespace trestle::sim
{

struct RayCaster::Internals
{
  RTCDevice device = nullptr;
  RTCScene scene = nullptr;
  ~Internals()
  {
    if (scene)
      rtcReleaseScene(scene);
    if (device)
      rtcReleaseDevice(device);
  }
};

RayCaster::RayCaster(const LabelledMesh& mesh)
  : d_(std::make_unique<Internals>())
  , mesh_(mesh)
{
  if (mesh.empty())
    throw Error("cannot ray cast a mesh without faces");
  d_->device = rtcNewDevice(nullptr);
  if (!d_->device)
    throw Error("Embree could not create a device (error " +
      std::to_string(static_cast<int>(rtcGetDeviceError(nullptr))) + ")");
  d_->scene = rtcNewScene(d_->device);
  // Robust: no rays slipping through shared edges of adjacent triangles.
  rtcSetSceneFlags(d_->scene, RTC_SCENE_FLAG_ROBUST);
  rtcSetSceneBuildQuality(d_->scene, RTC_BUILD_QUALITY_HIGH);
  RTCGeometry geometry = rtcNewGeometry(d_->device, RTC_GEOMETRY_TYPE_TRIANGLE);
  const std::size_t nv = mesh.vertexCount(), nf = mesh.faceCount();
  auto* vertices = static_cast<float*>(rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_VERTEX,
    0, RTC_FORMAT_FLOAT3, 3 * sizeof(float), nv));
  auto* indices = static_cast<unsigned*>(rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_INDEX,
    0, RTC_FORMAT_UINT3, 3 * sizeof(unsigned), nf));
  if (!vertices || !indices)
  {
    rtcReleaseGeometry(geometry);
    throw Error("Embree could not allocate the mesh buffers (out of memory?)");
  }
  std::memcpy(vertices, mesh.positions().data(), 3 * nv * sizeof(float));
  for (std::size_t i = 0; i < 3 * nf; ++i)
  {
    const std::uint32_t v = mesh.triangles()[i];
    if (v >= nv)
    {
      rtcReleaseGeometry(geometry);
      throw Error("the mesh has a face with a vertex index past its vertices");
    }
    indices[i] = v;
  }
  rtcCommitGeometry(geometry);
  rtcAttachGeometry(d_->scene, geometry);
  rtcReleaseGeometry(geometry);
  rtcCommitScene(d_->scene);
  if (rtcGetDeviceError(d_->device) != RTC_ERROR_NONE)
    throw Error("Embree failed to build the scene (mesh too large for memory?)");
}

RayCaster::~RayCaster() = default;

RayHit RayCaster::cast(const float o[3], const float dir[3], float maxDistance, float minDistance) const
{
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  RTCRayHit rh{};
  rh.ray.org_x = o[0];
  rh.ray.org_y = o[1];
  rh.ray.org_z = o[2];
  rh.ray.dir_x = dir[0];
  rh.ray.dir_y = dir[1];
  rh.ray.dir_z = dir[2];
  rh.ray.tnear = minDistance;
  rh.ray.tfar = maxDistance;
  rh.ray.mask = 0xffffffffu;
  rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
  rh.hit.primID = RTC_INVALID_GEOMETRY_ID;
  rtcIntersect1(d_->scene, &context, &rh);
  RayHit out;
  if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID)
    return out;
  out.hit = true;
  out.distance = rh.ray.tfar;
  out.face = rh.hit.primID;
  const float len = std::sqrt(rh.hit.Ng_x * rh.hit.Ng_x + rh.hit.Ng_y * rh.hit.Ng_y + rh.hit.Ng_z * rh.hit.Ng_z);
  if (len > 0)
  {
    out.normal[0] = rh.hit.Ng_x / len;
    out.normal[1] = rh.hit.Ng_y / len;
    out.normal[2] = rh.hit.Ng_z / len;
  }
  return out;
}

void RayCaster::cast16(const RayPacket16& rays, HitPacket16& hits) const
{
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  context.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT; // the 16 beams share an origin
  alignas(64) RTCRayHit16 rh;
  std::memcpy(rh.ray.org_x, rays.ox, sizeof rays.ox);
  std::memcpy(rh.ray.org_y, rays.oy, sizeof rays.oy);
  std::memcpy(rh.ray.org_z, rays.oz, sizeof rays.oz);
  std::memcpy(rh.ray.dir_x, rays.dx, sizeof rays.dx);
  std::memcpy(rh.ray.dir_y, rays.dy, sizeof rays.dy);
  std::memcpy(rh.ray.dir_z, rays.dz, sizeof rays.dz);
  std::memcpy(rh.ray.tnear, rays.tnear, sizeof rays.tnear);
  std::memcpy(rh.ray.tfar, rays.tfar, sizeof rays.tfar);
  for (int i = 0; i < 16; ++i)
  {
    rh.ray.time[i] = 0;
    rh.ray.mask[i] = 0xffffffffu;
    rh.ray.id[i] = static_cast<unsigned>(i);
    rh.ray.flags[i] = 0;
    rh.hit.geomID[i] = RTC_INVALID_GEOMETRY_ID;
    rh.hit.primID[i] = RTC_INVALID_GEOMETRY_ID;
  }
  rtcIntersect16(rays.valid, d_->scene, &context, &rh);
  for (int i = 0; i < 16; ++i)
  {
    const bool hit = rays.valid[i] && rh.hit.geomID[i] != RTC_INVALID_GEOMETRY_ID;
    hits.face[i] = hit ? rh.hit.primID[i] : kNoFace;
    hits.distance[i] = rh.ray.tfar[i];
    hits.nx[i] = rh.hit.Ng_x[i];
    hits.ny[i] = rh.hit.Ng_y[i];
    hits.nz[i] = rh.hit.Ng_z[i];
  }
}

} // namespace trestle::sim
