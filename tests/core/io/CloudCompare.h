#pragma once
// Byte-for-byte comparison of two clouds: origin, coordinates and every column.

#include "core/cloud/PointCloud.h"

#include <cstring>
#include <gtest/gtest.h>

namespace trestle::test
{

inline void expectSameCloud(const PointCloud& a, const PointCloud& b)
{
  ASSERT_EQ(a.size(), b.size());
  EXPECT_EQ(a.origin(), b.origin());
  EXPECT_EQ(std::memcmp(a.xyz(), b.xyz(), 3 * a.size() * sizeof(float)), 0) << "coordinates differ";
  EXPECT_EQ(a.hasLabels(), b.hasLabels());
  if (a.hasLabels() && b.hasLabels())
    EXPECT_EQ(std::memcmp(a.labels(), b.labels(), a.size()), 0) << "labels differ";
  ASSERT_EQ(a.columns().size(), b.columns().size());
  for (const Column& x : a.columns())
  {
    const Column* y = b.findColumn(x.name());
    ASSERT_NE(y, nullptr) << x.name();
    ASSERT_EQ(x.type(), y->type()) << x.name();
    EXPECT_EQ(std::memcmp(x.data(), y->data(), x.bytes()), 0) << "column " << x.name() << " differs";
  }
}

} // namespace trestle::test
