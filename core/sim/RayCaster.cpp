#include "core/sim/RayCaster.h"

#include "core/util/Error.h"

#include <embree3/rtcore.h>

#include <algorithm>
#include <cmath>
#include <cstring>

namespace trestle::sim
{
namespace
{
/// One moving vehicle's own BVH and its bounds at t = 0 (for a cheap slab test per ray).
struct MoverScene
{
  RTCScene scene = nullptr;
  std::uint32_t firstFace = 0;
  float centre[3] = { 0, 0, 0 }; ///< of its bounding sphere at t = 0
  float radius = 0;
};

/// A committed scene of one triangle geometry: `faceCount` faces, `index(f, k)` their vertices
/// (already inside [0, vertexCount)).
template <typename IndexOf>
RTCScene buildScene(RTCDevice device, const float* vertexXyz, std::size_t vertexCount,
  std::size_t faceCount, IndexOf index)
{
  RTCScene scene = rtcNewScene(device);
  // Robust: no rays slipping through shared edges of adjacent triangles.
  rtcSetSceneFlags(scene, RTC_SCENE_FLAG_ROBUST);
  rtcSetSceneBuildQuality(scene, RTC_BUILD_QUALITY_HIGH);
  RTCGeometry geometry = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_TRIANGLE);
  auto* vertices = static_cast<float*>(rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_VERTEX,
    0, RTC_FORMAT_FLOAT3, 3 * sizeof(float), vertexCount));
  auto* indices = static_cast<unsigned*>(rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_INDEX,
    0, RTC_FORMAT_UINT3, 3 * sizeof(unsigned), faceCount));
  if (!vertices || !indices)
  {
    rtcReleaseGeometry(geometry);
    rtcReleaseScene(scene);
    throw Error("Embree could not allocate the mesh buffers (out of memory?)");
  }
  std::memcpy(vertices, vertexXyz, 3 * vertexCount * sizeof(float));
  for (std::size_t f = 0; f < faceCount; ++f)
    for (int k = 0; k < 3; ++k)
      indices[3 * f + std::size_t(k)] = index(f, k);
  rtcCommitGeometry(geometry);
  rtcAttachGeometry(scene, geometry);
  rtcReleaseGeometry(geometry);
  rtcCommitScene(scene);
  return scene;
}
} // namespace

struct RayCaster::Internals
{
  RTCDevice device = nullptr;
  RTCScene scene = nullptr;
  std::vector<MoverScene> movers;
  ~Internals()
  {
    for (MoverScene& m : movers)
      if (m.scene)
        rtcReleaseScene(m.scene);
    if (scene)
      rtcReleaseScene(scene);
    if (device)
      rtcReleaseDevice(device);
  }
};

