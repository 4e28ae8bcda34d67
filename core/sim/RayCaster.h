#pragma once
// Closest-hit ray casting against a LabelledMesh with Embree 3: single rays for planning and
// tests, packets of 16 for the LiDAR simulator (one VLP-16 firing is exactly 16 beams). Every
// face occludes, whatever its class. Thread-safe after construction.
//
// Moving vehicles listed in the mesh (MovingVehicle.h) are not part of the static BVH: each has
// a small BVH of its own, and a cast at time t intersects it with the ray shifted by the
// vehicle's offset at t; the nearest hit over static and moving geometry wins. Casts without a
// time see the vehicles where the mesh has them (t = 0).

#include "core/mesh/LabelledMesh.h"
#include "core/sim/MovingVehicle.h"

#include <cstdint>
#include <memory>
#include <vector>

namespace trestle::sim
{

struct RayHit
{
  bool hit = false;
  float distance = 0;
  std::uint32_t face = 0;
  float normal[3] = { 0, 0, 0 }; ///< unit geometric normal of the face
};

/// Structure-of-arrays packet of 16 rays (directions need not be normalised; distances are in
/// units of the direction's length).
struct alignas(64) RayPacket16
{
  float ox[16], oy[16], oz[16];
  float dx[16], dy[16], dz[16];
  float tnear[16], tfar[16];
  int valid[16]; ///< -1 = cast, 0 = skip
};

struct alignas(64) HitPacket16
{
  float distance[16]; ///< tfar of the hit; only meaningful where face != kNoFace
  std::uint32_t face[16];
  float nx[16], ny[16], nz[16]; ///< unnormalised geometric normals
};

inline constexpr std::uint32_t kNoFace = 0xffffffffu;

class RayCaster
{
public:
  /// Builds the BVH. Throws Error when Embree cannot be set up or the mesh has no faces.
  explicit RayCaster(const LabelledMesh& mesh);
  ~RayCaster();
  RayCaster(const RayCaster&) = delete;
  RayCaster& operator=(const RayCaster&) = delete;

  RayHit cast(const float origin[3], const float direction[3], float maxDistance,
    float minDistance = 0) const;
  void cast16(const RayPacket16& rays, HitPacket16& hits) const { cast16(rays, hits, 0.0); }
  /// The packet cast at `time` seconds: moving vehicles are where they have driven to by then.
  void cast16(const RayPacket16& rays, HitPacket16& hits, double time) const;

  const std::vector<MovingVehicle>& movingVehicles() const noexcept { return moving_; }

  const LabelledMesh& mesh() const noexcept { return mesh_; }

private:
  struct Internals;
  std::unique_ptr<Internals> d_;
  const LabelledMesh& mesh_;
  std::vector<MovingVehicle> moving_;
};

} // namespace trestle::sim
