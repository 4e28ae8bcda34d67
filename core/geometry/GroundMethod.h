#pragma once
// How the elevation feature's ground is modelled, by name (GroundModel.h has the models).

#include <cstdint>
#include <optional>
#include <string>

namespace trestle
{

/// Metres; the terrain ground's opening removes objects narrower than twice this. Wide enough
/// for a deck an airborne scan saw only from above (no returns under it, so the lowest points of
/// its cells are the deck): on the AHN3 Delft tile the canal decks' median elevation is 1.21 m
/// with 12 m and 1.68 m with 25 m, ground and buildings unchanged (`trestle-cli features
/// --ground-radius`). Declared here once for the ground model and the partition.
inline constexpr double kDefaultGroundOpeningRadius = 25.0;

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
