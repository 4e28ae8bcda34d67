#pragma once
// One committed change of classes: which raw points changed, what they were, what they became.
// Labels live on raw points; a superpoint brush stroke becomes the raw points under it.

#include "core/cloud/PointCloud.h"

#include <cstdint>
#include <vector>

namespace trestle
{

struct LabelEdit
{
  std::uint64_t id = 0; ///< sequence number, unique and increasing within a project
  std::uint8_t newClass = kUnlabelled;
  int level = 0; ///< 0 = raw points, l >= 1 = painted at superpoint level l
  std::vector<std::uint32_t> points; ///< ascending raw point indices whose class changed
  std::vector<std::uint8_t> previous; ///< their classes before the edit, one per point
};

} // namespace trestle
