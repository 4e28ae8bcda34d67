#pragma once
// A small synthetic bridge built in memory for GUI tests and the render benchmark: ground, two
// piers, a deck and two parapets, each point labelled with its class and given an intensity and
// an RGB colour. Deterministic for a given (count, seed) on every machine: counter-based random
// numbers, no standard distributions.

#include "core/cloud/PointCloud.h"
#include "core/util/Parallel.h"

#include <cmath>
#include <cstdint>

namespace trestle::testing
{

inline std::uint64_t bridgeRandom(std::uint64_t x)
{
  x += 0x9e3779b97f4a7c15ull;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ull;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebull;
  return x ^ (x >> 31);
}

/// Uniform in [0, 1) from (seed, point, draw).
inline float bridgeUniform(std::uint64_t seed, std::size_t point, unsigned draw)
{
  return static_cast<float>(bridgeRandom(seed * 0x100000001b3ull + point * 8 + draw) >> 40) /
    static_cast<float>(1ull << 24);
}

/// `count` points of a 60 m girder bridge over gentle terrain, around a UTM-like origin.
inline PointCloud makeSyntheticBridge(std::size_t count, std::uint64_t seed = 1)
{
  PointCloud cloud;
  cloud.resize(count);
  cloud.setOrigin({ 352100.0, 4132300.0, 40.0 });
  cloud.ensureLabels();
  auto* intensity = cloud.addColumn("intensity", ScalarType::UInt16).as<std::uint16_t>();
  auto* red = cloud.addColumn("red", ScalarType::UInt8).as<std::uint8_t>();
  auto* green = cloud.addColumn("green", ScalarType::UInt8).as<std::uint8_t>();
  auto* blue = cloud.addColumn("blue", ScalarType::UInt8).as<std::uint8_t>();
  float* xyz = cloud.xyz();
  std::uint8_t* labels = cloud.labels();
  parallelForBlocks(count, [&](std::size_t begin, std::size_t end) {
    for (std::size_t i = begin; i < end; ++i)
    {
      auto u = [&](unsigned draw) { return bridgeUniform(seed, i, draw); };
      const float part = u(0);
      float x, y, z;
      std::uint8_t label;
      float shade; // 0..1 base brightness of the material
      if (part < 0.40f) // ground
      {
        x = -45 + 90 * u(1);
        y = -20 + 40 * u(2);
        z = 0.6f * std::sin(x * 0.08f) + 0.4f * std::cos(y * 0.15f) + 0.02f * u(3);
        label = 0;
        shade = 0.35f;
      }
      else if (part < 0.55f) // two piers: cylinders of radius 1 at x = -12 and 12
      {
        const float angle = 6.2831853f * u(1);
        x = (u(2) < 0.5f ? -12.0f : 12.0f) + std::cos(angle);
        y = std::sin(angle);
        z = 5.0f * u(3);
        label = 1;
        shade = 0.6f;
      }
      else if (part < 0.90f) // deck: a box 60 x 8 x 1 m, top and bottom and sides
      {
        const float face = u(1);
        x = -30 + 60 * u(2);
        if (face < 0.8f)
        {
          y = -4 + 8 * u(3);
          z = face < 0.4f ? 6.0f : 5.0f;
        }
        else
        {
          y = face < 0.9f ? -4.0f : 4.0f;
          z = 5 + u(3);
        }
        label = 2;
        shade = 0.75f;
      }
      else // parapets: 0.3 m walls, 1 m high, on both edges of the deck
      {
        x = -30 + 60 * u(1);
        y = (u(2) < 0.5f ? -4.0f : 3.7f) + 0.3f * u(3);
        z = 6 + u(4);
        label = 3;
        shade = 0.9f;
      }
      xyz[3 * i] = x;
      xyz[3 * i + 1] = y;
      xyz[3 * i + 2] = z;
      labels[i] = label;
      const float noise = 0.15f * u(5);
      intensity[i] = static_cast<std::uint16_t>((shade * 0.85f + noise) * 40000);
      const float g = std::min(1.0f, shade + noise);
      red[i] = static_cast<std::uint8_t>(255 * g * (label == 0 ? 0.55f : 1.0f));
      green[i] = static_cast<std::uint8_t>(255 * g * (label == 0 ? 0.75f : 0.95f));
      blue[i] = static_cast<std::uint8_t>(255 * g * (label == 0 ? 0.45f : 0.9f));
    }
  });
  return cloud;
}

} // namespace trestle::testing