RayCaster::RayCaster(const LabelledMesh& mesh)
  : d_(std::make_unique<Internals>())
  , mesh_(mesh)
  , moving_(movingVehiclesOf(mesh))
{
  if (mesh.empty())
    throw Error("cannot ray cast a mesh without faces");
  const std::size_t nv = mesh.vertexCount(), nf = mesh.faceCount();
  const std::vector<std::uint32_t>& tri = mesh.triangles();
  for (std::size_t i = 0; i < 3 * nf; ++i)
    if (tri[i] >= nv)
      throw Error("the mesh has a face with a vertex index past its vertices");
  d_->device = rtcNewDevice(nullptr);
  if (!d_->device)
    throw Error("Embree could not create a device (error " +
      std::to_string(static_cast<int>(rtcGetDeviceError(nullptr))) + ")");

  // Moving faces stay in the static geometry as degenerate triangles (never hit), so that a
  // static hit's primitive id is still the mesh's face index.
  std::vector<std::uint8_t> moves(moving_.empty() ? 0 : nf, 0);
  for (const MovingVehicle& v : moving_)
    std::fill(moves.begin() + v.firstFace, moves.begin() + v.firstFace + v.faceCount, 1);
  d_->scene = buildScene(d_->device, mesh.positions().data(), nv, nf, [&](std::size_t f, int k) {
    return moves.empty() || !moves[f] ? tri[3 * f + std::size_t(k)] : tri[3 * f];
  });

  for (const MovingVehicle& v : moving_)
  {
    MoverScene m;
    m.firstFace = v.firstFace;
    const std::size_t begin = 3 * std::size_t(v.firstFace);
    const std::size_t end = begin + 3 * std::size_t(v.faceCount);
    std::uint32_t vMin = ~0u, vMax = 0;
    for (std::size_t i = begin; i < end; ++i)
    {
      vMin = std::min(vMin, tri[i]);
      vMax = std::max(vMax, tri[i]);
    }
    const float* xyz = mesh.positions().data() + 3 * std::size_t(vMin);
    float lo[3] = { xyz[0], xyz[1], xyz[2] }, hi[3] = { xyz[0], xyz[1], xyz[2] };
    for (std::size_t i = begin; i < end; ++i)
      for (int k = 0; k < 3; ++k)
      {
        const float c = mesh.positions()[3 * std::size_t(tri[i]) + std::size_t(k)];
        lo[k] = std::min(lo[k], c);
        hi[k] = std::max(hi[k], c);
      }
    // The sphere around the bounding box, a little larger so that float rounding never culls
    // a ray that grazes a corner.
    float r2 = 0;
    for (int k = 0; k < 3; ++k)
    {
      m.centre[k] = 0.5f * (lo[k] + hi[k]);
      r2 += 0.25f * (hi[k] - lo[k]) * (hi[k] - lo[k]);
    }
    m.radius = std::sqrt(r2) + 0.01f;
    m.scene = buildScene(d_->device, xyz, std::size_t(vMax - vMin) + 1, v.faceCount,
      [&](std::size_t f, int k) { return tri[3 * (v.firstFace + f) + std::size_t(k)] - vMin; });
    d_->movers.push_back(m);
  }
  if (rtcGetDeviceError(d_->device) != RTC_ERROR_NONE)
    throw Error("Embree failed to build the scene (mesh too large for memory?)");
}

RayCaster::~RayCaster() = default;

RayHit RayCaster::cast(const float o[3], const float dir[3], float maxDistance,
  float minDistance) const
{
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  RayHit out;
  // The static scene, then every moving vehicle where it stands at t = 0, each cast only as far
  // as the nearest hit so far.
  for (std::size_t s = 0; s <= d_->movers.size(); ++s)
  {
    RTCRayHit rh{};
    rh.ray.org_x = o[0];
    rh.ray.org_y = o[1];
    rh.ray.org_z = o[2];
    rh.ray.dir_x = dir[0];
    rh.ray.dir_y = dir[1];
    rh.ray.dir_z = dir[2];
    rh.ray.tnear = minDistance;
    rh.ray.tfar = out.hit ? out.distance : maxDistance;
    rh.ray.mask = 0xffffffffu;
    rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
    rh.hit.primID = RTC_INVALID_GEOMETRY_ID;
    rtcIntersect1(s == 0 ? d_->scene : d_->movers[s - 1].scene, &context, &rh);
    if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID)
      continue;
    out.hit = true;
    out.distance = rh.ray.tfar;
    out.face = rh.hit.primID + (s == 0 ? 0 : d_->movers[s - 1].firstFace);
    const float len =
      std::sqrt(rh.hit.Ng_x * rh.hit.Ng_x + rh.hit.Ng_y * rh.hit.Ng_y + rh.hit.Ng_z * rh.hit.Ng_z);
    out.normal[0] = out.normal[1] = out.normal[2] = 0;
    if (len > 0)
    {
      out.normal[0] = rh.hit.Ng_x / len;
      out.normal[1] = rh.hit.Ng_y / len;
      out.normal[2] = rh.hit.Ng_z / len;
    }
  }
  return out;
}

