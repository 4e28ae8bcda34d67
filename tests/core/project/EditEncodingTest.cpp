#include "core/project/EditEncoding.h"
#include "core/util/Error.h"

#include <gtest/gtest.h>
#include <random>

using namespace trestle;

TEST(EditEncoding, PointIndicesRoundTripAndRunsAreCompact)
{
  std::vector<std::uint32_t> p;
  for (std::uint32_t i = 1000000; i < 1040000; ++i)
    p.push_back(i);
  p.push_back(4000000000u);
  auto bytes = encodePointIndices(p);
  EXPECT_LT(bytes.size(), p.size() + 16); // consecutive indices cost one byte each
  EXPECT_EQ(decodePointIndices(bytes.data(), bytes.size()), p);
}

TEST(EditEncoding, ClassRunsRoundTrip)
{
  std::mt19937 rng(3);
  std::vector<std::uint8_t> c(5000);
  for (auto& v : c)
    v = static_cast<std::uint8_t>(rng() % 3 == 0 ? 255 : rng() % 4);
  auto bytes = encodeClassRuns(c);
  EXPECT_EQ(decodeClassRuns(bytes.data(), bytes.size()), c);
}

TEST(EditEncoding, CorruptedBytesAreRefused)
{
  std::vector<std::uint32_t> p{ 1, 2, 3 };
  auto bytes = encodePointIndices(p);
  bytes.pop_back();
  EXPECT_THROW(decodePointIndices(bytes.data(), bytes.size()), Error);
  std::vector<std::uint8_t> claimsMillions{ 0xff, 0xff, 0x7f, 1 };
  EXPECT_THROW(decodePointIndices(claimsMillions.data(), claimsMillions.size()), Error);
  std::vector<std::uint8_t> badRun{ 3, 1, 9 }; // run of 9 in a list of 3
  EXPECT_THROW(decodeClassRuns(badRun.data(), badRun.size()), Error);
}
