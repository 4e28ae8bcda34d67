#pragma once
// How the elevation feature's ground is modelled, by name (GroundModel.h has the models).

#include <cstdint>
#include <optional>
#include <string>

namespace trestle
{

/// How the elevation feature's ground is modelled (core/geometry/GroundModel.h).
enum class GroundMethod : std::int32_t
{
  /// A height field through the lowest points of an XY grid, opened morphologically: follows
  /// rolling terrain.
  Terrain = 0,
  /// One plane fitted with RANSAC (PCL sample consensus) to the lowest point of every XY cell,
  /// as the paper and the reference SPT do.
  Ransac = 1
};

inline const char* groundMethodName(GroundMethod method)
{
  return method == GroundMethod::Ransac ? "ransac" : "terrain";
}

inline std::optional<GroundMethod> parseGroundMethod(const std::string& name)
{
  if (name == "terrain")
    return GroundMethod::Terrain;
  if (name == "ransac")
    return GroundMethod::Ransac;
  return std::nullopt;
}

} // namespace trestle