void RayCaster::cast16(const RayPacket16& rays, HitPacket16& hits, double time) const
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

  if (d_->movers.empty())
    return;
  // A LiDAR firing is a fan from one origin: then a vehicle farther away than every static hit
  // cannot be seen, whatever the directions.
  bool oneOrigin = true;
  float farthest = 0;
  for (int i = 0; i < 16; ++i)
  {
    oneOrigin &= rays.ox[i] == rays.ox[0] && rays.oy[i] == rays.oy[0] && rays.oz[i] == rays.oz[0];
    const float d2 = rays.dx[i] * rays.dx[i] + rays.dy[i] * rays.dy[i] + rays.dz[i] * rays.dz[i];
    if (rays.valid[i])
      farthest = std::max(farthest, hits.distance[i] * std::sqrt(d2));
  }
  for (std::size_t m = 0; m < d_->movers.size(); ++m)
  {
    const MoverScene& mover = d_->movers[m];
    const auto shift = moving_[m].offset(time);
    const float sx = static_cast<float>(shift[0]), sy = static_cast<float>(shift[1]);
    if (oneOrigin)
    {
      const float ex = mover.centre[0] + sx - rays.ox[0], ey = mover.centre[1] + sy - rays.oy[0],
                  ez = mover.centre[2] - rays.oz[0];
      const float reach = farthest + mover.radius;
      if (ex * ex + ey * ey + ez * ez > reach * reach)
        continue;
    }
    // A bounding-sphere test first (no division, no branch): most firings see no vehicle at
    // all, and then the second Embree call is skipped.
    const float cx = mover.centre[0] + sx, cy = mover.centre[1] + sy, cz = mover.centre[2];
    const float r = mover.radius;
    alignas(64) int valid[16];
    bool any = false;
    for (int i = 0; i < 16; ++i)
    {
      const float ox = cx - rays.ox[i], oy = cy - rays.oy[i], oz = cz - rays.oz[i];
      const float d2 = rays.dx[i] * rays.dx[i] + rays.dy[i] * rays.dy[i] + rays.dz[i] * rays.dz[i];
      const float along = ox * rays.dx[i] + oy * rays.dy[i] + oz * rays.dz[i];
      const float perp2 = (ox * ox + oy * oy + oz * oz) * d2 - along * along;
      const float reach = r * std::sqrt(d2);
      const bool near = rays.valid[i] && perp2 <= r * r * d2 &&
        along + reach >= rays.tnear[i] * d2 && along - reach <= hits.distance[i] * d2;
      valid[i] = near ? -1 : 0;
      any |= near;
    }
    if (!any)
      continue;
    alignas(64) RTCRayHit16 mh;
    for (int i = 0; i < 16; ++i)
    {
      mh.ray.org_x[i] = rays.ox[i] - sx;
      mh.ray.org_y[i] = rays.oy[i] - sy;
      mh.ray.org_z[i] = rays.oz[i];
      mh.ray.dir_x[i] = rays.dx[i];
      mh.ray.dir_y[i] = rays.dy[i];
      mh.ray.dir_z[i] = rays.dz[i];
      mh.ray.tnear[i] = rays.tnear[i];
      mh.ray.tfar[i] = hits.distance[i];
      mh.ray.time[i] = 0;
      mh.ray.mask[i] = 0xffffffffu;
      mh.ray.id[i] = static_cast<unsigned>(i);
      mh.ray.flags[i] = 0;
      mh.hit.geomID[i] = RTC_INVALID_GEOMETRY_ID;
      mh.hit.primID[i] = RTC_INVALID_GEOMETRY_ID;
    }
    rtcIntersect16(valid, mover.scene, &context, &mh);
    for (int i = 0; i < 16; ++i)
    {
      if (!valid[i] || mh.hit.geomID[i] == RTC_INVALID_GEOMETRY_ID)
        continue;
      hits.face[i] = mover.firstFace + mh.hit.primID[i];
      hits.distance[i] = mh.ray.tfar[i];
      hits.nx[i] = mh.hit.Ng_x[i];
      hits.ny[i] = mh.hit.Ng_y[i];
      hits.nz[i] = mh.hit.Ng_z[i];
    }
  }
}

} // namespace trestle::sim
